// A plane a reader draws across a vessel faces the way the blood goes, and a new plane gets the
// first free name.

#include <gtest/gtest.h>

#include "flowlens/core/Error.h"
#include "flowlens/review/PlanePlacement.h"

using namespace flowlens;

TEST(PlanePlacement, ALineDrawnAgainstTheFlowGivesAPlaneFacingDownstream) {
  FlowSeries s;
  VolumeGeometry g;
  g.size = {16, 16, 16};
  g.originLps = Eigen::Vector3d::Constant(-7.5);
  s.allocate(g, 2);
  s.triggerTimesMs = {0, 100};
  for (auto& frame : s.velocityCmS)
    std::fill(frame[2].begin(), frame[2].end(), -30.0f);  // towards the feet (-S)
  const std::vector<std::uint8_t> vessel(g.voxelCount(), 1);
  const PatientSlice coronal = slicePlane(g, SliceOrientation::Coronal, {0, 0, 0});
  // From +L to -L: the line's own normal is +S, against the flow.
  const auto plane =
      review::planeDrawnAcross(coronal, {5, 0, 1}, {-5, 0, 1}, s, vessel, 200.0, "ascending");
  EXPECT_EQ(plane.name, "ascending");
  EXPECT_NEAR(plane.normalLps.z(), -1.0, 1e-12);
  EXPECT_NEAR(plane.radiusMm, 5.0, 1e-12);
  EXPECT_TRUE(plane.centreLpsMm.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_THROW(
      review::planeDrawnAcross(coronal, {0, 0, 0}, {0.1, 0, 0}, s, vessel, 200.0, "too short"),
      InputError);
}

TEST(PlanePlacement, ANewPlaneGetsTheFirstNameNoPlaneHas) {
  std::vector<pipeline::MeasurementPlaneParameters> planes;
  EXPECT_EQ(review::unusedPlaneName(planes), "plane1");
  planes.push_back({"plane1", {0, 0, 0}, {0, 0, 1}, 10.0, {}});
  planes.push_back({"plane3", {0, 0, 0}, {0, 0, 1}, 10.0, {}});
  EXPECT_EQ(review::unusedPlaneName(planes), "plane2");
  planes.push_back({"plane2", {0, 0, 0}, {0, 0, 1}, 10.0, {}});
  EXPECT_EQ(review::unusedPlaneName(planes), "plane4");
}
