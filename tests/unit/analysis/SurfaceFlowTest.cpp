// The surface velocity of the flow texture on fields with known values: the inset, the
// tangential part, the interpolation in time across the cycle's end; the time of the peak speed
// on a travelling pulse; and edge distances.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flowlens/analysis/SurfaceColour.h"
#include "flowlens/analysis/SurfaceFlow.h"
#include "flowlens/core/Error.h"

using namespace flowlens;

namespace {

// 20^3 voxels of 2 mm from the origin, 4 frames; v = (frame + 1) * (0, x / 10, 3) cm/s, x = L mm.
FlowSeries shearFlow() {
  FlowSeries s;
  VolumeGeometry g;
  g.size = {20, 20, 20};
  g.spacingMm = {2, 2, 2};
  s.allocate(g, 4);
  s.triggerTimesMs = {0, 100, 200, 300};
  for (std::size_t f = 0; f < 4; ++f)
    for (int k = 0; k < 20; ++k)
      for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 20; ++i) {
          const auto v = g.linearIndex(i, j, k);
          s.velocityCmS[f][1][v] = float(f + 1) * (2.0f * float(i)) / 10.0f;
          s.velocityCmS[f][2][v] = float(f + 1) * 3.0f;
        }
  return s;
}

// One triangle in the plane L = 20 mm, normal +L (outward).
TriangleMesh wallAtL20() {
  TriangleMesh m;
  m.pointsLps = {{20, 10, 10}, {20, 20, 10}, {20, 10, 20}};
  m.normals.assign(3, Eigen::Vector3f(1, 0, 0));
  m.triangles = {{0, 1, 2}};
  return m;
}

}  // namespace

TEST(SurfaceFlow, SamplesInsideAlongTheNormalAndKeepsTheTangentialPart) {
  const FlowSeries s = shearFlow();
  TriangleMesh m = wallAtL20();
  const auto atWall = analysis::surfaceVelocity(s, m, 0.0, 0.0);
  const auto inside = analysis::surfaceVelocity(s, m, 0.0, 6.0);  // at L = 14 mm
  for (int v = 0; v < 3; ++v) {
    EXPECT_NEAR(atWall[v][1], 2.0, 1e-5);
    EXPECT_NEAR(inside[v][1], 1.4, 1e-5);
    EXPECT_NEAR(inside[v][2], 3.0, 1e-5);
    EXPECT_NEAR(inside[v][0], 0.0, 1e-6);
  }
  // A normal along S: the S component is through the wall and goes.
  m.normals.assign(3, Eigen::Vector3f(0, 0, 1));
  const auto tangential = analysis::surfaceVelocity(s, m, 0.0, 0.0);
  EXPECT_NEAR(tangential[0][2], 0.0, 1e-6);
  EXPECT_NEAR(tangential[0][1], 2.0, 1e-5);
  const auto speed =
      analysis::surfaceTexturing(s, m, 0.0, 0.0, analysis::SurfaceColouring::Speed).colourValues;
  EXPECT_NEAR(speed[0], 2.0, 1e-5);
}

TEST(SurfaceFlow, InterpolatesLinearlyInTimeAndWrapsAroundTheCycle) {
  const FlowSeries s = shearFlow();
  const TriangleMesh m = wallAtL20();
  EXPECT_NEAR(analysis::surfaceVelocity(s, m, 1.25, 0.0)[0][2], 3.0 * 2.25, 1e-5);
  // Between the last frame (4 x 3 cm/s) and the first (1 x 3 cm/s).
  EXPECT_NEAR(analysis::surfaceVelocity(s, m, 3.5, 0.0)[0][2], 3.0 * 2.5, 1e-5);
  EXPECT_THROW(analysis::surfaceVelocity(s, m, 4.0, 0.0), InputError);
  EXPECT_THROW(analysis::surfaceVelocity(s, m, 0.0, -1.0), InputError);
}

TEST(SurfaceFlow, EdgeDistancesAlongAGrid) {
  // A 3 x 3 grid of 10 mm squares, each split along one diagonal.
  TriangleMesh m;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      m.pointsLps.emplace_back(10.0f * float(i), 10.0f * float(j), 0.0f);
      m.normals.emplace_back(0, 0, 1);
    }
  for (std::uint32_t j = 0; j < 3; ++j)
    for (std::uint32_t i = 0; i < 3; ++i) {
      const std::uint32_t a = 4 * j + i;
      m.triangles.push_back({a, a + 1, a + 5});
      m.triangles.push_back({a, a + 5, a + 4});
    }
  m.pointsLps.emplace_back(99.0f, 99.0f, 0.0f);  // on no triangle
  m.normals.emplace_back(0, 0, 1);
  const auto d = analysis::edgeDistanceMm(m, {0});
  EXPECT_FLOAT_EQ(d[0], 0.0f);
  EXPECT_FLOAT_EQ(d[3], 30.0f);                         // along the first row
  EXPECT_NEAR(d[15], 3.0f * std::sqrt(200.0f), 1e-3f);  // along the diagonals
  EXPECT_NEAR(d[7], std::sqrt(200.0f) + 20.0f, 1e-3f);  // (30, 10): one diagonal, two edges
  EXPECT_TRUE(std::isinf(d[16]));
}

namespace {

// When the pulse of the travelling-wave field below passes L = x mm: 213 ms + 31 ms/mm, wrapped
// into the cycle [20, 1020) ms. Off the frames, so that only an interpolation between frames
// gets it.
double arrivalMs(double x) { return 20.0 + std::fmod(193.0 + 31.0 * x, 1000.0); }

// 40 x 8 x 8 voxels of 2 mm, 20 frames 50 ms apart from 20 ms; v along L is a Gaussian pulse
// in time (sigma 80 ms, cyclic) that reaches L = x at arrivalMs(x), 60 cm/s at its peak.
FlowSeries travellingPulse() {
  FlowSeries s;
  VolumeGeometry g;
  g.size = {40, 8, 8};
  g.spacingMm = {2, 2, 2};
  s.allocate(g, 20);
  for (int f = 0; f < 20; ++f) s.triggerTimesMs[f] = 20.0 + 50.0 * f;
  for (int f = 0; f < 20; ++f)
    for (int k = 0; k < 8; ++k)
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 40; ++i) {
          double late = s.triggerTimesMs[f] - arrivalMs(2.0 * i);
          late -= 1000.0 * std::round(late / 1000.0);
          s.velocityCmS[f][0][g.linearIndex(i, j, k)] =
              static_cast<float>(60.0 * std::exp(-0.5 * late * late / (80.0 * 80.0)));
        }
  return s;
}

}  // namespace

TEST(SurfaceFlow, PeakSpeedTimeFindsATravellingPulseBetweenFrames) {
  const FlowSeries s = travellingPulse();
  EXPECT_DOUBLE_EQ(analysis::cycleLengthMs(s), 1000.0);
  // Vertices on voxel centres along L (P = S = 8 mm), the wall's normal along P.
  TriangleMesh m;
  for (int i = 1; i < 39; ++i) {
    m.pointsLps.emplace_back(2.0f * float(i), 8.0f, 8.0f);
    m.normals.emplace_back(0, 1, 0);
  }
  const auto peak = analysis::peakSpeedTimeMs(s, m, 0.0);
  ASSERT_EQ(peak.size(), m.pointsLps.size());
  double worstMs = 0.0;
  for (std::size_t v = 0; v < peak.size(); ++v) {
    const double truth = arrivalMs(m.pointsLps[v][0]);
    double error = peak[v] - truth;
    error -= 1000.0 * std::round(error / 1000.0);  // across the cycle's end
    worstMs = std::max(worstMs, std::abs(error));
    EXPECT_GE(peak[v], 20.0f);
    EXPECT_LT(peak[v], 1020.0f);
  }
  // The nearest frame alone is up to 25 ms off; the parabola through three frames of a pulse
  // 1.6 frames wide, a few ms.
  EXPECT_LT(worstMs, 5.0);
}

TEST(SurfaceFlow, NearestVertex) {
  const TriangleMesh m = wallAtL20();
  EXPECT_EQ(analysis::nearestVertex(m, {21, 19, 11}), 1u);
  EXPECT_EQ(analysis::nearestVertex(m, {0, 0, 30}), 2u);
  EXPECT_THROW(analysis::nearestVertex(TriangleMesh{}, {0, 0, 0}), InputError);
}

TEST(SurfaceColour, NamesUnitsAndTheRangeAViewStartsFrom) {
  using analysis::SurfaceColouring;
  for (auto c :
       {SurfaceColouring::Speed, SurfaceColouring::PeakSpeedTime, SurfaceColouring::Distance})
    EXPECT_EQ(analysis::parseSurfaceColouring(analysis::surfaceColouringName(c)), c);
  EXPECT_EQ(analysis::surfaceColouringUnit(SurfaceColouring::PeakSpeedTime), "ms");
  EXPECT_THROW(analysis::parseSurfaceColouring("hue"), InputError);
  const FlowSeries s = travellingPulse();  // frames from 20 ms, 50 ms apart
  const auto time = analysis::defaultColourRange(SurfaceColouring::PeakSpeedTime, {}, s);
  EXPECT_FLOAT_EQ(time.first, 20.0f);
  EXPECT_FLOAT_EQ(time.second, 1020.0f);
  const float unreached = std::numeric_limits<float>::infinity();
  const auto distance =
      analysis::defaultColourRange(SurfaceColouring::Distance, {0.0f, 35.0f, unreached}, s);
  EXPECT_FLOAT_EQ(distance.first, 0.0f);
  EXPECT_FLOAT_EQ(distance.second, 35.0f);
}
