#include "flowlens/preprocess/NoiseEstimate.h"

#include <algorithm>
#include <cmath>

#include "flowlens/core/ParallelFor.h"

namespace flowlens::preprocess {

MagnitudeStatistics magnitudeStatistics(const FlowSeries& s) {
  const std::size_t n = s.geometry.voxelCount();
  const auto frames = static_cast<double>(s.frameCount());
  MagnitudeStatistics out;
  out.mean.resize(n);
  out.deviation.resize(n);
  parallelFor(0, n, [&](std::size_t v) {
    double sum = 0.0, squares = 0.0;
    for (const auto& frame : s.magnitude) {
      sum += frame[v];
      squares += static_cast<double>(frame[v]) * frame[v];
    }
    const double mean = sum / frames;
    out.mean[v] = static_cast<float>(mean);
    out.deviation[v] = static_cast<float>(std::sqrt(std::max(0.0, squares / frames - mean * mean)));
  });
  if (n == 0) return out;
  std::vector<float> sorted = out.mean;
  const auto p99 = sorted.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(n - 1));
  std::nth_element(sorted.begin(), p99, sorted.end());
  out.percentile99 = *p99;

  std::vector<float> noiseMeans;
  for (std::size_t v = 0; v < n; ++v) {
    if (out.deviation[v] > 0.0f) {
      const double ratio = out.mean[v] / out.deviation[v];
      if (ratio > 1.5 && ratio < 2.4) noiseMeans.push_back(out.mean[v]);
    }
  }
  if (noiseMeans.size() >= 1000) {
    auto mid = noiseMeans.begin() + static_cast<std::ptrdiff_t>(noiseMeans.size() / 2);
    std::nth_element(noiseMeans.begin(), mid, noiseMeans.end());
    out.noiseSigma = *mid / 1.2533;
  }
  return out;
}

}  // namespace flowlens::preprocess
