// flowlens-cli cohort: every case of a manifest processed by its own `flowlens-cli process`
// call (this program again), --jobs at a time, then the cohort's tables (cohort/Cohort.h,
// docs/cohorts.md). A separate process per case keeps one case's failure, even a crash, from
// touching the others.

#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "ProgressLine.h"
#include "SelfProcess.h"
#include "flowlens/cohort/Cohort.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/CaseParameters.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

const char* runName(cohort::CaseRun run) {
  switch (run) {
    case cohort::CaseRun::Reused:
      return "reused";
    case cohort::CaseRun::Processed:
      return "processed";
    default:
      return "failed";
  }
}

}  // namespace

int runCohort(const CommandLine& line) {
  const OptionValues& args = line.options;
  const int jobs = args.integer("jobs");
  const auto manifest = cohort::readCohortManifest(line.operands[0]);
  const cohort::CohortLayout layout{fs::absolute(args.text("out"))};
  cohort::prepareCohortFolder(layout, manifest);
  if (!args.has("tables-only")) {
    const nlohmann::json parameters = args.has("params")
                                          ? pipeline::readParameterFile(args.text("params"))
                                          : nlohmann::json::object();
    std::vector<std::string> cacheOptions;
    if (args.has("no-cache")) cacheOptions = {"--no-cache"};
    // Absolute: a workflow engine runs the jobs from another folder.
    if (args.has("cache")) cacheOptions = {"--cache", fs::absolute(args.text("cache")).string()};
    const auto caseJobs = cohort::writeCaseJobs(layout, manifest, parameters, cacheOptions);
    if (args.has("emit")) {  // snakemake, the one workflow engine it writes for
      const fs::path snakefile = layout.root / cohort::kSnakefile;
      writeTextFileAtomically(snakefile,
                              cohort::snakemakeWorkflow(layout, manifest, caseJobs,
                                                        fs::read_symlink("/proc/self/exe")));
      std::cout << "workflow: " << snakefile.string() << " (run: snakemake --snakefile "
                << snakefile.string() << " --cores " << jobs << ")\n";
      return 0;
    }
    const auto runs = cohort::runCohortCases(layout, manifest, caseJobs, jobs, runSelf,
                                             makeProgressLine(args.has("quiet")));
    for (std::size_t i = 0; i < runs.size(); ++i)
      std::cout << manifest.cases[i].id << ": " << runName(runs[i]) << "\n";
  }
  const auto tables = cohort::writeCohortTables(layout, manifest);
  std::cout << tables.done << " of " << manifest.cases.size() << " cases done";
  if (tables.failed)
    std::cout << ", " << tables.failed << " failed (" << layout.failureTable().string() << ")";
  std::cout << "\ntables: " << layout.caseTable().string() << ", "
            << layout.comparisonTable().string() << "\n";
  for (const auto& c : manifest.cases)
    if (!cohort::caseIsDone(layout, c))
      std::cerr << "flowlens-cli: case " << c.id << " (" << c.input.string() << ") failed: see "
                << layout.logFile(c.id).string() << "\n";
  return tables.failed ? 1 : 0;
}

}  // namespace flowlens::cli
