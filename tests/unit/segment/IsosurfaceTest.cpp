// Vortex isosurfaces against shapes whose position is known analytically.

#include <gtest/gtest.h>

#include <cmath>

#include "TestSupport.h"
#include "flowlens/core/Geometry.h"
#include "flowlens/segment/Isosurface.h"

using namespace flowlens;
using namespace flowlens::segment;

namespace {

VolumeGeometry obliqueGrid() { return test::obliqueTestGrid(); }

Eigen::Vector3d gridCentre(const VolumeGeometry& g) {
  return g.lpsFromIjk(Eigen::Vector3d(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) / 2);
}

}  // namespace

TEST(Isosurface, SphereRegionBelowTheLevelHasItsRadiusAndOutwardNormals) {
  const auto g = obliqueGrid();
  const Eigen::Vector3d c = gridCentre(g);
  const double r = 12.0;
  FloatVolume f(g.voxelCount());
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        // Like lambda2: negative inside, level -50 at the radius r.
        const double d = (g.lpsFromIjk(Eigen::Vector3d(i, j, k)) - c).norm();
        f[g.linearIndex(i, j, k)] = static_cast<float>(d * d - r * r - 50.0);
      }
  // Without smoothing the points lie on the level set up to the linear interpolation along
  // voxel edges of a quadratic: well under 0.1 mm here.
  const auto mesh = isosurface(g, f, -50.0, true, nullptr, {0, 0.1, 0.0});
  ASSERT_GT(mesh.triangles.size(), 1000u);
  double worst = 0.0;
  for (std::size_t p = 0; p < mesh.pointsLps.size(); ++p) {
    const Eigen::Vector3d x = mesh.pointsLps[p].cast<double>();
    worst = std::max(worst, std::abs((x - c).norm() - r));
    EXPECT_GT((x - c).normalized().dot(mesh.normals[p].cast<double>()), 0.9);
  }
  EXPECT_LT(worst, 0.1);
  // Above the level is the outside of the sphere: the same surface, normals turned inwards.
  const auto outside = isosurface(g, f, -50.0, false, nullptr, {0, 0.1, 0.0});
  ASSERT_FALSE(outside.normals.empty());
  const Eigen::Vector3d x0 = outside.pointsLps[0].cast<double>();
  EXPECT_LT((x0 - c).normalized().dot(outside.normals[0].cast<double>()), -0.9);
  // Nothing below a level under the minimum.
  EXPECT_TRUE(isosurface(g, f, -1e6, true).triangles.empty());
}

TEST(Isosurface, TheMaskClosesTheSurfaceAtItsBorder) {
  const auto g = obliqueGrid();
  FloatVolume f(g.voxelCount(), -100.0f);  // vortex everywhere
  std::vector<std::uint8_t> mask(g.voxelCount(), 0);
  for (int k = 5; k <= 20; ++k)
    for (int j = 6; j <= 25; ++j)
      for (int i = 4; i <= 30; ++i) mask[g.linearIndex(i, j, k)] = 1;
  const auto mesh = isosurface(g, f, -10.0, true, &mask, {0, 0.1, 0.0});
  ASSERT_FALSE(mesh.triangles.empty());
  // Every point lies between the last masked voxel and the first unmasked one.
  for (const auto& p : mesh.pointsLps) {
    const Eigen::Vector3d ijk = g.ijkFromLps(p.cast<double>());
    EXPECT_GE(ijk[0], 3.0);
    EXPECT_LE(ijk[0], 31.0);
    EXPECT_GE(ijk[1], 5.0);
    EXPECT_LE(ijk[1], 26.0);
    EXPECT_GE(ijk[2], 4.0);
    EXPECT_LE(ijk[2], 21.0);
  }
}
