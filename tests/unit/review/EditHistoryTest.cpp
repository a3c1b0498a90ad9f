// Undo and redo restore exactly the fields an edit changed, merge a dragged cursor into one
// step, and keep one selection at a time.

#include <gtest/gtest.h>

#include "flowlens/review/EditHistory.h"

using namespace flowlens;
using namespace flowlens::pipeline;
using namespace flowlens::review;

namespace {

MeasurementPlaneParameters plane() { return {"plane1", {3, -20, 41}, {0, 0.6, 0.8}, 12.5, {}}; }

}  // namespace

TEST(EditHistory, UndoRestoresOnlyWhatTheEditChanged) {
  ReviewSession s;
  EditHistory h;
  EXPECT_FALSE(h.canUndo());
  h.apply(s, addPlane(plane()));
  ASSERT_EQ(s.planes.size(), 1u);
  EXPECT_EQ(s.selectedPlane, 0);
  EXPECT_EQ(h.undoName(), "add plane1");
  s.cameraDistanceMm = 123.0;  // the camera turned afterwards: not an edit of the history
  s.frame = 5;
  s.cursorLps = {7, 8, 9};
  h.undo(s);
  EXPECT_TRUE(s.planes.empty());
  EXPECT_EQ(s.selectedPlane, -1);
  EXPECT_EQ(s.cameraDistanceMm, 123.0);
  EXPECT_EQ(s.frame, 5);
  EXPECT_EQ(s.cursorLps, Eigen::Vector3d(7, 8, 9));
  EXPECT_FALSE(h.canUndo());
  EXPECT_EQ(h.redoName(), "add plane1");
  h.redo(s);
  ASSERT_EQ(s.planes.size(), 1u);
  EXPECT_EQ(s.planes[0].centreLpsMm, plane().centreLpsMm);
  EXPECT_FALSE(h.canRedo());
}

TEST(EditHistory, ADraggedCursorIsOneStepAndOtherEditsAreTheirOwn) {
  ReviewSession s;
  s.cursorLps = {1, 2, 3};
  EditHistory h;
  h.apply(s, moveCursor({4, 5, 6}));
  h.apply(s, moveCursor({7, 8, 9}));
  h.apply(s, moveCursor({10, 11, 12}));
  h.apply(s, addPlane(plane()));
  h.apply(s, moveCursor({0, 0, 0}));
  h.undo(s);  // the last cursor move alone
  EXPECT_EQ(s.cursorLps, Eigen::Vector3d(10, 11, 12));
  ASSERT_EQ(s.planes.size(), 1u);
  h.undo(s);  // the plane
  EXPECT_TRUE(s.planes.empty());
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
  h.apply(s, addPlane(plane()));
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.undoName(), "add plane1");
  h.undo(s);
  h.undo(s);
  EXPECT_EQ(s.selectedTrack, 0);
  h.undo(s);  // nothing left: no change
  EXPECT_EQ(s.selectedTrack, 0);
  h.clear();
  EXPECT_FALSE(h.canRedo());
}

TEST(EditHistory, EachPlaneEditIsUndoneAndRedoneWithTheSelectedPlane) {
  ReviewSession s;
  EditHistory h;
  MeasurementPlaneParameters second = plane();
  second.name = "plane2";
  h.apply(s, addPlane(plane()));
  h.apply(s, addPlane(second));
  EXPECT_EQ(s.selectedPlane, 1);
  // Its lumen contour dragged: the plane changes, the others and the selection stay.
  MeasurementPlaneParameters traced = second;
  traced.lumenContourMm = {{0, 0}, {4, 0}, {4, 4}};
  h.apply(s, changePlane(1, traced, "edit the lumen of"));
  EXPECT_EQ(h.undoName(), "edit the lumen of plane2");
  EXPECT_EQ(s.planes[1].lumenContourMm.size(), 3u);
  MeasurementPlaneParameters renamed = s.planes[0];
  renamed.name = "ascending aorta";
  h.apply(s, changePlane(0, renamed, "rename"));
  h.apply(s, removePlane(1));
  ASSERT_EQ(s.planes.size(), 1u);
  EXPECT_EQ(s.selectedPlane, 0);  // the last plane left
  h.undo(s);                      // the removal
  ASSERT_EQ(s.planes.size(), 2u);
  EXPECT_EQ(s.selectedPlane, 1);
  EXPECT_EQ(s.planes[1].lumenContourMm.size(), 3u);
  h.undo(s);  // the name
  EXPECT_EQ(s.planes[0].name, "plane1");
  h.undo(s);  // the contour
  EXPECT_TRUE(s.planes[1].lumenContourMm.empty());
  h.redo(s);
  h.redo(s);
  EXPECT_EQ(s.planes[0].name, "ascending aorta");
  EXPECT_EQ(s.planes[1].lumenContourMm.size(), 3u);
  h.redo(s);
  EXPECT_EQ(s.planes.size(), 1u);
  EXPECT_FALSE(h.canRedo());
}

TEST(EditHistory, AParameterSetIsOneStepPerParameterAndUndoPutsItBack) {
  ReviewSession s;
  EditHistory h;
  const pipeline::CaseParameters defaults = s.parameters;
  pipeline::CaseParameters stepped = defaults;
  stepped.vortices.seedFraction = 0.35;
  h.apply(s, changeParameters(defaults, stepped));
  EXPECT_EQ(h.undoName(), "set vortices.seed_fraction");
  pipeline::CaseParameters further = stepped;
  further.vortices.seedFraction = 0.4;
  h.apply(s, changeParameters(stepped, further));  // the spin box stepped again: one step
  pipeline::CaseParameters closing = further;
  closing.segmentation.closingRadiusVoxels = 0;
  h.apply(s, changeParameters(further, closing));
  EXPECT_EQ(h.undoName(), "set segmentation.closing_radius_voxels");
  h.undo(s);
  EXPECT_EQ(s.parameters.segmentation.closingRadiusVoxels,
            defaults.segmentation.closingRadiusVoxels);
  EXPECT_DOUBLE_EQ(s.parameters.vortices.seedFraction, 0.4);
  h.undo(s);  // both steps of the seed fraction at once
  EXPECT_DOUBLE_EQ(s.parameters.vortices.seedFraction, defaults.vortices.seedFraction);
  EXPECT_FALSE(h.canUndo());
  h.redo(s);
  EXPECT_DOUBLE_EQ(s.parameters.vortices.seedFraction, 0.4);
  // Several at once (a preset) are one step with a general name.
  pipeline::CaseParameters both = defaults;
  both.vortices.seedFraction = 0.2;
  both.segmentation.closingRadiusVoxels = 3;
  EXPECT_EQ(changeParameters(defaults, both).name, "set the parameters");
}

TEST(EditHistory, CutawayPrimitivesAreUndoneWithoutTouchingTheFoundCut) {
  ReviewSession s;
  EditHistory h;
  const render::Cutaway sphere{CutShape::Sphere, {1, 2, 3}, glm::mat3(1.0f), glm::vec3(10.0f)};
  h.apply(s, changeManualCutaways({sphere}, "add a sphere cutaway"));
  render::Cutaway moved = sphere;
  moved.centreLps = {6, 2, 3};
  h.apply(s, changeManualCutaways({moved}, "move a cutaway"));
  // Find places a cut; the camera then moves it (follow steps are not edits).
  SessionCutaways::Found found{
      cutaway::CutGrid{Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(60.0), 6},
      {{CutShape::Cuboid, {1, 1, 1}, {3, 4, 4}}}};
  h.apply(s, placeFoundCutaway(found, true));
  EXPECT_EQ(h.undoName(), "find a cutaway");
  EXPECT_TRUE(s.cutaways.automatic);
  s.cutaways.found->configuration.front().high[0] = 5;
  h.undo(s);  // the Find: no cut, none shown
  EXPECT_FALSE(s.cutaways.found.has_value());
  EXPECT_FALSE(s.cutaways.automatic);
  ASSERT_EQ(s.cutaways.manual.size(), 1u);
  EXPECT_EQ(s.cutaways.manual.front().centreLps, moved.centreLps);
  h.redo(s);
  ASSERT_TRUE(s.cutaways.found.has_value());
  EXPECT_EQ(s.cutaways.found->configuration.front().high[0], 3);  // as Find placed it
  s.cutaways.found->configuration.front().high[0] = 5;            // followed again
  h.undo(s);
  h.undo(s);  // the move: the primitive back where it was added
  ASSERT_EQ(s.cutaways.manual.size(), 1u);
  EXPECT_EQ(s.cutaways.manual.front().centreLps, sphere.centreLps);
  EXPECT_EQ(h.undoName(), "add a sphere cutaway");
  h.undo(s);
  EXPECT_TRUE(s.cutaways.manual.empty());
  // Undoing a manual edit after a Find leaves the found cut where following put it.
  h.apply(s, placeFoundCutaway(found, true));
  h.apply(s, changeManualCutaways({sphere}, "add a sphere cutaway"));
  s.cutaways.found->configuration.front().high[0] = 5;
  h.undo(s);
  EXPECT_TRUE(s.cutaways.manual.empty());
  EXPECT_EQ(s.cutaways.found->configuration.front().high[0], 5);
  EXPECT_TRUE(s.cutaways.automatic);
}
