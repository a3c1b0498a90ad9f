#pragma once
// A measurement plane drawn by a reader: a line across the vessel in a slice view.

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/PatientSlice.h"
#include "flowlens/pipeline/CaseParameters.h"

namespace flowlens::review {

// The plane the line stands for (pipeline::planeAcrossLine), its normal along the net flow over
// the cycle (pipeline::alongNetFlow) and named as a case's first plane. Throws InputError for a
// line shorter than a pixel.
pipeline::MeasurementPlaneParameters planeDrawnAcross(
    const PatientSlice& slice, const Eigen::Vector3d& fromLps, const Eigen::Vector3d& toLps,
    const FlowSeries& corrected, const std::vector<std::uint8_t>& vessel, double rrIntervalMs);

}  // namespace flowlens::review
