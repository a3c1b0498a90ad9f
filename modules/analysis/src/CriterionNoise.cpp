#include "flowlens/analysis/CriterionNoise.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "flowlens/analysis/GaussianSmoothing.h"
#include "flowlens/analysis/VortexCriteria.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"

namespace flowlens::analysis {

std::array<double, 3> gradientNoisePerCmS(const Eigen::Vector3d& spacingMm,
                                          const GradientOptions& derivative,
                                          double smoothingSigmaVoxels) {
  // A box wide enough for both kernels, with room to spare.
  const int half =
      gradientReachVoxels(derivative) +
      (smoothingSigmaVoxels > 0.0 ? gaussianKernelRadiusVoxels(smoothingSigmaVoxels) : 0) + 2;
  FlowSeries impulse;
  VolumeGeometry& g = impulse.geometry;
  g.size = {2 * half + 1, 2 * half + 1, 2 * half + 1};
  g.spacingMm = spacingMm;
  impulse.triggerTimesMs = {0.0};
  impulse.allocate(g, 1);
  impulse.velocityCmS[0][0][g.linearIndex(half, half, half)] = 1.0f;
  if (smoothingSigmaVoxels > 0.0) impulse = gaussianSmooth(impulse, smoothingSigmaVoxels);
  const GradientField response = velocityGradient(g, impulse.velocityCmS[0], derivative);
  // White noise through a linear filter: the output variance is the sum of the squared impulse
  // response.
  std::array<double, 3> out{};
  for (int j = 0; j < 3; ++j) {
    double sum = 0.0;
    for (float r : response.components[static_cast<std::size_t>(j)]) sum += double(r) * r;
    out[static_cast<std::size_t>(j)] = std::sqrt(sum);
  }
  return out;
}

CriterionNullLevels criterionNullLevels(const std::array<double, 3>& gradientNoise,
                                        double falseAlarmRate, std::size_t samples) {
  if (!(falseAlarmRate > 0.0 && falseAlarmRate < 0.5))
    throw InputError("false-alarm rate must be in (0, 0.5), got " + std::to_string(falseAlarmRate));
  const auto beyond = static_cast<std::size_t>(falseAlarmRate * static_cast<double>(samples));
  if (beyond < 10)
    throw InputError("false-alarm rate " + std::to_string(falseAlarmRate) + " needs more than " +
                     std::to_string(samples) + " noise samples");
  std::mt19937_64 random(20261215);
  std::normal_distribution<double> normal(0.0, 1.0);
  // Every entry gets the largest axis' noise: on an anisotropic grid the criteria's null
  // depends on how a vessel's shear lies on the grid, and this bounds it from above.
  const double sigma = *std::max_element(gradientNoise.begin(), gradientNoise.end());
  // Residual vorticity is drawn on top of a strong pure shear: shear alone gives exactly 0 but
  // sits on the edge of the vortex side in its own plane, so noise pushes it over about half of
  // the time, and its null is about 1.5x wider than on noise alone (saturated from a shear of 10
  // noise scales on). Vessels are lined with shear. For lambda2, noise on shear grows without
  // bound with the shear (linearly), so its level is the one of noise alone: not robust to shear
  // (docs/methods/vortex-regions.md).
  const double shearRate = 30.0 * sigma;
  std::vector<Eigen::Matrix3d> noise(samples);
  for (auto& j : noise)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) j(r, c) = normal(random) * sigma;
  std::vector<double> lambda2Values(samples), rvValues(samples);
  parallelFor(0, samples, [&](std::size_t s) {
    lambda2Values[s] = lambda2(noise[s]);
    Eigen::Matrix3d onShear = noise[s];
    onShear(0, 1) += shearRate;
    rvValues[s] = residualVorticityFast(onShear).value;
  });
  // lambda2: the lower tail; RV: the upper one.
  std::nth_element(lambda2Values.begin(),
                   lambda2Values.begin() + static_cast<std::ptrdiff_t>(beyond),
                   lambda2Values.end());
  std::nth_element(rvValues.begin(), rvValues.end() - 1 - static_cast<std::ptrdiff_t>(beyond),
                   rvValues.end(), std::less<>());
  return {lambda2Values[beyond], rvValues[samples - 1 - beyond]};
}

}  // namespace flowlens::analysis
