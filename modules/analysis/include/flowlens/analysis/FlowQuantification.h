#pragma once
// Flow through a plane: flow rate (ml/s) per frame, stroke volume, forward and backward volume
// (ml) and the regurgitant fraction over the cycle.

#include <cstdint>
#include <vector>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::analysis {

// A measurement plane: a disk with centre and unit normal in LPS (mm); flow along the normal is
// positive. `mask` (optional, per voxel) limits it to the lumen (nearest voxel).
struct MeasurementPlane {
  Eigen::Vector3d centreLps = Eigen::Vector3d::Zero();
  Eigen::Vector3d normalLps = Eigen::Vector3d::UnitZ();
  double radiusMm = 20.0;
  const std::vector<std::uint8_t>* mask = nullptr;
};

struct FlowThroughPlane {
  std::vector<double> flowRateMlS;   // per frame, ml/s
  double strokeVolumeMl = 0.0;       // net volume over one RR interval, ml
  double forwardVolumeMl = 0.0;      // over the frames of positive flow, ml
  double backwardVolumeMl = 0.0;     // over the frames of negative flow, ml (>= 0)
  double regurgitantFraction = 0.0;  // backward / forward volume (0 without forward flow)
  double peakFlowRateMlS = 0.0;      // largest |flow rate|
};

// Integrates v . n over the disk on a square grid of step min(spacing) / 4, with trilinear
// interpolation of the velocity (cm/s); 1 cm/s over 1 mm^2 is 0.01 ml/s. The stroke volume sums
// flow rate x frame duration over the periodic cycle (frame duration from the trigger times and
// `rrIntervalMs`). Throws InputError for a degenerate plane or an RR interval shorter than the
// last trigger time.
FlowThroughPlane flowThroughPlane(const FlowSeries& series, const MeasurementPlane& plane,
                                  double rrIntervalMs);

}  // namespace flowlens::analysis
