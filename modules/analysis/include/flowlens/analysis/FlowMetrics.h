#pragma once
// Per-frame summary of the flow inside a mask: kinetic energy, peak velocity and speeds.

#include <cstdint>
#include <vector>

#include "flowlens/analysis/BloodProperties.h"
#include "flowlens/core/FlowSeries.h"

namespace flowlens::analysis {

// Density of blood, g/ml (kg/m^3 / 1000), the usual value in 4D flow kinetic-energy studies. The
// analysis stage's kinetic energy takes this one, not quantification.blood's (which the
// pressure, measured on the results, takes).
constexpr double kBloodDensityGPerMl = kBloodDensityKgM3 / 1000.0;

// Peak velocity (docs/methods/clinical-numbers.md): the largest speed that at least this many
// voxels of one voxel's face neighbourhood (the voxel and its six face neighbours, those in
// the mask) all reach, i.e. the largest such neighbourhood's 4th-largest speed. Fewer voxels
// than this, however fast (noise, an air voxel, a speck), cannot set it.
constexpr int kPeakVelocityVoxels = 4;
// The rule in words, for the outputs that report the peak.
inline constexpr const char* kPeakVelocityRule =
    "largest speed reached by at least 4 voxels of one voxel's face neighbourhood (the voxel and "
    "its 6 face neighbours) in the vessel";

struct FrameFlowMetrics {
  double kineticEnergyMilliJ = 0.0;   // (1/2) rho sum |v|^2 dV over the mask, mJ
  double peakVelocityCmS = 0.0;       // the robust peak speed above (kPeakVelocityVoxels)
  double maxVoxelSpeedCmS = 0.0;      // the largest |v| of any one voxel in the mask (raw)
  double speedPercentile99CmS = 0.0;  // 99th percentile of |v| in the mask
  double meanSpeedCmS = 0.0;
};

// One entry per frame. `mask`: per voxel (null: every voxel). Throws InputError when the mask
// is empty or of the wrong size.
std::vector<FrameFlowMetrics> flowMetricsPerFrame(const FlowSeries& series,
                                                  const std::vector<std::uint8_t>* mask,
                                                  double bloodDensityGPerMl = kBloodDensityGPerMl);

// The peak of `values` (per voxel of `g`) over `mask` by the rule of kPeakVelocityVoxels;
// 0 when no voxel has that many neighbours in the mask.
double neighbourhoodPeak(const VolumeGeometry& g, const std::vector<float>& values,
                         const std::vector<std::uint8_t>* mask);

}  // namespace flowlens::analysis
