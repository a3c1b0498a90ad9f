#pragma once
// Internal: the noise filter before derivatives: POD (thesis 4.3), Gaussian smoothing (sigma
// given, or matched to POD's change(t)), or none.

#include <vector>

#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/StageResults.h"
#include "flowlens/preprocess/EddyCurrentCorrection.h"

namespace flowlens::pipeline::detail {

// The velocity noise before any filter: in the vessel (cm/s per component,
// preprocess::velocityNoiseCmS at the median time-averaged magnitude in the vessel; 0 when the
// noise could not be measured), its floor (the phase quantisation's), and how alike neighbouring
// frames' noise is in the static tissue outside the vessel (preprocess::staticTissueMask with
// `staticTissue`, the eddy-current fit's rule: signal, quiet, away from flow).
VelocityNoise measureVelocityNoise(const FlowSeries& series,
                                   const std::vector<std::uint8_t>& vessel,
                                   const preprocess::StaticMaskOptions& staticTissue);

// What no filter leaves: the data as it is.
FilterOutcome noFilter(std::size_t frames);

// Filters `series` in place; `velocityNoiseCmS` is measureVelocityNoise's (0: not measured).
// Gaussian smoothing makes a second copy of the study while it runs, and matching it to POD's
// change a third.
FilterOutcome filterFlow(FlowSeries& series, const std::vector<std::uint8_t>& vessel,
                         double velocityNoiseCmS, const FilterParameters& parameters,
                         const Progress& progress);

}  // namespace flowlens::pipeline::detail
