#pragma once
// A cohort run (docs/cohorts.md): every case of a manifest processed by its own `flowlens-cli
// process` call, N at a time, into one cohort folder; cases whose result already matches their
// input and parameters are reused, a failing case is listed and never stops the others; then the
// tables: the per-case metrics and the group comparison.

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flowlens/cohort/CohortManifest.h"
#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseMetrics.h"

namespace flowlens::cohort {

// The file every cohort folder carries; an existing folder without it is not written into.
inline constexpr const char* kCohortMarkerFile = ".flowlens-cohort";

// The cohort folder's files, named in this one place.
struct CohortLayout {
  std::filesystem::path root;
  std::filesystem::path caseDirectory(const std::string& id) const { return root / "cases" / id; }
  std::filesystem::path parametersFile(const std::string& id) const {
    return root / "parameters" / (id + ".json");
  }
  std::filesystem::path logFile(const std::string& id) const {
    return root / "logs" / (id + ".log");
  }
  std::filesystem::path caseTable() const { return root / "cases.csv"; }
  std::filesystem::path comparisonTable() const { return root / "comparison.csv"; }
  std::filesystem::path failureTable() const { return root / "failures.csv"; }
  std::filesystem::path agreementTable() const { return root / "agreement.csv"; }
  std::filesystem::path report() const { return root / "report.html"; }
};

// Makes the folder (and its marker) or checks that it is a cohort folder; refuses (InputError)
// a folder that is not one, a file, or one that overlaps the manifest or a case's input.
void prepareCohortFolder(const CohortLayout& layout, const CohortManifest& manifest);

// Writes each case's parameters file (the cohort's parameters with the case's overrides),
// atomically and only when its content changes (a workflow engine goes by modification times),
// and returns the `process` call of each case: the arguments after the program,
// `extraArguments` (e.g. the cache options) last.
std::vector<std::vector<std::string>> writeCaseJobs(const CohortLayout& layout,
                                                    const CohortManifest& manifest,
                                                    const nlohmann::json& cohortParameters,
                                                    const std::vector<std::string>& extraArguments);

// Whether the case's folder holds a result made from its input as it is now and its parameters
// file: the analysis stage's key in its metrics.json against the one they give. Never throws:
// a case that cannot be checked (missing input, bad parameters) is simply not done.
bool caseIsDone(const CohortLayout& layout, const CohortCase& c);

// Runs `runCase(arguments, logFile)` for every case not done, `jobs` at a time; it returns ""
// on success, else what went wrong. Reports progress per case finished.
enum class CaseRun { Reused, Processed, Failed };
using CaseRunner = std::function<std::string(const std::vector<std::string>& arguments,
                                             const std::filesystem::path& logFile)>;
std::vector<CaseRun> runCohortCases(const CohortLayout& layout, const CohortManifest& manifest,
                                    const std::vector<std::vector<std::string>>& jobs,
                                    int parallelJobs, const CaseRunner& runCase,
                                    const Progress& progress = {});

// The same cohort as a snakemake workflow (docs/cohorts.md): a rule per case that makes its log
// by the case's `process` call (`program` with `jobs`), a failing case included, and a final
// rule that writes the tables with `program cohort MANIFEST --out DIR --tables-only`.
std::string snakemakeWorkflow(const CohortLayout& layout, const CohortManifest& manifest,
                              const std::vector<std::vector<std::string>>& jobs,
                              const std::filesystem::path& program);
inline constexpr const char* kSnakefile = "Snakefile";

// Reads what the folder holds (and nothing else: the aggregation step of a workflow engine
// calls it too) and writes cases.csv (the done cases' metrics), failures.csv (the others, with
// the error their log gives), comparison.csv (every pair of groups, every metric),
// agreement.csv (paired cases) and report.html, each atomically.
struct CohortTables {
  int done = 0;
  int failed = 0;
};
CohortTables writeCohortTables(const CohortLayout& layout, const CohortManifest& manifest);

}  // namespace flowlens::cohort
