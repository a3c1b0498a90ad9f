// How alike neighbouring frames' velocity noise is, against noise whose correlation is known by
// construction: white noise (independent frames), and a periodic moving average of two white
// frames, n_t = (e_t + e_(t-1)) / sqrt 2, whose correlation is 1/2 at lag 1 and 0 at lag 2, as a
// scanner sharing half of the k-space lines between neighbouring frames would give.

#include <gtest/gtest.h>

#include <random>

#include "flowlens/preprocess/NoiseEstimate.h"

using namespace flowlens;

namespace {

constexpr std::size_t kFrames = 64;

FlowSeries noiseSeries(bool shareNeighbours) {
  FlowSeries s;
  s.geometry.size = {10, 10, 4};
  s.allocate(s.geometry, kFrames);
  std::mt19937 random(3);
  std::normal_distribution<float> normal(0.0f, 2.0f);
  std::vector<float> e(kFrames);
  for (std::size_t v = 0; v < s.geometry.voxelCount(); ++v)
    for (int c = 0; c < 3; ++c) {
      for (auto& x : e) x = normal(random);
      for (std::size_t t = 0; t < kFrames; ++t)
        s.velocityCmS[t][c][v] =
            shareNeighbours ? (e[t] + e[(t + kFrames - 1) % kFrames]) / std::sqrt(2.0f) : e[t];
    }
  return s;
}

}  // namespace

TEST(FrameNoiseCorrelation, IndependentFramesGiveTheMeansShareOnly) {
  const auto s = noiseSeries(false);
  const auto r =
      preprocess::frameNoiseCorrelation(s, std::vector<std::uint8_t>(s.geometry.voxelCount(), 1));
  EXPECT_EQ(r.voxels, 400u);
  const double meansShare = -1.0 / (kFrames - 1);
  EXPECT_NEAR(r.lag1, meansShare, 0.02);
  EXPECT_NEAR(r.lag2, meansShare, 0.02);
}

TEST(FrameNoiseCorrelation, NeighboursSharingHalfTheirNoiseCorrelateByAHalf) {
  const auto s = noiseSeries(true);
  const auto r =
      preprocess::frameNoiseCorrelation(s, std::vector<std::uint8_t>(s.geometry.voxelCount(), 1));
  EXPECT_NEAR(r.lag1, 0.5, 0.04);
  EXPECT_NEAR(r.lag2, 0.0, 0.04);
}

TEST(FrameNoiseCorrelation, TooFewVoxelsOrFramesAreNotMeasured) {
  const auto s = noiseSeries(true);
  std::vector<std::uint8_t> few(s.geometry.voxelCount(), 0);
  std::fill(few.begin(), few.begin() + preprocess::kMinCorrelationVoxels - 1, 1);
  EXPECT_EQ(preprocess::frameNoiseCorrelation(s, few).voxels, 0u);
  FlowSeries two;
  two.geometry.size = {10, 10, 4};
  two.allocate(two.geometry, 2);
  EXPECT_EQ(preprocess::frameNoiseCorrelation(
                two, std::vector<std::uint8_t>(two.geometry.voxelCount(), 1))
                .voxels,
            0u);
}
