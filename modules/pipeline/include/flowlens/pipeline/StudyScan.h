#pragma once
// What a folder holds, as `info` and the workstation's study browser show it: every series
// found (used or ignored, and why), the 4D flow study they form or why none, and the
// encoding-direction check on its decoded velocity.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "flowlens/analysis/EncodingCheck.h"
#include "flowlens/core/Progress.h"
#include "flowlens/dicom/FlowImporter.h"

namespace flowlens::pipeline {

struct StudyScanReport {
  dicom::ScanResult scan;
  std::optional<dicom::ImportPlan> plan;  // when a 4D flow study could be assembled
  std::string error;                      // else why not (names the series, slice or file)
  std::set<std::size_t> usedSeries;       // indices into scan.series
  analysis::EncodingCheck encoding;       // on the decoded velocity, with a plan
  // The report as `info --json` writes it (docs/cli.md).
  nlohmann::json toJson() const;
};

// Scans `dir`, plans the import with `options` and decodes the velocity for the encoding check.
// Bad or missing DICOM is reported in `error`, not thrown; CancelledError is.
StudyScanReport scanStudy(const std::filesystem::path& dir, const dicom::ImportOptions& options,
                          const Progress& progress = {});

}  // namespace flowlens::pipeline
