#pragma once
// Internal: velocity gradients, vortex criteria, levels, regions and tracks over all frames.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "MaskedField.h"
#include "flowlens/analysis/VortexRegions.h"
#include "flowlens/core/Polylines.h"
#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseParameters.h"

namespace flowlens::pipeline::detail {

struct CriterionResult {
  std::string name;  // "lambda2" or "residual_vorticity"
  std::string unit;  // "1/s^2" or "1/s"
  analysis::VortexSide side = analysis::VortexSide::Below;
  MaskedField field;  // per frame, 0 outside the vessel
  double robustScale = 0.0;
  double level = 0.0;
  std::string levelRule;                              // "absolute" or "relative"
  std::vector<analysis::FrameVortexRegions> regions;  // per frame
  std::vector<analysis::VortexTrack> tracks;
  nlohmann::json summary() const;
};

struct VortexDetection {
  std::vector<CriterionResult> criteria;  // lambda2, then residual vorticity when asked
  std::vector<PolylineSet> coreLines;     // per frame, when asked (else empty)
  // Written beside the criteria, for the user to compare with: Q (1/s^2) and |vorticity| (1/s)
  // per frame, 0 outside the vessel.
  MaskedField q, vorticityMagnitude;
};

// lambda2 always, residual vorticity and core lines when asked, on the filtered velocity inside
// the vessel.
VortexDetection detectVortices(const FlowSeries& filtered, const std::vector<std::uint8_t>& vessel,
                               const CaseParameters& p, const Progress& progress);

}  // namespace flowlens::pipeline::detail
