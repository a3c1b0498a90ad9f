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
#include "flowlens/analysis/FlowFilter.h"
#include "flowlens/analysis/FlowMetrics.h"
#include "flowlens/analysis/FlowQuantification.h"
#include "flowlens/analysis/ProperOrthogonalDecomposition.h"
#include "flowlens/analysis/VortexDetection.h"
#include "flowlens/analysis/VortexRegions.h"
#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Polylines.h"
#include "flowlens/core/TriangleMesh.h"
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

struct AnalysisResult {
  // The velocity the derivatives were taken of: the corrected study itself when no filter ran.
  std::shared_ptr<const FlowSeries> filtered;
  analysis::FilterOutcome filter;
  analysis::VelocityNoise noise;
  analysis::VortexDetection vortices;
  // On the corrected (unfiltered) velocity: flow and energy do not depend on the filter.
  std::vector<analysis::FrameFlowMetrics> flow;  // per frame, in the vessel
  double rrIntervalMs = 0.0;
  StageRun run;
};

}  // namespace flowlens::pipeline
