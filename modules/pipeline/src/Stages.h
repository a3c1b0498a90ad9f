#pragma once
// Internal: the stages of a `process` run. Each writes its result files into the (staged) output
// directory; the cached stages take them from the stage cache when their key matches.

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/StageCache.h"

namespace flowlens::pipeline::detail {

struct StageRun {
  std::string key;
  bool fromCache = false;
  double seconds = 0.0;
  bool cacheStoreFailed = false;
  std::string cacheWarning;  // a damaged cache entry was discarded
};

struct CorrectedStudy {
  FlowSeries series;
  nlohmann::json report;  // correction.json
  StageRun run;
};

// Import (DICOM directory or exported study) and correction. Files: study.pvd, study.json,
// frames/ (velocity, magnitude, wrap_count), correction.json, static_mask.vti (with eddy).
CorrectedStudy correctionStage(const std::filesystem::path& input, const CaseParameters& p,
                               const StageCache& cache, const std::filesystem::path& out,
                               const Progress& progress);

struct VesselResult {
  std::vector<std::uint8_t> mask;
  nlohmann::json report;  // segmentation.json
  StageRun run;
};

// PCMRA segmentation and the vessel surface. Files: segmentation.vti (pcmra, vessel_mask),
// vessel_surface.vtp, segmentation.json.
VesselResult segmentationStage(const FlowSeries& corrected, const std::string& correctionKey,
                               const CaseParameters& p, const StageCache& cache,
                               const std::filesystem::path& out, const Progress& progress);

// Filtering, derivatives, vortex regions and surfaces, quantification. Not cached (it is the
// stage whose parameters change most). Files: analysis.pvd + analysis/, vortices_*.pvd +
// vortices/, pod_spectrum.csv, curves.csv, vortex_regions.csv. Returns its part of
// metrics.json. Takes the corrected series by value (move it in): the filter works in place.
nlohmann::json analysisStage(FlowSeries series, const std::vector<std::uint8_t>& vessel,
                             const CaseParameters& p, const std::filesystem::path& out,
                             const Progress& progress);

// Runs `compute` into `out` unless the cache has the entry, in which case its files are copied;
// stores a computed result. `files` lists what the stage writes (missing ones are skipped).
StageRun cachedStage(const std::string& stage, const std::string& key, const StageCache& cache,
                     const std::filesystem::path& out, const std::vector<std::string>& files,
                     const std::function<void()>& compute);

}  // namespace flowlens::pipeline::detail
