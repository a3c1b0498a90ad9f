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

// Within 4 voxels of the grid's faces, where the wall is capped.
bool nearGridFace(const VolumeGeometry& g, const Eigen::Vector3d& lps) {
  const Eigen::Vector3d ijk = g.ijkFromLps(lps);
  for (int a = 0; a < 3; ++a)
    if (ijk[a] < 4 || ijk[a] > g.size[a] - 5) return true;
  return false;
}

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
    if (nearGridFace(g, p)) continue;  // the wall, not the caps where the tube leaves the grid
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

// A saccular aneurysm (the aneurysm phantom's shape, phantom/Phantoms.h: a tube of 6 mm radius
// along S with a ball of 12 mm radius centred 14 mm to its P side) on the oblique anisotropic
// grid, its truth the union's signed distance: the wall must lie on the tube or the ball with
// their normals, but for the neck, where the two meet in a crease that smoothing rounds off.
TEST(VesselSurface, AnAneurysmsWallLiesOnItsTubeAndBallButForTheRoundedNeck) {
  const VolumeGeometry g = test::obliqueTestGrid();
  const Eigen::Vector3d centre =
      g.lpsFromIjk(Eigen::Vector3d(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) / 2);
  const double tubeMm = 6.0, ballMm = 12.0;
  const Eigen::Vector3d ballCentre = centre + Eigen::Vector3d(0.0, 14.0, 0.0);
  struct Nearest {
    double distanceMm;  // signed: negative inside
    Eigen::Vector3d normal;
    bool nearNeck;  // within the smoothing's reach of both surfaces
  };
  // The mask's Gaussian (SurfaceOptions::maskSmoothingVoxels) rounds a crease over about two of
  // its sigmas: two voxels of the coarsest spacing.
  const double neckMm = 2.0 * SurfaceOptions{}.maskSmoothingVoxels * g.spacingMm.maxCoeff();
  const auto truth = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d radial(p.x() - centre.x(), p.y() - centre.y(), 0.0);
    const double toTube = radial.norm() - tubeMm, toBall = (p - ballCentre).norm() - ballMm;
    const bool tube = toTube < toBall;
    return Nearest{std::min(toTube, toBall),
                   tube ? Eigen::Vector3d(radial.normalized())
                        : Eigen::Vector3d((p - ballCentre).normalized()),
                   std::abs(toTube) < neckMm && std::abs(toBall) < neckMm};
  };
  std::vector<std::uint8_t> mask(g.voxelCount(), 0);
  for (std::size_t v = 0; v < mask.size(); ++v) {
    const auto ijk = g.ijkOf(v);
    mask[v] = truth(g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2]))).distanceMm <= 0.0;
  }
  const TriangleMesh mesh = vesselSurface(g, mask, SurfaceOptions{});
  std::vector<double> distances, angles, anglesAwayFromNeck;
  double worstAwayFromNeck = 0.0;
  std::size_t neck = 0;
  for (std::size_t v = 0; v < mesh.pointsLps.size(); ++v) {
    const Eigen::Vector3d p = mesh.pointsLps[v].cast<double>();
    if (nearGridFace(g, p)) continue;
    const Nearest n = truth(p);
    distances.push_back(std::abs(n.distanceMm));
    const double cosine =
        std::clamp(mesh.normals[v].cast<double>().normalized().dot(n.normal), -1.0, 1.0);
    angles.push_back(std::acos(cosine) * kDegrees);
    if (n.nearNeck) {
      ++neck;
    } else {
      worstAwayFromNeck = std::max(worstAwayFromNeck, std::abs(n.distanceMm));
      anglesAwayFromNeck.push_back(angles.back());
    }
  }
  ASSERT_GT(distances.size(), 500u);
  std::sort(distances.begin(), distances.end());
  std::sort(angles.begin(), angles.end());
  std::sort(anglesAwayFromNeck.begin(), anglesAwayFromNeck.end());
  const double distance95 = distances[(distances.size() - 1) * 95 / 100];
  const double angle95 = angles[(angles.size() - 1) * 95 / 100];
  const double angle95AwayFromNeck = anglesAwayFromNeck[(anglesAwayFromNeck.size() - 1) * 95 / 100];
  std::cout << "aneurysm (tube R " << tubeMm << " mm, sac R " << ballMm << " mm): 95 % of "
            << distances.size() << " wall vertices within " << distance95
            << " mm of the true wall, worst away from the neck " << worstAwayFromNeck
            << " mm, worst " << distances.back() << " mm (the neck, " << neck << " vertices within "
            << neckMm << " mm of both surfaces); 95 % of normals within " << angle95 << " deg, "
            << angle95AwayFromNeck << " deg away from the neck\n";
  const double halfVoxelMm = 0.5 * g.spacingMm.minCoeff();
  EXPECT_LT(distance95, halfVoxelMm);
  EXPECT_LT(worstAwayFromNeck, halfVoxelMm);
  EXPECT_LT(angle95AwayFromNeck, 10.0);
  EXPECT_GT(angle95, angle95AwayFromNeck);  // the crease is where the normals turn
}
