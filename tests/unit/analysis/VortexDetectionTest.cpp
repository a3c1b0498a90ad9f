// The vortex detection stage on analytic flows: residual vorticity of the gradient averaged over
// three frames (weights 1/4, 1/2, 1/4, the cycle periodic) where they lie within the window, and
// its noise level, and its regions kept off the grid's noisy border layers. A solid-body rotation
// about the S axis at Omega 1/s has vorticity 2 Omega and residual vorticity 2 Omega, and its
// gradient is linear, so the Gaussian derivative reproduces it exactly away from the vessel wall.

#include <gtest/gtest.h>

#include <cmath>

#include "flowlens/analysis/VortexDetection.h"

using namespace flowlens;
using namespace flowlens::analysis;

namespace {

constexpr int kFrames = 8;
constexpr double kOmega = 50.0;     // 1/s, in the rotating frames
constexpr double kRadiusMm = 13.0;  // the vessel: a cylinder along S through the whole grid, its
                                    // wall beyond the derivative kernels' reach from the axis

struct RotationCase {
  FlowSeries series;
  std::vector<std::uint8_t> vessel;
};

// A rotation about S in `rotating` frames (none in the others) on a grid of 2 mm voxels centred
// on 0, inside the cylinder, or everywhere with `wholeGrid` (the vessel then fills the grid).
RotationCase rotation(const std::vector<int>& rotating, int frames = kFrames,
                      std::array<int, 3> size = {24, 24, 24}, bool wholeGrid = false) {
  RotationCase c;
  VolumeGeometry g;
  g.size = size;
  g.spacingMm = Eigen::Vector3d::Constant(2.0);
  for (int a = 0; a < 3; ++a) g.originLps[a] = -(size[a] - 1);
  c.series.allocate(g, static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) c.series.triggerTimesMs[f] = 50.0 * f;
  c.vessel.assign(g.voxelCount(), 0);
  for (int k = 0; k < size[2]; ++k)
    for (int j = 0; j < size[1]; ++j)
      for (int i = 0; i < size[0]; ++i) {
        const Eigen::Vector3d x = g.lpsFromIjk(Eigen::Vector3d(i, j, k));
        if (!wholeGrid && std::hypot(x.x(), x.y()) > kRadiusMm) continue;
        const std::size_t v = g.linearIndex(i, j, k);
        c.vessel[v] = 1;
        for (int f : rotating) {  // v = Omega e_S x r, r in mm, 0.1 cm per mm
          c.series.velocityCmS[f][0][v] = static_cast<float>(-kOmega * x.y() * 0.1);
          c.series.velocityCmS[f][1][v] = static_cast<float>(kOmega * x.x() * 0.1);
        }
      }
  return c;
}

VortexDetection detect(const RotationCase& c, bool timeAverage, double noiseCmS = 1.0,
                       bool independentFrames = true, double lag1 = 0.0, double lag2 = 0.0) {
  VortexParameters p;
  p.residualVorticityTimeWindowMs = timeAverage ? 1e9 : 0.0;
  VelocityNoise noise;
  noise.measuredCmS = noiseCmS;
  noise.independentFrames = independentFrames;
  noise.frameCorrelation = {lag1, lag2, 1000};
  const double rrMs = 50.0 * static_cast<double>(c.series.frameCount());
  return analysis::detectVortices(c.series, c.vessel, noise, p, kVortexDerivatives, rrMs,
                                  Progress());
}

// The residual vorticity in the middle voxel (on the axis), per frame.
std::vector<double> residualVorticityOnAxis(const VortexDetection& d, const RotationCase& c) {
  const auto& g = c.series.geometry;
  const std::size_t axis = g.linearIndex(g.size[0] / 2, g.size[1] / 2, g.size[2] / 2);
  std::vector<double> out;
  for (std::size_t f = 0; f < c.series.frameCount(); ++f)
    out.push_back(d.criteria.at(1).field.dense(f)[axis]);
  return out;
}

}  // namespace

TEST(VortexDetection, PerFrameResidualVorticityOfARotationIsTwiceItsAngularVelocity) {
  const auto c = rotation({0});
  const auto rv = residualVorticityOnAxis(detect(c, false), c);
  EXPECT_NEAR(rv[0], 2.0 * kOmega, 1e-3 * kOmega);
  for (int f = 1; f < kFrames; ++f) EXPECT_NEAR(rv[f], 0.0, 1e-6) << "frame " << f;
}

TEST(VortexDetection, TimeAveragedResidualVorticityWeighsTheNeighboursAQuarterAcrossTheCycleEnd) {
  const auto first = rotation({0});
  const auto d = detect(first, true);
  auto rv = residualVorticityOnAxis(d, first);
  EXPECT_NEAR(rv[0], 0.5 * 2.0 * kOmega, 1e-3 * kOmega);
  EXPECT_NEAR(rv[1], 0.25 * 2.0 * kOmega, 1e-3 * kOmega);
  EXPECT_NEAR(rv[kFrames - 1], 0.25 * 2.0 * kOmega, 1e-3 * kOmega);  // the wrap at the end
  for (int f = 2; f < kFrames - 1; ++f) EXPECT_NEAR(rv[f], 0.0, 1e-6) << "frame " << f;
  EXPECT_NE(d.criteria.at(1).summary()["gradient"].get<std::string>(), "each frame's");
  const auto last = rotation({kFrames - 1});
  rv = residualVorticityOnAxis(detect(last, true), last);
  EXPECT_NEAR(rv[0], 0.25 * 2.0 * kOmega, 1e-3 * kOmega);  // the wrap at the start
  EXPECT_NEAR(rv[kFrames - 2], 0.25 * 2.0 * kOmega, 1e-3 * kOmega);
  EXPECT_NEAR(rv[1], 0.0, 1e-6);
}

TEST(VortexDetection, WithFewerThanThreeFramesResidualVorticityIsPerFrame) {
  const auto c = rotation({0}, 2);
  const auto rv = residualVorticityOnAxis(detect(c, true), c);
  EXPECT_NEAR(rv[0], 2.0 * kOmega, 1e-3 * kOmega);
  EXPECT_NEAR(rv[1], 0.0, 1e-6);
}

TEST(VortexDetection, TheAverageOfIndependentFramesHasSqrtSixQuartersOfTheirNoiseLevel) {
  const auto c = rotation({0});
  const double perFrame = detect(c, false).criteria.at(1).noiseLevel;
  EXPECT_GT(perFrame, 0.0);
  EXPECT_NEAR(detect(c, true).criteria.at(1).noiseLevel / perFrame, std::sqrt(6.0) / 4.0, 1e-9);
  // After POD the frames' noise is not independent: the level is not lowered.
  EXPECT_NEAR(detect(c, true, 1.0, false).criteria.at(1).noiseLevel / perFrame, 1.0, 1e-9);
  // Noise that puts the per-frame level at 30 1/s: frame 1's averaged residual vorticity (25 1/s)
  // lies between it and the averaged level (18.4): it may pass, so it is computed (the shortcut
  // that leaves RV at 0 where |vorticity| cannot reach the level uses the averaged level).
  const double noise = 30.0 / perFrame;
  const auto d = detect(c, true, noise);
  EXPECT_NEAR(residualVorticityOnAxis(d, c)[1], 0.25 * 2.0 * kOmega, 1e-3 * kOmega);
}

// Var(sum w_t n_t) = sigma^2 (sum w^2 + 2 rho_1 (w0 w1 + w1 w2) + 2 rho_2 w0 w2).
TEST(VortexDetection, FramesWithAlikeNoiseLowerTheAveragesLevelLess) {
  const auto c = rotation({0});
  const double perFrame = detect(c, false).criteria.at(1).noiseLevel;
  const auto ratio = [&](double lag1, double lag2) {
    return detect(c, true, 1.0, true, lag1, lag2).criteria.at(1).noiseLevel / perFrame;
  };
  EXPECT_NEAR(ratio(0.5, 0.0), std::sqrt(6.0 / 16.0 + 0.5 * 0.5), 1e-9);
  EXPECT_NEAR(ratio(0.5, 0.25), std::sqrt(6.0 / 16.0 + 0.5 * 0.5 + 0.25 / 8.0), 1e-9);
  EXPECT_NEAR(ratio(1.0, 1.0), 1.0, 1e-9);                       // the same noise in every frame
  EXPECT_NEAR(ratio(-0.07, -0.07), std::sqrt(6.0) / 4.0, 1e-9);  // the mean's share: as 0
}

TEST(VortexDetection, ResidualVorticityRegionsStayOffTheGridsNoisyBorderLayers) {
  const auto c = rotation({0}, kFrames, {24, 24, 24}, true);  // the whole grid turns
  const auto d = detect(c, false);
  const auto& g = c.series.geometry;
  const int layers = analysis::noisyBorderLayers(kVortexDerivatives);
  ASSERT_EQ(layers, 2);  // Gaussian sigma 1 voxel (analysis tests measure it on noise)
  EXPECT_EQ(d.criteria.at(1).summary()["grid_border_layers_left_out"].get<int>(), layers);
  const auto rv = d.criteria.at(1).regions[0].labels.mask(g.voxelCount());
  const auto lambda2 = d.criteria.at(0).regions[0].labels.mask(g.voxelCount());
  std::size_t lambda2OnBorder = 0;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const int fromBorder =
            std::min({i, j, k, g.size[0] - 1 - i, g.size[1] - 1 - j, g.size[2] - 1 - k});
        const std::size_t v = g.linearIndex(i, j, k);
        EXPECT_EQ(rv[v] != 0, fromBorder >= layers) << i << " " << j << " " << k;
        lambda2OnBorder += fromBorder == 0 && lambda2[v];
      }
  // lambda2 gives the extent: its region, confirmed inside, reaches the border.
  EXPECT_GT(lambda2OnBorder, 0u);
}

TEST(VortexDetection, AThinSlabKeepsItsBorderSlices) {
  // 6 slices are no more than 4 times the 2 layers: along S nothing is left out.
  const auto c = rotation({0}, kFrames, {24, 24, 6}, true);
  const auto d = detect(c, false);
  const auto& g = c.series.geometry;
  const auto rv = d.criteria.at(1).regions[0].labels.mask(g.voxelCount());
  EXPECT_NE(rv[g.linearIndex(12, 12, 0)], 0);
  EXPECT_NE(rv[g.linearIndex(12, 12, 5)], 0);
  EXPECT_EQ(rv[g.linearIndex(0, 12, 3)], 0);  // the in-plane borders still are
}

// The three-frame average only where its frames lie within the window (130 ms by default): a
// rotation whose rate follows the cycle, Omega(t) = Omega (1 + sin 2 pi t / RR) / 2 over an RR of
// 1000 ms, is exact per frame at 6 and 12 frames (their three frames span 333 and 167 ms), where
// the average would be off by up to a quarter and 7 %.
TEST(VortexDetection, FramesFurtherApartThanTheWindowAreComputedPerFrame) {
  for (const int frames : {6, 12}) {
    RotationCase c = rotation({}, frames);
    const double rrMs = 1000.0;
    std::vector<double> omega;
    const auto& g = c.series.geometry;
    for (int f = 0; f < frames; ++f) {
      c.series.triggerTimesMs[static_cast<std::size_t>(f)] = rrMs * f / frames;
      omega.push_back(0.5 * kOmega * (1.0 + std::sin(2.0 * 3.14159265358979 * f / frames)));
      for (std::size_t v = 0; v < g.voxelCount(); ++v) {
        if (!c.vessel[v]) continue;
        const auto ijk = g.ijkOf(v);
        const Eigen::Vector3d x = g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2]));
        c.series.velocityCmS[f][0][v] = static_cast<float>(-omega.back() * x.y() * 0.1);
        c.series.velocityCmS[f][1][v] = static_cast<float>(omega.back() * x.x() * 0.1);
      }
    }
    VelocityNoise noise;
    noise.measuredCmS = 1e-3;
    const auto d = analysis::detectVortices(c.series, c.vessel, noise, VortexParameters{},
                                            kVortexDerivatives, rrMs, Progress());
    const auto rv = residualVorticityOnAxis(d, c);
    for (int f = 0; f < frames; ++f)
      EXPECT_NEAR(rv[f], 2.0 * omega[f], 0.01 * 2.0 * omega[f] + 1e-6)
          << frames << " frames, frame " << f;
    EXPECT_NE(d.criteria.at(1).gradient.find("each frame's"), std::string::npos);
  }
  EXPECT_NEAR(analysis::threeFrameSpanMs({0, 100, 200, 300}, 400.0), 200.0, 1e-12);
  EXPECT_NEAR(analysis::threeFrameSpanMs({0, 100, 300}, 400.0), 300.0, 1e-12);  // 300 -> 400 + 0
}
