#pragma once
// Internal: the noise filter before derivatives: POD (thesis 4.3), Gaussian smoothing (sigma
// given, or matched to POD's change(t)), or none.

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "flowlens/analysis/ProperOrthogonalDecomposition.h"
#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseParameters.h"

namespace flowlens::pipeline::detail {

struct FilterOutcome {
  std::vector<double> changePerFrameCmS;  // Eq. 11 over the vessel mask
  std::optional<analysis::Pod> pod;       // when a POD was computed
  std::size_t modesKept = 0;
  // What is left of white velocity noise: its standard deviation as a fraction of the input's
  // (POD keeps (modes + mean) / frames of its variance), and the Gaussian smoothing applied.
  double noiseFraction = 1.0;
  double smoothingSigmaVoxels = 0.0;
  nlohmann::json report;
};

// The velocity noise (cm/s per component) in the vessel: preprocess::velocityNoiseCmS at the
// median time-averaged magnitude in the vessel. 0 when the noise could not be measured.
double vesselVelocityNoiseCmS(const FlowSeries& series, const std::vector<std::uint8_t>& vessel);

// Filters `series` in place; `velocityNoiseCmS` is vesselVelocityNoiseCmS (0: not measured). POD
// and no filter need no second copy of the study (the default stays within twice the decoded data);
// Gaussian smoothing makes one, and matching it to POD's change two.
FilterOutcome filterFlow(FlowSeries& series, const std::vector<std::uint8_t>& vessel,
                         double velocityNoiseCmS, const FilterParameters& parameters,
                         const Progress& progress);

}  // namespace flowlens::pipeline::detail
