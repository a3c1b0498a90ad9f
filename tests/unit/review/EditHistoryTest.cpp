// Undo and redo restore exactly the fields an edit changed, merge a dragged cursor into one
// step, and keep one selection at a time.

#include <gtest/gtest.h>

#include "flowlens/review/EditHistory.h"

using namespace flowlens;
using namespace flowlens::pipeline;
using namespace flowlens::review;

namespace {

MeasurementPlaneParameters plane() { return {"plane1", {3, -20, 41}, {0, 0.6, 0.8}, 12.5}; }

}  // namespace

TEST(EditHistory, UndoRestoresOnlyWhatTheEditChanged) {
  ReviewSession s;
  EditHistory h;
  EXPECT_FALSE(h.canUndo());
  h.apply(s, placePlane(plane()));
  ASSERT_TRUE(s.measurementPlane);
  EXPECT_EQ(h.undoName(), "place the plane");
  s.cameraDistanceMm = 123.0;  // the camera turned afterwards: not an edit of the history
  s.frame = 5;
  s.cursorLps = {7, 8, 9};
  h.undo(s);
  EXPECT_FALSE(s.measurementPlane);
  EXPECT_EQ(s.cameraDistanceMm, 123.0);
  EXPECT_EQ(s.frame, 5);
  EXPECT_EQ(s.cursorLps, Eigen::Vector3d(7, 8, 9));
  EXPECT_FALSE(h.canUndo());
  EXPECT_EQ(h.redoName(), "place the plane");
  h.redo(s);
  ASSERT_TRUE(s.measurementPlane);
  EXPECT_EQ(s.measurementPlane->centreLpsMm, plane().centreLpsMm);
  EXPECT_FALSE(h.canRedo());
}

TEST(EditHistory, ADraggedCursorIsOneStepAndOtherEditsAreTheirOwn) {
  ReviewSession s;
  s.cursorLps = {1, 2, 3};
  EditHistory h;
  h.apply(s, moveCursor({4, 5, 6}));
  h.apply(s, moveCursor({7, 8, 9}));
  h.apply(s, moveCursor({10, 11, 12}));
  h.apply(s, placePlane(plane()));
  h.apply(s, moveCursor({0, 0, 0}));
  h.undo(s);  // the last cursor move alone
  EXPECT_EQ(s.cursorLps, Eigen::Vector3d(10, 11, 12));
  ASSERT_TRUE(s.measurementPlane);
  h.undo(s);  // the plane
  EXPECT_FALSE(s.measurementPlane);
  h.undo(s);  // the whole drag
  EXPECT_EQ(s.cursorLps, Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(h.canUndo());
  h.redo(s);  // the drag again, to where it ended
  EXPECT_EQ(s.cursorLps, Eigen::Vector3d(10, 11, 12));
}

TEST(EditHistory, OneSelectionAtATimeAndANewEditDropsTheRedoList) {
  ReviewSession s;
  EditHistory h;
  h.apply(s, selectTrack(3));
  const BrushedBox box{4, VoxelAttribute::Lambda2, VoxelAttribute::Speed, -1e4, -100, 20, 80};
  h.apply(s, brushBox(box));
  EXPECT_EQ(s.selectedTrack, 0);  // brushing replaces the picked track
  ASSERT_TRUE(s.brush);
  h.undo(s);
  EXPECT_EQ(s.selectedTrack, 3);
  EXPECT_FALSE(s.brush);
  h.apply(s, placePlane(std::nullopt));
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.undoName(), "clear the plane");
  h.undo(s);
  h.undo(s);
  EXPECT_EQ(s.selectedTrack, 0);
  h.undo(s);  // nothing left: no change
  EXPECT_EQ(s.selectedTrack, 0);
  h.clear();
  EXPECT_FALSE(h.canRedo());
}
