// The surface velocity of the flow texture on fields with known values: the inset, the
// tangential part, the interpolation in time across the cycle's end; and edge distances.

#include <gtest/gtest.h>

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
  EXPECT_NEAR(analysis::magnitudes(tangential)[0], 2.0, 1e-5);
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
