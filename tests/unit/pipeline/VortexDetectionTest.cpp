// The vortex detection stage on analytic flows: residual vorticity of the gradient averaged over
// three frames (weights 1/4, 1/2, 1/4, the cycle periodic) and its noise level, and its regions
// kept off the grid's noisy border layers. A solid-body rotation about the S axis at Omega 1/s
// has vorticity 2 Omega and residual vorticity 2 Omega, and its gradient is linear, so the
// Gaussian derivative reproduces it exactly away from the vessel wall.

#include <gtest/gtest.h>

#include <cmath>

#include "VortexDetection.h"

using namespace flowlens;
using namespace flowlens::pipeline;

namespace {

constexpr int kSize = 24;  // voxels along each axis, 2 mm
constexpr int kFrames = 8;
constexpr double kOmega = 50.0;     // 1/s, in frame 0 only
constexpr double kRadiusMm = 11.0;  // the vessel: a cylinder along S through the whole grid

struct RotationCase {
  FlowSeries series;
  std::vector<std::uint8_t> vessel;
};

RotationCase rotationInFrameZero() {
  RotationCase c;
  VolumeGeometry g;
  g.size = {kSize, kSize, kSize};
  g.spacingMm = Eigen::Vector3d::Constant(2.0);
  g.originLps = Eigen::Vector3d::Constant(-(kSize - 1));  // centred on 0
  c.series.allocate(g, kFrames);
  for (int f = 0; f < kFrames; ++f) c.series.triggerTimesMs[f] = 50.0 * f;
  c.vessel.assign(g.voxelCount(), 0);
  for (int k = 0; k < kSize; ++k)
    for (int j = 0; j < kSize; ++j)
      for (int i = 0; i < kSize; ++i) {
        const Eigen::Vector3d x = g.lpsFromIjk(Eigen::Vector3d(i, j, k));
        if (std::hypot(x.x(), x.y()) > kRadiusMm) continue;
        const std::size_t v = g.linearIndex(i, j, k);
        c.vessel[v] = 1;
        // v = Omega e_S x r, r in mm, 0.1 cm per mm.
        c.series.velocityCmS[0][0][v] = static_cast<float>(-kOmega * x.y() * 0.1);
        c.series.velocityCmS[0][1][v] = static_cast<float>(kOmega * x.x() * 0.1);
      }
  return c;
}

VelocityNoise smallNoise(bool independentFrames) {
  VelocityNoise n;
  n.measuredCmS = 1.0;
  n.independentFrames = independentFrames;
  return n;
}

// The residual vorticity on the axis, in the middle slice, per frame.
std::vector<double> residualVorticityOnAxis(const VortexDetection& d, const VolumeGeometry& g) {
  const std::size_t axis = g.linearIndex(kSize / 2, kSize / 2, kSize / 2);
  std::vector<double> out;
  for (int f = 0; f < kFrames; ++f) out.push_back(d.criteria.at(1).field.dense(f)[axis]);
  return out;
}

VortexDetection detect(const RotationCase& c, bool timeAverage, bool independentFrames = true) {
  CaseParameters p;
  p.vortices.residualVorticityTimeAverage = timeAverage;
  return detail::detectVortices(c.series, c.vessel, smallNoise(independentFrames), p, Progress());
}

}  // namespace

TEST(VortexDetection, PerFrameResidualVorticityOfARotationIsTwiceItsAngularVelocity) {
  const auto c = rotationInFrameZero();
  const auto rv = residualVorticityOnAxis(detect(c, false), c.series.geometry);
  EXPECT_NEAR(rv[0], 2.0 * kOmega, 1e-3 * kOmega);
  for (int f = 1; f < kFrames; ++f) EXPECT_NEAR(rv[f], 0.0, 1e-6) << "frame " << f;
}

TEST(VortexDetection, TimeAveragedResidualVorticityWeighsTheNeighboursAQuarterAcrossTheCycleEnd) {
  const auto c = rotationInFrameZero();
  const auto d = detect(c, true);
  const auto rv = residualVorticityOnAxis(d, c.series.geometry);
  EXPECT_NEAR(rv[0], 0.5 * 2.0 * kOmega, 1e-3 * kOmega);
  EXPECT_NEAR(rv[1], 0.25 * 2.0 * kOmega, 1e-3 * kOmega);
  EXPECT_NEAR(rv[kFrames - 1], 0.25 * 2.0 * kOmega, 1e-3 * kOmega);  // the periodic wrap
  for (int f = 2; f < kFrames - 1; ++f) EXPECT_NEAR(rv[f], 0.0, 1e-6) << "frame " << f;
  EXPECT_NE(d.criteria.at(1).summary()["gradient"].get<std::string>(), "each frame's");
}

TEST(VortexDetection, TheAverageOfIndependentFramesHasSqrtSixQuartersOfTheirNoiseLevel) {
  const auto c = rotationInFrameZero();
  const double perFrame = detect(c, false).criteria.at(1).noiseLevel;
  EXPECT_GT(perFrame, 0.0);
  EXPECT_NEAR(detect(c, true).criteria.at(1).noiseLevel / perFrame, std::sqrt(6.0) / 4.0, 1e-9);
  // After POD the frames' noise is not independent: the level is not lowered.
  EXPECT_NEAR(detect(c, true, false).criteria.at(1).noiseLevel / perFrame, 1.0, 1e-9);
}

TEST(VortexDetection, ResidualVorticityRegionsStayOffTheGridsNoisyBorderLayers) {
  const auto c = rotationInFrameZero();
  const auto d = detect(c, false);
  const int layers = analysis::noisyBorderLayers(CaseParameters().derivatives);
  ASSERT_EQ(layers, 2);  // Gaussian sigma 1 voxel (analysis tests measure it on noise)
  EXPECT_EQ(d.criteria.at(1).summary()["grid_border_layers_left_out"].get<int>(), layers);
  const auto slicesOf = [&](const analysis::RegionLabels& labels) {
    std::vector<int> count(kSize, 0);
    for (std::size_t v : labels.voxels()) ++count[static_cast<std::size_t>(v / (kSize * kSize))];
    return count;
  };
  const auto rv = slicesOf(d.criteria.at(1).regions[0].labels);
  const auto lambda2 = slicesOf(d.criteria.at(0).regions[0].labels);
  for (int k = 0; k < kSize; ++k) {
    const bool border = k < layers || k >= kSize - layers;
    EXPECT_EQ(rv[k] == 0, border) << "slice " << k;
    // lambda2 gives the extent: its region, confirmed inside, reaches the border.
    EXPECT_GT(lambda2[k], 0) << "slice " << k;
  }
}
