// Static tissue: signal, no flow beyond what the phase noise explains, and not next to flow.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flowlens/core/ParallelFor.h"
#include "flowlens/preprocess/EddyCurrentCorrection.h"
#include "flowlens/preprocess/NoiseEstimate.h"

namespace flowlens::preprocess {
namespace {

// Grows a mask by `steps` voxels (6-neighbourhood).
std::vector<std::uint8_t> dilate(std::vector<std::uint8_t> mask, const VolumeGeometry& g,
                                 int steps) {
  for (int step = 0; step < steps; ++step) {
    std::vector<std::uint8_t> grown = mask;
    parallelFor(0, static_cast<std::size_t>(g.size[2]), [&](std::size_t kk) {
      const int k = static_cast<int>(kk);
      for (int j = 0; j < g.size[1]; ++j) {
        for (int i = 0; i < g.size[0]; ++i) {
          if (mask[g.linearIndex(i, j, k)]) continue;
          const bool near = (i > 0 && mask[g.linearIndex(i - 1, j, k)]) ||
                            (i + 1 < g.size[0] && mask[g.linearIndex(i + 1, j, k)]) ||
                            (j > 0 && mask[g.linearIndex(i, j - 1, k)]) ||
                            (j + 1 < g.size[1] && mask[g.linearIndex(i, j + 1, k)]) ||
                            (k > 0 && mask[g.linearIndex(i, j, k - 1)]) ||
                            (k + 1 < g.size[2] && mask[g.linearIndex(i, j, k + 1)]);
          if (near) grown[g.linearIndex(i, j, k)] = 1;
        }
      }
    });
    mask.swap(grown);
  }
  return mask;
}

}  // namespace

std::vector<std::uint8_t> staticTissueMask(const FlowSeries& s, const StaticMaskOptions& o) {
  const auto& g = s.geometry;
  const std::size_t n = g.voxelCount();
  const auto frames = static_cast<double>(s.frameCount());
  double venc = 1e300;
  for (const auto& axis : s.encoding) venc = std::min(venc, axis.vencCmS);
  const MagnitudeStatistics m = magnitudeStatistics(s);
  const double signalThreshold = std::max(o.magnitudeFraction * m.percentile99, 3.0 * m.noiseSigma);

  std::vector<float> pcmra(n);
  std::vector<std::uint8_t> signal(n), moving(n);
  parallelFor(0, n, [&](std::size_t v) {
    double pc = 0.0;
    std::array<double, 3> sum{}, squares{};
    for (std::size_t t = 0; t < s.frameCount(); ++t) {
      double speed2 = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double x = s.velocityCmS[t][c][v];
        sum[c] += x;
        squares[c] += x * x;
        speed2 += x * x;
      }
      pc += static_cast<double>(s.magnitude[t][v]) * s.magnitude[t][v] * speed2;
    }
    pcmra[v] = static_cast<float>(std::sqrt(pc / frames));
    signal[v] = m.mean[v] > signalThreshold;
    // The temporal deviation pure phase noise would give this voxel: sqrt(2) VENC / (pi SNR)
    // with its own SNR = mean magnitude / noise sigma; without a noise estimate, a fixed
    // fraction of VENC.
    const double allowed =
        m.noiseSigma > 0.0 && m.mean[v] > 0.0f
            ? o.noiseFactor * std::sqrt(2.0) * venc * m.noiseSigma / (std::numbers::pi * m.mean[v])
            : o.stdFraction * venc;
    bool quiet = true;
    for (int c = 0; c < 3; ++c) {
      const double mean = sum[c] / frames;
      quiet = quiet && std::sqrt(std::max(0.0, squares[c] / frames - mean * mean)) < allowed;
    }
    moving[v] = signal[v] && !quiet;
  });
  std::vector<float> sorted = pcmra;
  const auto p99 = sorted.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(n - 1));
  std::nth_element(sorted.begin(), p99, sorted.end());
  const double pcmraThreshold = o.pcmraFraction * *p99;
  if (o.pcmraFraction > 0.0) {
    for (std::size_t v = 0; v < n; ++v)
      moving[v] = moving[v] || (signal[v] && pcmra[v] >= pcmraThreshold);
  }
  // Slow blood at the vessel wall can look quiet: keep a margin around everything that flows.
  const auto nearFlow = dilate(std::move(moving), g, o.flowMarginVoxels);
  std::vector<std::uint8_t> mask(n);
  for (std::size_t v = 0; v < n; ++v) mask[v] = signal[v] && !nearFlow[v];
  return mask;
}

}  // namespace flowlens::preprocess
