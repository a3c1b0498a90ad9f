#include "flowlens/analysis/FlowMetrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "flowlens/core/Error.h"

namespace flowlens::analysis {

double neighbourhoodPeak(const VolumeGeometry& g, const std::vector<float>& values,
                         const std::vector<std::uint8_t>* mask) {
  const auto in = [&](std::size_t v) { return !mask || (*mask)[v]; };
  double peak = 0.0;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t v = g.linearIndex(i, j, k);
        if (!in(v)) continue;
        std::array<float, 7> cross{};
        int n = 0;
        cross[n++] = values[v];
        const std::array<int, 3> at = {i, j, k};
        for (int axis = 0; axis < 3; ++axis)
          for (int step : {-1, 1}) {
            std::array<int, 3> w = at;
            w[axis] += step;
            if (w[axis] < 0 || w[axis] >= g.size[axis]) continue;
            const std::size_t u = g.linearIndex(w[0], w[1], w[2]);
            if (in(u)) cross[n++] = values[u];
          }
        if (n < kPeakVelocityVoxels) continue;
        std::nth_element(cross.begin(), cross.begin() + (kPeakVelocityVoxels - 1),
                         cross.begin() + n, std::greater<float>());
        peak = std::max(peak, double(cross[kPeakVelocityVoxels - 1]));
      }
  return peak;
}

std::vector<FrameFlowMetrics> flowMetricsPerFrame(const FlowSeries& series,
                                                  const std::vector<std::uint8_t>* mask,
                                                  double density) {
  const auto& g = series.geometry;
  if (mask && mask->size() != g.voxelCount())
    throw InputError("flow metrics: the mask does not match the study grid");
  std::vector<std::size_t> voxels;
  for (std::size_t v = 0; v < g.voxelCount(); ++v) {
    if (!mask || (*mask)[v]) voxels.push_back(v);
  }
  if (voxels.empty()) throw InputError("flow metrics: the mask selects no voxel");
  // erg = g cm^2 / s^2; a voxel of dV mm^3 holds dV / 1000 ml; 1 erg = 1e-4 mJ.
  const double voxelMl = g.spacingMm.prod() / 1000.0;
  const double milliJPerErg = 1e-4;
  std::vector<FrameFlowMetrics> out(series.frameCount());
  std::vector<double> speeds(voxels.size());
  std::vector<float> speedVolume(g.voxelCount(), 0.0f);
  for (std::size_t f = 0; f < out.size(); ++f) {
    const auto& v = series.velocityCmS[f];
    double sumSquares = 0.0, sumSpeed = 0.0;
    for (std::size_t k = 0; k < voxels.size(); ++k) {
      const std::size_t n = voxels[k];
      const double s2 =
          double(v[0][n]) * v[0][n] + double(v[1][n]) * v[1][n] + double(v[2][n]) * v[2][n];
      sumSquares += s2;
      speeds[k] = std::sqrt(s2);
      speedVolume[n] = static_cast<float>(speeds[k]);
      sumSpeed += speeds[k];
    }
    auto& m = out[f];
    m.kineticEnergyMilliJ = 0.5 * density * sumSquares * voxelMl * milliJPerErg;
    m.meanSpeedCmS = sumSpeed / static_cast<double>(voxels.size());
    m.maxVoxelSpeedCmS = *std::max_element(speeds.begin(), speeds.end());
    m.peakVelocityCmS = neighbourhoodPeak(g, speedVolume, mask);
    const auto rank = static_cast<std::size_t>(0.99 * static_cast<double>(speeds.size() - 1));
    std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(rank),
                     speeds.end());
    m.speedPercentile99CmS = speeds[rank];
  }
  return out;
}

}  // namespace flowlens::analysis
