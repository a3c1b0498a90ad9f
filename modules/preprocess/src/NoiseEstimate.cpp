#include "flowlens/preprocess/NoiseEstimate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flowlens/core/ParallelFor.h"

namespace flowlens::preprocess {
namespace {

constexpr std::size_t kMinVoxels = 1000;  // for either estimate
constexpr double kSteadyRatio = 5.0;      // mean / sigma of the brighter half, without air

double median(std::vector<float> values) {
  auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

const char* noiseSourceName(NoiseSource source) {
  switch (source) {
    case NoiseSource::Air:
      return "air";
    case NoiseSource::TissueTemporalSpread:
      return "tissue temporal spread";
    case NoiseSource::None:
      return "none";
  }
  return "none";
}

double velocityNoiseCmS(const FlowSeries& s, double noiseSigma, double magnitude) {
  double venc2 = 0.0;
  for (const auto& e : s.encoding) venc2 += e.vencCmS * e.vencCmS / 3.0;
  return std::sqrt(2.0) * std::sqrt(venc2) * noiseSigma / (std::numbers::pi * magnitude);
}

FrameNoiseCorrelation frameNoiseCorrelation(const FlowSeries& s,
                                            const std::vector<std::uint8_t>& voxels) {
  FrameNoiseCorrelation out;
  const std::size_t frames = s.frameCount();
  const auto count = static_cast<std::size_t>(std::count(voxels.begin(), voxels.end(), 1));
  if (frames < 3 || count < kMinCorrelationVoxels) return out;
  double power = 0.0, lag1 = 0.0, lag2 = 0.0;
  std::vector<double> d(frames);
  for (std::size_t v = 0; v < voxels.size(); ++v) {
    if (!voxels[v]) continue;
    for (int c = 0; c < 3; ++c) {
      double mean = 0.0;
      for (std::size_t t = 0; t < frames; ++t) mean += s.velocityCmS[t][c][v];
      mean /= static_cast<double>(frames);
      for (std::size_t t = 0; t < frames; ++t) d[t] = s.velocityCmS[t][c][v] - mean;
      for (std::size_t t = 0; t < frames; ++t) {
        power += d[t] * d[t];
        lag1 += d[t] * d[(t + 1) % frames];
        lag2 += d[t] * d[(t + 2) % frames];
      }
    }
  }
  if (power <= 0.0) return out;
  out.lag1 = lag1 / power;
  out.lag2 = lag2 / power;
  out.voxels = count;
  return out;
}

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
  if (noiseMeans.size() >= kMinVoxels) {
    out.noiseSigma = median(noiseMeans) / 1.2533;
    out.noiseSource = NoiseSource::Air;
    return out;
  }
  if (s.frameCount() < 2) return out;
  // The brighter half of the voxels, chosen by their mean alone: choosing by mean / deviation
  // would keep the voxels whose deviation came out low by chance and bias sigma down.
  const double brightHalf = median(out.mean);
  std::vector<float> deviations;
  for (std::size_t v = 0; v < n; ++v) {
    if (out.mean[v] >= brightHalf && out.mean[v] > 0.0f) deviations.push_back(out.deviation[v]);
  }
  if (deviations.size() < kMinVoxels) return out;
  // deviation is the population deviation over the frames: sqrt(N / (N - 1)) unbiases it.
  const double sigma = median(deviations) * std::sqrt(frames / (frames - 1.0));
  // Only where those voxels are well above the noise is their magnitude Gaussian with that sigma.
  if (brightHalf > kSteadyRatio * sigma) {
    out.noiseSigma = sigma;
    out.noiseSource = NoiseSource::TissueTemporalSpread;
  }
  return out;
}

}  // namespace flowlens::preprocess
