#pragma once
// The case files of docs/outputs.md, written from a Case's results: one consumer of them (the
// workstation's views are another).

#include <filesystem>
#include <nlohmann/json.hpp>

#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/Case.h"

namespace flowlens::pipeline {

// One stage's files into `dir` (an existing directory: processCase's staged output). Files that
// came from the stage cache are linked from its entry; write them as soon as the stage is done
// (Case::run's stageDone), before a later store may evict that entry.
void writeStageFiles(const Case& c, ParameterStage stage, const std::filesystem::path& dir,
                     const Progress& progress = {});
// parameters.json and metrics.json; the stages must be up to date (Case::upToDate). Returns
// what metrics.json holds.
nlohmann::json writeCaseSummary(const Case& c, const std::filesystem::path& dir);

// Every case file of a Case that has run (its stages up to date) into a new result directory
// `out`, as `process --out` writes it: staged beside it and renamed into place when complete,
// and refused (InputError) where `process` would refuse it (the input inside it, a folder not
// written by FlowLens, ...). Stage files linked from a cache entry that was evicted since are
// written again from memory when they can be, else the export fails naming them. Returns what
// metrics.json holds.
nlohmann::json exportCase(const Case& c, const std::filesystem::path& out,
                          const Progress& progress = {});

}  // namespace flowlens::pipeline
