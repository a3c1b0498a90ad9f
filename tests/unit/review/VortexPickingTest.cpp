// Picking a vortex along a ray: two balls on one line, seen from either end, and a ray that
// misses both.

#include <gtest/gtest.h>

#include "flowlens/review/VortexPicking.h"

using namespace flowlens;
using namespace flowlens::pipeline;
using namespace flowlens::review;

namespace {

struct TwoBalls {
  VolumeGeometry grid;
  analysis::FrameVortexRegions regions;
  int trackAt(const Eigen::Vector3d& lps) const {
    const auto ijk = grid.ijkFromLps(lps);
    const int label = regions.labels.at(grid.linearIndex(int(ijk[0]), int(ijk[1]), int(ijk[2])));
    for (const auto& r : regions.regions)
      if (r.label == label) return r.track;
    return 0;
  }
};

// Balls of radius 2.5 mm about L = 5 and L = 14 (P = S = 10) on a grid of 1.5 mm voxels,
// shifted from the origin; their tracks are 7 and 3.
TwoBalls twoBalls() {
  TwoBalls b;
  b.grid.size = {16, 16, 16};
  b.grid.spacingMm = {1.5, 1.5, 1.5};
  b.grid.originLps = {-1.0, -2.0, -3.0};
  FloatVolume values(b.grid.voxelCount(), 0.0f);
  for (std::size_t v = 0; v < values.size(); ++v) {
    const auto ijk = b.grid.ijkOf(v);
    const Eigen::Vector3d p = b.grid.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2]));
    for (double l : {5.0, 14.0})
      if ((p - Eigen::Vector3d(l, 10, 10)).norm() < 2.5) values[v] = -1.0f;
  }
  const std::vector<std::uint8_t> mask(values.size(), 1);
  b.regions = analysis::vortexRegions(b.grid, values, mask, -0.5, analysis::VortexSide::Below);
  EXPECT_EQ(b.regions.regions.size(), 2u);
  for (auto& r : b.regions.regions) r.track = r.centroidLps.x() < 10 ? 7 : 3;
  return b;
}

}  // namespace

TEST(VortexPicking, TheFirstVortexAlongTheRayIsPicked) {
  const TwoBalls b = twoBalls();
  ASSERT_EQ(b.trackAt({5, 10, 10}), 7);
  EXPECT_EQ(pickVortexTrack(b.grid, b.regions, {-100, 10, 10}, {1, 0, 0}), 7);
  EXPECT_EQ(pickVortexTrack(b.grid, b.regions, {100, 10, 10}, {-1, 0, 0}), 3);
  // Obliquely from above and in front onto the second ball's centre.
  const Eigen::Vector3d eye(14, -60, 80);
  EXPECT_EQ(pickVortexTrack(b.grid, b.regions, eye, (Eigen::Vector3d(14, 10, 10) - eye)), 3);
  EXPECT_EQ(pickVortexTrack(b.grid, b.regions, {-100, 0, 10}, {1, 0, 0}), 0);    // passes below
  EXPECT_EQ(pickVortexTrack(b.grid, b.regions, {-100, 10, 10}, {-1, 0, 0}), 0);  // looks away
}

TEST(VortexPicking, ATracksVoxelsAndTheirSurface) {
  const TwoBalls b = twoBalls();
  const auto doi = trackVoxels(b.regions, 4, 3);
  EXPECT_EQ(doi.frame, 4u);
  std::size_t expected = 0;
  for (const auto& r : b.regions.regions)
    if (r.track == 3) expected = r.voxels;
  EXPECT_EQ(doi.voxels.size(), expected);
  EXPECT_TRUE(std::is_sorted(doi.voxels.begin(), doi.voxels.end()));
  for (auto v : doi.voxels) EXPECT_EQ(b.regions.labels.at(v) != 0, true);
  EXPECT_TRUE(trackVoxels(b.regions, 4, 99).empty());
  const TriangleMesh surface = voxelSetSurface(b.grid, doi.voxels);
  ASSERT_FALSE(surface.pointsLps.empty());
  for (const auto& p : surface.pointsLps)  // around the ball at L = 14, within a voxel of it
    EXPECT_LT((p.template cast<double>() - Eigen::Vector3d(14, 10, 10)).norm(), 2.5 + 1.5);
  EXPECT_TRUE(voxelSetSurface(b.grid, {}).pointsLps.empty());
}
