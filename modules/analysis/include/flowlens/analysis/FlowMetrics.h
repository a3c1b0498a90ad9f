#pragma once
// Per-frame summary of the flow inside a mask: kinetic energy and peak speed.

#include <cstdint>
#include <vector>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::analysis {

// Density of blood, g/ml, the usual value in 4D flow kinetic-energy studies.
constexpr double kBloodDensityGPerMl = 1.06;

struct FrameFlowMetrics {
  double kineticEnergyMilliJ = 0.0;   // (1/2) rho sum |v|^2 dV over the mask, mJ
  double peakSpeedCmS = 0.0;          // largest |v| in the mask
  double speedPercentile99CmS = 0.0;  // 99th percentile of |v| in the mask (robust to outliers)
  double meanSpeedCmS = 0.0;
};

// One entry per frame. `mask`: per voxel (null: every voxel). Throws InputError when the mask
// is empty or of the wrong size.
std::vector<FrameFlowMetrics> flowMetricsPerFrame(const FlowSeries& series,
                                                  const std::vector<std::uint8_t>* mask,
                                                  double bloodDensityGPerMl = kBloodDensityGPerMl);

}  // namespace flowlens::analysis
