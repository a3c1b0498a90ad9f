#pragma once
// Internal: velocity gradients, vortex criteria, levels, regions and tracks over all frames.

#include <algorithm>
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
  // The level velocity noise alone passes at the false-alarm rate; `level` is it unless an
  // absolute level was given.
  double noiseLevel = 0.0;
  double strongest = 0.0;   // the strongest region's extreme at the noise level (0: none)
  double level = 0.0;       // a region's voxels pass it
  double seedLevel = 0.0;   // and its extreme passes this one
  std::string levelRule;    // "noise", "fractions of the strongest" or "absolute"
  std::string confirmedBy;  // what else a region must pass ("" = nothing)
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

// The velocity noise in the filtered data, as the levels need it.
struct VelocityNoise {
  double measuredCmS = 0.0;  // vesselVelocityNoiseCmS before the filter (0: not measured)
  double floorCmS = 0.0;     // the phase quantisation's, sqrt(1/12) of a step
  double fraction = 1.0;     // what the filter leaves of white noise (FilterOutcome)
  double smoothingSigmaVoxels = 0.0;
  double inDataCmS() const { return std::max(measuredCmS, floorCmS) * fraction; }
};

// lambda2 always, residual vorticity and core lines when asked, on the filtered velocity inside
// the vessel.
VortexDetection detectVortices(const FlowSeries& filtered, const std::vector<std::uint8_t>& vessel,
                               const VelocityNoise& noise, const CaseParameters& p,
                               const Progress& progress);

}  // namespace flowlens::pipeline::detail
