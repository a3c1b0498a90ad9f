#pragma once
// The noise filter before derivatives: POD (thesis 4.3), Gaussian smoothing (sigma
// given, or matched to POD's change(t)), the divergence-free projection
// (DivergenceFreeProjection.h), or none.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "flowlens/analysis/ProperOrthogonalDecomposition.h"
#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Progress.h"
#include "flowlens/preprocess/EddyCurrentCorrection.h"
#include "flowlens/preprocess/NoiseEstimate.h"

namespace flowlens::analysis {

enum class FilterMethod { Pod, Gaussian, DivergenceFree, None };
enum class PodModeRule { Noise, Energy, Count };

// "none", "pod", "gaussian", "divergence-free"
std::string filterMethodName(FilterMethod method);

struct FilterParameters {
  // None by default: on phantoms with transient vortices POD's temporal mean carries a vortex
  // into frames that have none (issue 12; docs/methods/vortex-regions.md has the scores).
  FilterMethod method = FilterMethod::None;
  bool podInVesselOnly = true;  // decompose the vessel mask's voxels (else the whole grid)
  // Noise: Gavish-Donoho threshold for the velocity noise estimated from the magnitude (falls
  // back to Energy when the field of view has no air to measure it); Energy: fewest modes
  // reaching energyFraction; Count: podModeCount modes.
  PodModeRule podModes = PodModeRule::Noise;
  double podEnergyFraction = 0.9;
  int podModeCount = 3;
  // Gaussian: sigma in voxels; unset = matched to the change(t) a POD with the settings above
  // would make (thesis 4.3).
  std::optional<double> gaussianSigmaVoxels;
};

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

// The velocity noise in the filtered data, as the criteria's levels need it.
struct VelocityNoise {
  double measuredCmS = 0.0;  // in the vessel, before the filter (0: not measured)
  double floorCmS = 0.0;     // the phase quantisation's, sqrt(1/12) of a step
  double fraction = 1.0;     // what the filter leaves of white noise (FilterOutcome)
  double smoothingSigmaVoxels = 0.0;
  // How alike neighbouring frames' noise is, measured in static tissue before the filter, and
  // whether the filter kept frames apart (not POD, whose modes span all frames).
  preprocess::FrameNoiseCorrelation frameCorrelation;
  bool independentFrames = true;
  double inDataCmS() const { return std::max(measuredCmS, floorCmS) * fraction; }
};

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
// Gaussian smoothing and the divergence-free projection make a second copy of the study while
// they run, and matching the Gaussian to POD's change a third.
FilterOutcome filterFlow(FlowSeries& series, const std::vector<std::uint8_t>& vessel,
                         double velocityNoiseCmS, const FilterParameters& parameters,
                         const Progress& progress);

}  // namespace flowlens::analysis
