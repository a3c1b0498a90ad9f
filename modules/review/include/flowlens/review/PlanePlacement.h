#pragma once
// Measurement planes placed by a reader: a line across the vessel in a slice view, and the name
// a new plane gets.

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/PatientSlice.h"
#include "flowlens/pipeline/CaseParameters.h"

namespace flowlens::review {

// The plane the line stands for (pipeline::planeAcrossLine), its normal along the net flow over
// the cycle (pipeline::alongNetFlow), named `name`. Throws InputError for a line shorter than a
// pixel.
pipeline::MeasurementPlaneParameters planeDrawnAcross(const PatientSlice& slice,
                                                      const Eigen::Vector3d& fromLps,
                                                      const Eigen::Vector3d& toLps,
                                                      const FlowSeries& corrected,
                                                      const std::vector<std::uint8_t>& vessel,
                                                      double rrIntervalMs, const std::string& name);

// The first of "plane1", "plane2", ... (pipeline::defaultPlaneName) that no plane has.
std::string unusedPlaneName(const std::vector<pipeline::MeasurementPlaneParameters>& planes);

}  // namespace flowlens::review
