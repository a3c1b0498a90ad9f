// Planes drawn in a slice: their geometry, where they cross other slices, and the flow through
// them checked against a uniform flow, whose rate through a disk is v pi r^2.

#include <gtest/gtest.h>

#include <cmath>

#include "flowlens/core/Error.h"
#include "flowlens/pipeline/PlaneFlow.h"

using namespace flowlens;
using namespace flowlens::pipeline;

namespace {

// 40 x 40 x 40 voxels of 1 mm, centred on the origin, with a uniform velocity (cm/s, LPS) in
// every voxel and every frame.
FlowSeries uniformFlow(const Eigen::Vector3d& velocityCmS, int frames = 4) {
  FlowSeries s;
  VolumeGeometry g;
  g.size = {40, 40, 40};
  g.originLps = Eigen::Vector3d::Constant(-19.5);
  s.allocate(g, static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    s.triggerTimesMs[static_cast<std::size_t>(f)] = 100.0 * f;
    for (int a = 0; a < 3; ++a)
      std::fill(s.velocityCmS[f][a].begin(), s.velocityCmS[f][a].end(),
                static_cast<float>(velocityCmS[a]));
  }
  return s;
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

TEST(PlaneFlow, ALineInACoronalSliceStandsForAnUprightPlaneAcrossIt) {
  const FlowSeries s = uniformFlow(Eigen::Vector3d::Zero());
  const PatientSlice coronal = slicePlane(s.geometry, SliceOrientation::Coronal, {0, 0, 0});
  // A line along L in the coronal (L-S) slice: the plane holds L and P, its normal is +-S.
  const auto plane = planeAcrossLine(coronal, {-8, 0, 2}, {8, 0, 2});
  EXPECT_NEAR(std::abs(plane.normalLps.z()), 1.0, 1e-12);
  EXPECT_NEAR(plane.radiusMm, 8.0, 1e-12);
  EXPECT_TRUE(plane.centreLpsMm.isApprox(Eigen::Vector3d(0, 0, 2)));
  EXPECT_THROW(planeAcrossLine(coronal, {0, 0, 0}, {0.2, 0, 0}), InputError);
}

TEST(PlaneFlow, TheFlowThroughADiskOfUniformFlowIsVTimesItsArea) {
  const FlowSeries s = uniformFlow({0, 0, -50});  // 50 cm/s towards the feet
  const std::vector<std::uint8_t> vessel(s.geometry.voxelCount(), 1);
  const PatientSlice coronal = slicePlane(s.geometry, SliceOrientation::Coronal, {0, 0, 0});
  const auto drawn = planeAcrossLine(coronal, {-8, 0, 0}, {8, 0, 0});
  const auto plane = alongNetFlow(drawn, s, vessel, 400.0);
  EXPECT_NEAR(plane.normalLps.z(), -1.0, 1e-12);  // along where the blood goes
  // Drawn the other way, the line's plane faces up, against the flow, and is turned round.
  const auto against = planeAcrossLine(coronal, {8, 0, 0}, {-8, 0, 0});
  ASSERT_NEAR(against.normalLps.z(), 1.0, 1e-12);
  EXPECT_NEAR(alongNetFlow(against, s, vessel, 400.0).normalLps.z(), -1.0, 1e-12);
  const auto flow = planeFlow(s, vessel, plane, 400.0);
  const double expectedMlS = 50.0 * kPi * 8.0 * 8.0 * 0.01;  // 1 cm/s over 1 mm^2 = 0.01 ml/s
  ASSERT_EQ(flow.flowRateMlS.size(), 4u);
  for (double q : flow.flowRateMlS) EXPECT_NEAR(q, expectedMlS, 0.02 * expectedMlS);
  EXPECT_NEAR(flow.strokeVolumeMl, expectedMlS * 0.4, 0.02 * expectedMlS * 0.4);  // 400 ms
  EXPECT_NEAR(flow.regurgitantFraction, 0.0, 1e-12);
}

TEST(PlaneFlow, ADiskCrossesAnotherSliceAlongAChord) {
  const FlowSeries s = uniformFlow(Eigen::Vector3d::Zero());
  MeasurementPlaneParameters plane;
  plane.centreLpsMm = {0, 0, 0};
  plane.normalLps = {0, 0, 1};
  plane.radiusMm = 10.0;
  // A coronal slice 6 mm posterior: the chord's half length is sqrt(10^2 - 6^2) = 8 mm.
  const auto coronal = slicePlane(s.geometry, SliceOrientation::Coronal, {0, 6, 0});
  const auto chord = diskTrace(plane, coronal);
  ASSERT_TRUE(chord.has_value());
  EXPECT_NEAR((chord->first - chord->second).norm(), 16.0, 1e-9);
  EXPECT_NEAR(chord->first.y(), 6.0, 1e-9);
  EXPECT_NEAR(chord->first.z(), 0.0, 1e-9);
  // 12 mm away the disk misses the slice; an axial slice is parallel to it.
  EXPECT_FALSE(diskTrace(plane, slicePlane(s.geometry, SliceOrientation::Coronal, {0, 12, 0})));
  EXPECT_FALSE(diskTrace(plane, slicePlane(s.geometry, SliceOrientation::Axial, {0, 0, 0})));
}

TEST(PlaneFlow, PlanesWithoutANameAreNumberedFromOne) {
  EXPECT_EQ(defaultPlaneName(0), "plane1");
  EXPECT_EQ(defaultPlaneName(2), "plane3");
}

TEST(PlaneFlow, ADrawnLumenContourLimitsTheFlowToTheAreaItEncloses) {
  const FlowSeries s = uniformFlow({0, 0, 50});
  const std::vector<std::uint8_t> vessel(s.geometry.voxelCount(), 1);
  MeasurementPlaneParameters plane;
  plane.normalLps = {0, 0, 1};
  plane.radiusMm = 12.0;
  // A square of 10 mm sides about the centre, in the plane's own axes: its 100 mm^2 carry the
  // flow, not the disk's 452 mm^2; a contour is the lumen even where the mask says otherwise.
  plane.lumenContourMm = {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
  const auto square = planeFlow(s, vessel, plane, 400.0);
  EXPECT_NEAR(square.lumenAreaMm2, 100.0, 6.0);
  EXPECT_NEAR(square.flowRateMlS[0], 50.0 * 100.0 * 0.01, 0.06 * 50.0);
  const std::vector<std::uint8_t> none(s.geometry.voxelCount(), 0);
  EXPECT_NEAR(planeFlow(s, none, plane, 400.0).flowRateMlS[0], square.flowRateMlS[0], 1e-9);
  // A triangle of half the square (u >= v) carries half of it: the axes are the plane's, and
  // the same ones wherever the contour is read (planeAxes).
  plane.lumenContourMm = {{-5, -5}, {5, -5}, {5, 5}};
  EXPECT_NEAR(planeFlow(s, vessel, plane, 400.0).lumenAreaMm2, 50.0, 4.0);
  const auto axes = analysis::planeAxes(plane.normalLps);
  EXPECT_NEAR(axes.u.cross(axes.v).dot(plane.normalLps), 1.0, 1e-12);
  EXPECT_NEAR(axes.u.dot(axes.v), 0.0, 1e-12);
}

TEST(PlaneFlow, TurningAPlaneRoundToTheFlowKeepsItsContourWhereItWas) {
  // Flow along S only where P > 0: a contour over P 2..8 mm carries it, one over P -8..-2 none.
  FlowSeries s = uniformFlow({0, 0, 0});
  for (auto& frame : s.velocityCmS)
    for (std::size_t v = 0; v < s.geometry.voxelCount(); ++v) {
      const auto ijk = s.geometry.ijkOf(v);
      if (s.geometry.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])).y() > 0.0)
        frame[2][v] = 40.0f;
    }
  const std::vector<std::uint8_t> vessel(s.geometry.voxelCount(), 1);
  MeasurementPlaneParameters upstream;
  upstream.normalLps = {0, 0, -1};  // against the flow: alongNetFlow turns it round
  upstream.radiusMm = 12.0;
  // On this normal's axes u is -P: the contour's u of -8..-2 is P 2..8.
  ASSERT_TRUE(analysis::planeAxes(upstream.normalLps).u.isApprox(Eigen::Vector3d(0, -1, 0)));
  upstream.lumenContourMm = {{-8, -3}, {-2, -3}, {-2, 3}, {-8, 3}};
  const double through = planeFlow(s, vessel, upstream, 400.0).flowRateMlS[0];
  ASSERT_GT(through, 0.5 * 40.0 * 36.0 * 0.01);
  const auto turned = alongNetFlow(upstream, s, vessel, 400.0);
  EXPECT_NEAR(turned.normalLps.z(), 1.0, 1e-12);
  EXPECT_NEAR(planeFlow(s, vessel, turned, 400.0).flowRateMlS[0], through, 1e-9);
}
