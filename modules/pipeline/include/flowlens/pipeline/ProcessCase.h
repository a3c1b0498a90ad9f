#pragma once
// One `process` run: DICOM (or an exported study) -> correction -> segmentation -> filter ->
// derivatives -> vortex regions and surfaces -> quantification, into one output directory that
// appears complete or not at all. Early stages come from the stage cache when their inputs and
// parameters are unchanged.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/StageCache.h"

namespace flowlens::pipeline {

struct StageSummary {
  std::string name;
  bool fromCache = false;
  double seconds = 0.0;
};

struct CaseResult {
  std::vector<StageSummary> stages;
  nlohmann::json metrics;             // what metrics.json holds
  std::vector<std::string> warnings;  // e.g. the cache could not be written
};

// Writes into `outputDirectory` (replacing it on success): parameters.json, metrics.json and the
// files of each stage (docs/outputs.md). Throws InputError (bad input or parameters) or
// CancelledError; the output directory is then left as it was.
CaseResult processCase(const std::filesystem::path& input,
                       const std::filesystem::path& outputDirectory,
                       const CaseParameters& parameters, const StageCache& cache,
                       const Progress& progress = {});

}  // namespace flowlens::pipeline
