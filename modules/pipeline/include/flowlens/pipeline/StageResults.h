#pragma once
// What each stage of a case produces, in memory: the corrected study, the vessels and their
// surface, the filtered velocity, the vortex criteria, regions and tracks, and the flow curves.
// The workstation's views read these; the case files (CaseExport.h, docs/outputs.md) are written
// from them.

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "flowlens/analysis/EncodingCheck.h"
#include "flowlens/analysis/FlowMetrics.h"
#include "flowlens/analysis/FlowQuantification.h"
#include "flowlens/analysis/ProperOrthogonalDecomposition.h"
#include "flowlens/analysis/VortexRegions.h"
#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Polylines.h"
#include "flowlens/core/TriangleMesh.h"
#include "flowlens/pipeline/MaskedField.h"
#include "flowlens/preprocess/CorrectionPipeline.h"
#include "flowlens/preprocess/NoiseEstimate.h"
#include "flowlens/segment/VesselSegmentation.h"

namespace flowlens::pipeline {

// How a stage's result was obtained.
struct StageRun {
  std::string key;  // the stage cache's key: inputs and parameters the result depends on
  bool fromCache = false;
  double seconds = 0.0;
  bool cacheStoreFailed = false;
  std::string cacheWarning;  // a damaged cache entry was discarded
};

struct CorrectionResult {
  std::shared_ptr<const FlowSeries> series;  // imported, corrected: velocity cm/s along LPS
  // What unwrapping and the eddy-current fit did. From the cache only `reportJson` is known.
  std::optional<preprocess::CorrectionReport> report;
  nlohmann::json reportJson;  // correction.json
  analysis::EncodingCheck encoding;
  // The stage cache's entry holding this stage's files, when it came from (or went into) it.
  std::optional<std::filesystem::path> cacheEntry;
  StageRun run;
};

struct SegmentationResult {
  // pcmra, mask, labels, vessels, threshold and noise (from the cache: all but methodUsed,
  // which reportJson's threshold_used says)
  segment::Segmentation segmentation;
  TriangleMesh surface;       // vessel wall, LPS mm
  nlohmann::json reportJson;  // segmentation.json
  std::optional<std::filesystem::path> cacheEntry;
  StageRun run;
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

// One frame's vortex surface: the isosurface at the level around the frame's kept regions (LPS
// mm), and the track of each point (0 where none is near).
struct VortexSurface {
  TriangleMesh mesh;
  std::vector<float> trackPerPoint;
};

// The levels that made a vortex region: its voxels pass `extent`, its extreme `seed`.
struct RegionLevels {
  double extent = 0.0;
  double seed = 0.0;
};

struct CriterionResult {
  std::string name;  // "lambda2" or "residual_vorticity"
  std::string unit;  // "1/s^2" or "1/s"
  analysis::VortexSide side = analysis::VortexSide::Below;
  MaskedField field;  // per frame, 0 outside the vessel
  // The level velocity noise alone passes at the false-alarm rate; `level` is it unless an
  // absolute level was given.
  double noiseLevel = 0.0;
  double strongest = 0.0;  // the strongest region's extreme at the noise level (0: none)
  // The regions at the noise (or absolute) level that the tracks were formed from pass `level`
  // and `seedLevel`; with "fractions of its track's strongest" each kept region has its own
  // (regionLevels).
  double level = 0.0;
  double seedLevel = 0.0;
  std::string levelRule;        // "noise", "fractions of its track's strongest" or "absolute"
  std::string confirmedBy;      // what else a region must pass ("" = nothing)
  std::string gradient;         // the gradient the criterion is computed on
  int borderLayersLeftOut = 0;  // grid border layers where its regions are not looked for
  std::vector<analysis::FrameVortexRegions> regions;    // per frame
  std::vector<std::vector<RegionLevels>> regionLevels;  // per frame and region (label - 1)
  std::vector<analysis::VortexTrack> tracks;
  std::vector<VortexSurface> surfaces;  // per frame
  nlohmann::json summary() const;       // its part of metrics.json
};

struct VortexDetection {
  // lambda2 (the primary criterion: docs/methods/vortex-regions.md), then residual vorticity
  // when asked.
  std::vector<CriterionResult> criteria;
  std::vector<PolylineSet> coreLines;  // per frame, when asked (else empty)
  // For the user to compare with: Q (1/s^2) and |vorticity| (1/s) per frame, 0 outside the
  // vessel.
  MaskedField q, vorticityMagnitude;
};

struct AnalysisResult {
  // The velocity the derivatives were taken of: the corrected study itself when no filter ran.
  std::shared_ptr<const FlowSeries> filtered;
  FilterOutcome filter;
  VelocityNoise noise;
  VortexDetection vortices;
  // On the corrected (unfiltered) velocity: flow and energy do not depend on the filter.
  std::vector<analysis::FrameFlowMetrics> flow;       // per frame, in the vessel
  std::vector<analysis::FlowThroughPlane> planeFlow;  // per measurement plane
  double rrIntervalMs = 0.0;
  StageRun run;
};

}  // namespace flowlens::pipeline
