#pragma once
// Internal: velocity gradients, vortex criteria, levels, regions and tracks over all frames.

#include <cstdint>
#include <vector>

#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/StageResults.h"

namespace flowlens::pipeline::detail {

// lambda2 always, residual vorticity and core lines when asked, on the filtered velocity inside
// the vessel; `rrIntervalMs` closes the cycle for residual vorticity's time window.
VortexDetection detectVortices(const FlowSeries& filtered, const std::vector<std::uint8_t>& vessel,
                               const VelocityNoise& noise, const CaseParameters& p,
                               double rrIntervalMs, const Progress& progress);

// The longest time from a frame's previous to its next frame's trigger (ms), the cycle closed
// by the RR interval: what a three-frame average spans (infinite when the RR interval is not
// longer than the triggers' range).
double threeFrameSpanMs(const std::vector<double>& triggerTimesMs, double rrIntervalMs);

}  // namespace flowlens::pipeline::detail
