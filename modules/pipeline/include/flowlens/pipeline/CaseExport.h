#pragma once
// The case files of docs/outputs.md, written from a Case's results: one consumer of them (the
// workstation's views are another).

#include <filesystem>
#include <nlohmann/json.hpp>

#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/Case.h"

namespace flowlens::pipeline {

// Writes parameters.json, metrics.json and every stage's files that the case has run (up to
// its last stage) into `dir`, an existing empty directory (processCase's staged output). The
// stages must be up to date (Case::upToDate). Stage files that came from the cache are linked
// from its entry. Returns what metrics.json holds.
nlohmann::json writeCaseFiles(const Case& c, const std::filesystem::path& dir,
                              const Progress& progress = {});

}  // namespace flowlens::pipeline
