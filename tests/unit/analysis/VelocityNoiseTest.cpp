// The velocity noise the vortex levels use, measured before the filter: the frames' noise
// correlation comes from static tissue away from the vessel, not from the flow in and next to it.
// The study: bright tissue (magnitude 100, Gaussian magnitude noise 1, so the noise is measured
// from the tissue's spread over time) with the white velocity noise that SNR gives at VENC 150
// (sqrt 2 VENC / (pi SNR) = 0.675 cm/s), a vessel with a pulsatile flow
// (neighbouring frames alike), and a rim of slower pulsatile flow just outside the vessel mask,
// as partial volume and a segmentation's edge leave.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flowlens/analysis/FlowFilter.h"

using namespace flowlens;

namespace {

constexpr std::size_t kFrames = 20;
constexpr double kPi = 3.14159265358979323846;
const float kVelocityNoiseCmS = static_cast<float>(std::sqrt(2.0) * 150.0 / (kPi * 100.0));

struct Study {
  FlowSeries series;
  std::vector<std::uint8_t> vessel;
};

Study pulsatileVesselInTissue() {
  Study st;
  auto& s = st.series;
  s.geometry.size = {40, 40, 12};
  s.geometry.spacingMm = Eigen::Vector3d::Constant(2.0);
  s.allocate(s.geometry, kFrames);
  for (auto& axis : s.encoding) axis.vencCmS = 150.0;
  for (std::size_t t = 0; t < kFrames; ++t) s.triggerTimesMs[t] = 40.0 * static_cast<double>(t);
  std::mt19937 random(11);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  st.vessel.assign(s.geometry.voxelCount(), 0);
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) {
        const std::size_t v = s.geometry.linearIndex(i, j, k);
        const double r = std::hypot(i - 19.5, j - 19.5);
        st.vessel[v] = r <= 6.0;
        const double flow = r <= 6.0 ? 50.0 : r <= 8.0 ? 15.0 : 0.0;  // cm/s, the rim's slower
        for (std::size_t t = 0; t < kFrames; ++t) {
          s.magnitude[t][v] = 100.0f + normal(random);
          const double wave = std::sin(2.0 * kPi * static_cast<double>(t) / kFrames);
          for (int c = 0; c < 3; ++c)
            s.velocityCmS[t][c][v] =
                kVelocityNoiseCmS * normal(random) + (c == 2 ? float(flow * wave) : 0.0f);
        }
      }
  return st;
}

}  // namespace

TEST(VelocityNoise, FrameCorrelationIsMeasuredInTissueAwayFromTheVessel) {
  const auto st = pulsatileVesselInTissue();
  const auto noise = analysis::measureVelocityNoise(st.series, st.vessel, {});
  EXPECT_GT(noise.measuredCmS, 0.0);
  EXPECT_GT(noise.frameCorrelation.voxels, 10000u);
  // White noise: only the mean's share, -1 / (frames - 1); the vessel's or the rim's pulsatile
  // flow would give up to cos(2 pi / 20) = 0.95.
  EXPECT_NEAR(noise.frameCorrelation.lag1, -1.0 / (kFrames - 1), 0.02);
  EXPECT_NEAR(noise.frameCorrelation.lag2, -1.0 / (kFrames - 1), 0.02);
}
