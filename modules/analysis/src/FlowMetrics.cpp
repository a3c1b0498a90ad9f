#include "flowlens/analysis/FlowMetrics.h"

#include <algorithm>
#include <cmath>

#include "flowlens/core/Error.h"

namespace flowlens::analysis {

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
  for (std::size_t f = 0; f < out.size(); ++f) {
    const auto& v = series.velocityCmS[f];
    double sumSquares = 0.0, sumSpeed = 0.0;
    for (std::size_t k = 0; k < voxels.size(); ++k) {
      const std::size_t n = voxels[k];
      const double s2 =
          double(v[0][n]) * v[0][n] + double(v[1][n]) * v[1][n] + double(v[2][n]) * v[2][n];
      sumSquares += s2;
      speeds[k] = std::sqrt(s2);
      sumSpeed += speeds[k];
    }
    auto& m = out[f];
    m.kineticEnergyMilliJ = 0.5 * density * sumSquares * voxelMl * milliJPerErg;
    m.meanSpeedCmS = sumSpeed / static_cast<double>(voxels.size());
    m.peakSpeedCmS = *std::max_element(speeds.begin(), speeds.end());
    const auto rank = static_cast<std::size_t>(0.99 * static_cast<double>(speeds.size() - 1));
    std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(rank),
                     speeds.end());
    m.speedPercentile99CmS = speeds[rank];
  }
  return out;
}

}  // namespace flowlens::analysis
