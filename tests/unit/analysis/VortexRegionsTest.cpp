// Vortex regions, their tracking over frames, and the flow metrics, on fields
// whose answers are known by construction.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flowlens/analysis/FlowMetrics.h"
#include "flowlens/analysis/VortexRegions.h"
#include "flowlens/core/Error.h"

using namespace flowlens;
using namespace flowlens::analysis;

namespace {

VolumeGeometry grid(std::array<int, 3> size, Eigen::Vector3d spacing) {
  VolumeGeometry g;
  g.size = size;
  g.spacingMm = spacing;
  g.originLps = Eigen::Vector3d(-10, 5, 30);
  return g;
}

// lambda2-like field: -value inside axis-aligned boxes [lo, hi] (voxel indices), +1 elsewhere.
struct Box {
  std::array<int, 3> lo, hi;
  float value;
};
FloatVolume boxes(const VolumeGeometry& g, const std::vector<Box>& list) {
  FloatVolume f(g.voxelCount(), 1.0f);
  for (const auto& b : list) {
    for (int k = b.lo[2]; k <= b.hi[2]; ++k)
      for (int j = b.lo[1]; j <= b.hi[1]; ++j)
        for (int i = b.lo[0]; i <= b.hi[0]; ++i) f[g.linearIndex(i, j, k)] = -b.value;
  }
  return f;
}

}  // namespace

TEST(VortexRegions, SeparateBoxesBecomeRegionsWithExactVolumeStrengthAndCentroid) {
  const auto g = grid({20, 16, 12}, {1.5, 2.0, 2.5});
  // A 4x3x2 box of -50, a 2x2x2 box of -80 (touching the first only if 26-connectivity were
  // broken: it is two voxels away), and a single voxel below the size limit.
  const auto f = boxes(g, {{{2, 2, 2}, {5, 4, 3}, 50.0f},
                           {{8, 2, 2}, {9, 3, 3}, 80.0f},
                           {{15, 12, 9}, {15, 12, 9}, 200.0f}});
  const std::vector<std::uint8_t> mask(g.voxelCount(), 1);
  const auto r = vortexRegions(g, f, mask, -10.0, VortexSide::Below, 2);
  ASSERT_EQ(r.regions.size(), 2u);
  const double voxelMl = 1.5 * 2.0 * 2.5 / 1000.0;
  EXPECT_EQ(r.regions[0].voxels, 24u);
  EXPECT_NEAR(r.regions[0].volumeMl, 24 * voxelMl, 1e-12);
  EXPECT_NEAR(r.regions[0].meanValue, -50.0, 1e-9);
  EXPECT_NEAR(r.regions[1].extremeValue, -80.0, 1e-9);
  EXPECT_NEAR(r.vortexVolumeMl, 32 * voxelMl, 1e-12);
  const Eigen::Vector3d expected = g.lpsFromIjk(Eigen::Vector3d(3.5, 3.0, 2.5));
  EXPECT_LT((r.regions[0].centroidLps - expected).norm(), 1e-9);
  EXPECT_EQ(r.labels.at(g.linearIndex(3, 3, 3)), 1);
  EXPECT_EQ(r.labels.at(g.linearIndex(9, 3, 3)), 2);
  EXPECT_EQ(r.labels.at(g.linearIndex(15, 12, 9)), 0);  // dropped: 1 voxel < 2
}

TEST(VortexRegions, DiagonalNeighboursJoinAndTheMaskCuts) {
  const auto g = grid({10, 10, 10}, {1, 1, 1});
  // Two voxels touching only at a corner are one 26-connected region.
  auto f = boxes(g, {{{2, 2, 2}, {2, 2, 2}, 5.0f}, {{3, 3, 3}, {3, 3, 3}, 5.0f}});
  std::vector<std::uint8_t> mask(g.voxelCount(), 1);
  EXPECT_EQ(vortexRegions(g, f, mask, 0.0, VortexSide::Below).regions.size(), 1u);
  // Outside the mask nothing counts.
  mask[g.linearIndex(3, 3, 3)] = 0;
  const auto r = vortexRegions(g, f, mask, 0.0, VortexSide::Below);
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_EQ(r.regions[0].voxels, 1u);
  // Above: the +1 background is the region, the boxes are not.
  const auto above = vortexRegions(g, f, mask, 0.5, VortexSide::Above);
  ASSERT_EQ(above.regions.size(), 1u);
  EXPECT_EQ(above.regions[0].voxels, g.voxelCount() - 2);
}

TEST(VortexRegions, TracksFollowOverlapAndCloseTheCardiacCycle) {
  const auto g = grid({24, 8, 8}, {1, 1, 1});
  const std::vector<std::uint8_t> mask(g.voxelCount(), 1);
  // Region A drifts one voxel per frame along i over 4 frames (always overlapping), region B
  // appears only in frame 3 and frame 0 at the far end: linked through the periodic wrap.
  std::vector<FrameVortexRegions> frames;
  for (int f = 0; f < 4; ++f) {
    std::vector<Box> list = {{{2 + f, 2, 2}, {5 + f, 4, 4}, 10.0f}};
    if (f == 0 || f == 3) list.push_back({{20, 2, 2}, {22, 4, 4}, 10.0f});
    frames.push_back(vortexRegions(g, boxes(g, list), mask, 0.0, VortexSide::Below));
  }
  auto periodic = frames;
  const auto tracks = trackVortexRegions(periodic, true);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].frames, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(tracks[1].frames, (std::vector<int>{0, 3}));
  EXPECT_EQ(periodic[0].regions[1].track, periodic[3].regions[1].track);
  // Without the wrap, B's appearances in frames 0 and 3 are two tracks.
  auto open = frames;
  EXPECT_EQ(trackVortexRegions(open, false).size(), 3u);
}

TEST(FlowMetrics, KineticEnergyAndSpeedsOfAKnownField) {
  FlowSeries s;
  s.allocate(grid({10, 8, 6}, {2.0, 1.5, 3.0}), 2);
  // Frame 0: 100 cm/s along L in a block of 4 x 4 x 2 voxels (= 0.288 ml); frame 1: (30, 40, 0)
  // everywhere, one voxel at (0, 0, 90).
  std::vector<std::uint8_t> mask(s.geometry.voxelCount(), 0);
  for (int k = 1; k <= 2; ++k)
    for (int j = 2; j <= 5; ++j)
      for (int i = 3; i <= 6; ++i) {
        const auto v = s.geometry.linearIndex(i, j, k);
        mask[v] = 1;
        s.velocityCmS[0][0][v] = 100.0f;
        s.velocityCmS[1][0][v] = 30.0f;
        s.velocityCmS[1][1][v] = 40.0f;
      }
  const auto hot = s.geometry.linearIndex(4, 3, 2);
  s.velocityCmS[1][0][hot] = 0.0f;
  s.velocityCmS[1][1][hot] = 0.0f;
  s.velocityCmS[1][2][hot] = 90.0f;
  const auto m = flowMetricsPerFrame(s, &mask);
  const double volumeMl = 32 * 2.0 * 1.5 * 3.0 / 1000.0;
  // (1/2) 1.06 g/ml x 0.288 ml x 1e4 cm^2/s^2 = 1526.4 erg = 0.15264 mJ.
  EXPECT_NEAR(m[0].kineticEnergyMilliJ, 0.5 * 1.06 * volumeMl * 1e4 * 1e-4, 1e-9);
  EXPECT_NEAR(m[0].maxVoxelSpeedCmS, 100.0, 1e-9);
  EXPECT_NEAR(m[1].maxVoxelSpeedCmS, 90.0, 1e-9);
  EXPECT_NEAR(m[0].peakVelocityCmS, 100.0, 1e-9);
  // The one hot voxel is the raw maximum but not the peak velocity: its neighbours move at 50.
  EXPECT_NEAR(m[1].peakVelocityCmS, 50.0, 1e-9);
  EXPECT_NEAR(m[1].speedPercentile99CmS, 50.0, 1e-9);  // 31 of 32 voxels move at 50
  EXPECT_NEAR(m[1].meanSpeedCmS, (31 * 50.0 + 90.0) / 32, 1e-9);
  const std::vector<std::uint8_t> empty(s.geometry.voxelCount(), 0);
  EXPECT_THROW(flowMetricsPerFrame(s, &empty), InputError);
}

// The peak velocity is the largest speed that 4 voxels of one voxel's face neighbourhood reach:
// 3 fast voxels in a row cannot set it, 4 in a plus can; voxels outside the mask do not count.
TEST(FlowMetrics, PeakVelocityNeedsFourVoxelsOfOneFaceNeighbourhood) {
  VolumeGeometry g;
  g.size = {9, 9, 9};
  std::vector<float> speed(g.voxelCount(), 20.0f);
  std::vector<std::uint8_t> mask(g.voxelCount(), 1);
  for (int i = 3; i <= 5; ++i) speed[g.linearIndex(i, 4, 4)] = 200.0f;  // a row of 3
  EXPECT_NEAR(neighbourhoodPeak(g, speed, &mask), 20.0, 1e-9);
  speed[g.linearIndex(4, 5, 4)] = 150.0f;  // the centre of the row now has 3 fast neighbours
  EXPECT_NEAR(neighbourhoodPeak(g, speed, &mask), 150.0, 1e-9);
  mask[g.linearIndex(4, 5, 4)] = 0;  // outside the vessel it does not count
  EXPECT_NEAR(neighbourhoodPeak(g, speed, &mask), 20.0, 1e-9);
  // A smooth peak is kept: a paraboloid of 100 at the centre, falling 1 % per voxel^2.
  for (std::size_t v = 0; v < speed.size(); ++v) {
    const auto ijk = g.ijkOf(v);
    const double r2 = std::pow(ijk[0] - 4, 2) + std::pow(ijk[1] - 4, 2) + std::pow(ijk[2] - 4, 2);
    speed[v] = static_cast<float>(100.0 * (1.0 - 0.01 * r2));
  }
  std::fill(mask.begin(), mask.end(), 1);
  EXPECT_NEAR(neighbourhoodPeak(g, speed, &mask), 99.0, 1e-4);  // 4th of 100, 99 x 6
}
