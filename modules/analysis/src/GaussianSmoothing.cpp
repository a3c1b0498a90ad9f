#include "flowlens/analysis/GaussianSmoothing.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "flowlens/analysis/ProperOrthogonalDecomposition.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/SeparableFilter.h"

namespace flowlens::analysis {

FlowSeries gaussianSmooth(const FlowSeries& series, double sigmaVoxels) {
  if (!(sigmaVoxels > 0.0 && sigmaVoxels <= 10.0))
    throw InputError("Gaussian smoothing sigma must be in (0, 10] voxels");
  FlowSeries out = series;
  for (auto& frame : out.velocityCmS)
    for (auto& component : frame) gaussianBlur(series.geometry, component, sigmaVoxels);
  out.provenance.notes.push_back("Gaussian smoothing, sigma " + std::to_string(sigmaVoxels) +
                                 " voxels");
  return out;
}

double totalChange(const std::vector<double>& changePerFrame) {
  double sum = 0.0;
  for (double c : changePerFrame) sum += c * c;
  return std::sqrt(sum);
}

MatchedSmoothing gaussianSmoothMatchedTo(const FlowSeries& series, double target,
                                         const std::vector<std::uint8_t>* mask) {
  if (!(target > 0.0)) throw InputError("the change to match must be positive");
  auto attempt = [&](double sigma) {
    MatchedSmoothing m;
    m.sigmaVoxels = sigma;
    m.smoothed = gaussianSmooth(series, sigma);
    m.totalChangeCmS = totalChange(changePerFrame(series, m.smoothed, mask));
    return m;
  };
  // Bracket by doubling from 0.5 voxels (small kernels first: they are cheap), then regula falsi
  // with the Illinois modification, which converges in a few steps on this smooth, monotone
  // function.
  double lowSigma = 0.0, lowChange = 0.0;
  MatchedSmoothing best = attempt(0.5);
  while (best.totalChangeCmS < target) {
    if (best.sigmaVoxels >= 10.0) {
      throw InputError("Gaussian smoothing with sigma 10 voxels changes the data by " +
                       std::to_string(best.totalChangeCmS) + " cm/s, less than the " +
                       std::to_string(target) + " cm/s to match");
    }
    lowSigma = best.sigmaVoxels;
    lowChange = best.totalChangeCmS;
    best = attempt(std::min(10.0, 2.0 * best.sigmaVoxels));
  }
  double highSigma = best.sigmaVoxels, highChange = best.totalChangeCmS;
  int side = 0;  // which end was kept last (Illinois: halve its weight when it repeats)
  for (int iteration = 0; iteration < 30; ++iteration) {
    if (std::abs(best.totalChangeCmS - target) <= 0.005 * target) break;
    const double sigma =
        lowSigma + (target - lowChange) * (highSigma - lowSigma) / (highChange - lowChange);
    MatchedSmoothing m = attempt(std::clamp(sigma, 1e-3, 10.0));
    if (m.totalChangeCmS < target) {
      lowSigma = m.sigmaVoxels;
      lowChange = m.totalChangeCmS;
      if (side == -1) highChange = target + 0.5 * (highChange - target);
      side = -1;
    } else {
      highSigma = m.sigmaVoxels;
      highChange = m.totalChangeCmS;
      if (side == 1) lowChange = target - 0.5 * (target - lowChange);
      side = 1;
    }
    if (std::abs(m.totalChangeCmS - target) < std::abs(best.totalChangeCmS - target))
      best = std::move(m);
  }
  return best;
}

}  // namespace flowlens::analysis
