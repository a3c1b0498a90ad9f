#pragma once
// Internal: velocity gradients, vortex criteria, levels, regions and tracks over all frames.

#include <cstdint>
#include <vector>

#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/StageResults.h"

namespace flowlens::pipeline::detail {

// lambda2 always, residual vorticity and core lines when asked, on the filtered velocity inside
// the vessel.
VortexDetection detectVortices(const FlowSeries& filtered, const std::vector<std::uint8_t>& vessel,
                               const VelocityNoise& noise, const CaseParameters& p,
                               const Progress& progress);

}  // namespace flowlens::pipeline::detail
