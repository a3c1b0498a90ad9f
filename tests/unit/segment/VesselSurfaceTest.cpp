// The vessel wall of an analytic tube, oblique to an anisotropic oblique grid: the voxels whose
// centres lie within R of the axis are the mask (a staircase), and the wall must lie at R with
// radial normals, as docs/methods/vessel-surface.md states.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "TestSupport.h"
#include "flowlens/segment/VesselSurface.h"

using namespace flowlens;
using namespace flowlens::segment;

namespace {

constexpr double kRadiusMm = 6.0;
constexpr double kDegrees = 180.0 / 3.14159265358979323846;

struct WallError {
  double worstRadiusErrorMm = 0.0;
  double normalAngle95Deg = 0.0;  // 95 % of the vertices are within this angle of radial
  std::size_t vertices = 0;
};

// `specks`: the mask also holds single voxels stuck on the wall (one voxel outside it) and lacks
// single voxels just inside it, as a threshold leaves them on noisy data.
WallError measureTube(const SurfaceOptions& options, bool specks = false) {
  const VolumeGeometry g = test::obliqueTestGrid();
  const Eigen::Vector3d centre =
      g.lpsFromIjk(Eigen::Vector3d(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) / 2);
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();
  const auto radial = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - centre;
    return Eigen::Vector3d(d - d.dot(axis) * axis);
  };
  std::vector<std::uint8_t> mask(g.voxelCount(), 0);
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i)
        mask[g.linearIndex(i, j, k)] =
            radial(g.lpsFromIjk(Eigen::Vector3d(i, j, k))).norm() <= kRadiusMm ? 1 : 0;
  if (specks) {
    int added = 0;
    for (int k = 6; k < g.size[2] - 6; k += 3)
      for (int j = 6; j < g.size[1] - 6; ++j)
        for (int i = 6; i < g.size[0] - 6; ++i) {
          const double r = radial(g.lpsFromIjk(Eigen::Vector3d(i, j, k))).norm();
          auto& m = mask[g.linearIndex(i, j, k)];
          if ((i + j) % 7 == 0 && r > kRadiusMm && r < kRadiusMm + 1.2 && !m && added % 2 == 0) {
            m = 1;  // a speck out
            ++added;
          } else if ((i + 2 * j) % 11 == 0 && r < kRadiusMm && r > kRadiusMm - 1.2 && m &&
                     added % 2 == 1) {
            m = 0;  // a pit in
            ++added;
          }
        }
  }
  const TriangleMesh mesh = vesselSurface(g, mask, options);
  WallError e;
  std::vector<double> angles;
  for (std::size_t v = 0; v < mesh.pointsLps.size(); ++v) {
    const Eigen::Vector3d p = mesh.pointsLps[v].cast<double>();
    // The wall, not the caps where the tube leaves the grid.
    const Eigen::Vector3d ijk = g.ijkFromLps(p);
    bool nearBorder = false;
    for (int a = 0; a < 3; ++a) nearBorder = nearBorder || ijk[a] < 4 || ijk[a] > g.size[a] - 5;
    if (nearBorder) continue;
    const Eigen::Vector3d r = radial(p);
    e.worstRadiusErrorMm = std::max(e.worstRadiusErrorMm, std::abs(r.norm() - kRadiusMm));
    const double cosine =
        std::clamp(mesh.normals[v].cast<double>().normalized().dot(r.normalized()), -1.0, 1.0);
    angles.push_back(std::acos(cosine) * kDegrees);
  }
  e.vertices = angles.size();
  std::sort(angles.begin(), angles.end());
  if (!angles.empty()) e.normalAngle95Deg = angles[(angles.size() - 1) * 95 / 100];
  return e;
}

}  // namespace

TEST(VesselSurface, SpecksAndPitsOfTheMaskDoNotMakeSpikesAndPits) {
  SurfaceOptions unsmoothedMask;
  unsmoothedMask.maskSmoothingVoxels = 0.0;
  const WallError before = measureTube(unsmoothedMask, true);
  const WallError after = measureTube(SurfaceOptions{}, true);
  std::cout << "oblique tube with specks and pits: mask contoured as it is: worst radius error "
            << before.worstRadiusErrorMm << " mm, 95 % of normals within "
            << before.normalAngle95Deg << " deg; smoothed mask: " << after.worstRadiusErrorMm
            << " mm, " << after.normalAngle95Deg << " deg\n";
  EXPECT_LT(after.worstRadiusErrorMm, 0.5 * test::obliqueTestGrid().spacingMm.minCoeff());
  EXPECT_LT(after.normalAngle95Deg, 10.0);
  EXPECT_GT(before.worstRadiusErrorMm, 2.0 * after.worstRadiusErrorMm) << "the spikes were there";
}

TEST(VesselSurface, AnObliqueTubesWallLiesAtItsRadiusWithRadialNormals) {
  const double halfVoxelMm = 0.5 * test::obliqueTestGrid().spacingMm.minCoeff();
  SurfaceOptions unsmoothedMask;
  unsmoothedMask.maskSmoothingVoxels = 0.0;
  const WallError before = measureTube(unsmoothedMask);
  const WallError after = measureTube(SurfaceOptions{});
  std::cout << "oblique tube, R " << kRadiusMm
            << " mm: mask contoured as it is: worst radius error " << before.worstRadiusErrorMm
            << " mm, 95 % of normals within " << before.normalAngle95Deg
            << " deg; smoothed mask (sigma " << SurfaceOptions{}.maskSmoothingVoxels
            << " voxel): " << after.worstRadiusErrorMm << " mm, " << after.normalAngle95Deg
            << " deg (" << after.vertices << " vertices)\n";
  ASSERT_GT(after.vertices, 500u);
  EXPECT_LT(after.worstRadiusErrorMm, halfVoxelMm);
  EXPECT_LT(after.normalAngle95Deg, 10.0);
  // The staircase the smoothing removes is there without it.
  EXPECT_GT(before.normalAngle95Deg, after.normalAngle95Deg);
}
