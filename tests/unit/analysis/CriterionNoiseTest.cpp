// The criteria's noise levels: the gradient noise against closed forms for central differences
// and Gaussian derivatives, and the levels' false-alarm rate on white-noise velocity fields
// pushed through the real derivative and criteria.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "flowlens/analysis/CriterionNoise.h"
#include "flowlens/analysis/GaussianSmoothing.h"
#include "flowlens/analysis/VortexCriteria.h"
#include "flowlens/core/Error.h"

using namespace flowlens;
using namespace flowlens::analysis;

TEST(CriterionNoise, CentralDifferenceNoiseIsOneOverSqrtTwoSpacings) {
  // (v[i+1] - v[i-1]) / 2h of unit white noise: variance 2 / (4 h^2). cm/s per mm = 10 / s.
  const Eigen::Vector3d spacing(1.0, 2.0, 3.5);
  const auto s = gradientNoisePerCmS(spacing, {DerivativeMethod::CentralDifference, 1.0});
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(s[a] * spacing[a] * std::sqrt(2.0) / 10.0, 1.0, 1e-6) << a;  // float gradients
}

TEST(CriterionNoise, GaussianDerivativeNoiseMatchesTheContinuousKernel) {
  // Continuous kernels: sum g'^2 = 1 / (4 sqrt(pi) sigma^3), sum g^2 = 1 / (2 sqrt(pi) sigma),
  // in voxels; sampling at sigma >= 1 voxel changes them by far less than 1 %.
  for (const double sigma : {1.0, 1.6}) {
    const Eigen::Vector3d spacing(2.0, 2.0, 2.5);
    const auto s = gradientNoisePerCmS(spacing, {DerivativeMethod::GaussianDerivative, sigma});
    const double perVoxel =
        std::sqrt(1.0 / (4.0 * std::sqrt(std::numbers::pi) * std::pow(sigma, 3)) /
                  (4.0 * std::numbers::pi * sigma * sigma));
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(s[a] / (10.0 * perVoxel / spacing[a]), 1.0, 0.01) << sigma;
  }
  // A Gaussian smoothing first lowers the noise: sigma^2 adds, and the smoothed field is
  // the derivative of a Gaussian of sqrt(1 + s^2) voxels.
  const auto smoothed =
      gradientNoisePerCmS({2, 2, 2}, {DerivativeMethod::GaussianDerivative, 1.0}, 1.0);
  const double combined = std::sqrt(2.0);
  const double perVoxel =
      std::sqrt(1.0 / (4.0 * std::sqrt(std::numbers::pi) * std::pow(combined, 3)) /
                (4.0 * std::numbers::pi * combined * combined));
  EXPECT_NEAR(smoothed[0] / (10.0 * perVoxel / 2.0), 1.0, 0.03);
}

// Noise on a steady shear flow v_L = rate * y (the residual vorticity's null is drawn on a
// shear; lambda2's on noise alone, which a shear would widen).
TEST(CriterionNoise, WhiteNoiseFieldsPassTheLevelsAtTheFalseAlarmRate) {
  for (const Eigen::Vector3d& spacing :
       {Eigen::Vector3d(2, 2, 2), Eigen::Vector3d(1.8, 2.0, 2.6)}) {
    const bool isotropic = spacing[0] == spacing[2];
    VolumeGeometry g;
    g.size = {48, 44, 40};
    g.spacingMm = spacing;
    const GradientOptions derivative{DerivativeMethod::GaussianDerivative, 1.0};
    const double rate = 0.01, sigmaV = 6.0;  // cm/s
    const auto levels = criterionNullLevels(gradientNoisePerCmS(g.spacingMm, derivative), rate);
    std::mt19937 random(77);
    std::normal_distribution<float> normal(0.0f, static_cast<float>(sigmaV));
    std::array<FloatVolume, 3> noise, sheared;
    for (auto& c : noise) {
      c.resize(g.voxelCount());
      for (auto& x : c) x = normal(random);
    }
    sheared = noise;
    const double shearRate = 200.0;  // 1/s, about 60 times the gradient noise
    for (int k = 0; k < g.size[2]; ++k)
      for (int j = 0; j < g.size[1]; ++j)
        for (int i = 0; i < g.size[0]; ++i)  // cm/s = 1/s * mm / 10
          sheared[0][g.linearIndex(i, j, k)] +=
              static_cast<float>(shearRate * j * g.spacingMm[1] / 10.0);
    // Away from the border, where the kernel is whole.
    std::vector<std::uint8_t> inner(g.voxelCount(), 0);
    std::size_t count = 0;
    for (int k = 4; k < g.size[2] - 4; ++k)
      for (int j = 4; j < g.size[1] - 4; ++j)
        for (int i = 4; i < g.size[0] - 4; ++i, ++count) inner[g.linearIndex(i, j, k)] = 1;
    const auto l2 = lambda2Field(velocityGradient(g, noise, derivative), &inner);
    const auto rv = residualVorticityField(velocityGradient(g, sheared, derivative), &inner);
    std::size_t belowL2 = 0, aboveRv = 0;
    for (std::size_t v = 0; v < inner.size(); ++v) {
      if (!inner[v]) continue;
      belowL2 += l2[v] < levels.lambda2Per1CmS2 * sigmaV * sigmaV;
      aboveRv += rv[v] > levels.residualVorticityPer1CmS * sigmaV;
    }
    // 1 % of the 46,080 inner voxels: 461. Neighbouring voxels are correlated (the kernel is 7
    // voxels wide), which widens the binomial spread by about the kernel's volume ratio; 20 % holds
    // it. On the anisotropic grid the levels take the largest axis' noise for all: fewer false
    // alarms, but not so few that the level would hide vortices.
    const double expected = rate * static_cast<double>(count);
    for (const double found : {double(belowL2), double(aboveRv)}) {
      if (isotropic) {
        EXPECT_NEAR(found / expected, 1.0, 0.2);
      } else {
        EXPECT_LT(found / expected, 1.0);
        EXPECT_GT(found / expected, 0.1);
      }
    }
    // Scaling: lambda2 is quadratic in the gradient, RV linear.
    const auto twice =
        criterionNullLevels(gradientNoisePerCmS(2.0 * g.spacingMm, derivative), rate);
    EXPECT_NEAR(twice.lambda2Per1CmS2 / levels.lambda2Per1CmS2, 0.25, 1e-9);
    EXPECT_NEAR(twice.residualVorticityPer1CmS / levels.residualVorticityPer1CmS, 0.5, 1e-6);
  }
}

TEST(CriterionNoise, RefusesARateItCannotEstimate) {
  EXPECT_THROW(criterionNullLevels({1, 1, 1}, 0.0), InputError);
  EXPECT_THROW(criterionNullLevels({1, 1, 1}, 1e-5, 40000), InputError);
}

// The grid's border layers where the gradient is noisier than inside, measured on white noise
// through gaussianSmooth and velocityGradient themselves (not the kernel arithmetic
// noisyBorderLayers uses): the layers it names are more than 10 % noisier than the interior, the
// next one is not.
TEST(CriterionNoise, TheNoisyBorderLayersAreThoseWhereWhiteNoiseGivesAWiderGradient) {
  struct Filters {
    GradientOptions derivative;
    double smoothingSigmaVoxels = 0.0;
  };
  for (const auto& [options, smoothing] :
       {Filters{{DerivativeMethod::GaussianDerivative, 0.7}},  // the smoothing across: 1 layer
        Filters{{DerivativeMethod::GaussianDerivative, 1.0}},
        Filters{{DerivativeMethod::GaussianDerivative, 1.5}},
        Filters{{DerivativeMethod::GaussianDerivative, 1.0}, 1.2},  // 3 layers, not 2
        Filters{{DerivativeMethod::CentralDifference, 1.0}}}) {
    FlowSeries noise;
    VolumeGeometry& g = noise.geometry;
    g.size = {16, 48, 48};  // the border along the first axis; the others give many samples
    noise.triggerTimesMs = {0.0};
    noise.allocate(g, 1);
    std::mt19937 random(7);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    // Per layer along axis 0 (by distance to the nearer border): the variance of every entry.
    std::vector<std::array<double, 9>> variance(8, std::array<double, 9>{});
    std::vector<double> samples(8, 0.0);
    for (int draw = 0; draw < 6; ++draw) {
      for (auto& c : noise.velocityCmS[0])
        for (auto& x : c) x = normal(random);
      const FlowSeries input = smoothing > 0.0 ? gaussianSmooth(noise, smoothing) : noise;
      const auto field = velocityGradient(g, input.velocityCmS[0], options);
      // Away from the other axes' borders.
      const int margin = gradientReachVoxels(options) +
                         (smoothing > 0.0 ? gaussianKernelRadiusVoxels(smoothing) : 0);
      for (int k = margin; k < g.size[2] - margin; ++k)
        for (int j = margin; j < g.size[1] - margin; ++j)
          for (int i = 0; i < g.size[0]; ++i) {
            const int layer = std::min(i, g.size[0] - 1 - i);
            const std::size_t v = g.linearIndex(i, j, k);
            for (int e = 0; e < 9; ++e)
              variance[layer][e] += double(field.components[e][v]) * field.components[e][v];
            samples[layer] += 1.0;
          }
    }
    const auto widest = [&](int layer) {
      double most = 0.0;
      for (int e = 0; e < 9; ++e) most = std::max(most, variance[layer][e] / samples[layer]);
      return std::sqrt(most);
    };
    const double interior = widest(7);
    const int layers = noisyBorderLayers(options, smoothing);
    for (int layer = 0; layer < layers; ++layer)
      EXPECT_GT(widest(layer), 1.1 * interior) << "layer " << layer;
    EXPECT_LT(widest(layers), 1.1 * interior) << "layer " << layers;
  }
}
