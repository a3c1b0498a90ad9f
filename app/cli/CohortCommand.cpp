// flowlens-cli cohort: every case of a manifest processed by its own `flowlens-cli process`
// call (this program again), --jobs at a time, then the cohort's tables (pipeline/Cohort.h,
// docs/cohorts.md). A separate process per case keeps one case's failure, even a crash, from
// touching the others.

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "CliArgs.h"
#include "Commands.h"
#include "ProgressLine.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/Cohort.h"

extern char** environ;

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

// Runs this program with `arguments`, its output and errors into `logFile`: "" when it exits
// with 0, else its exit status and the last line it wrote.
std::string runSelf(const std::vector<std::string>& arguments, const fs::path& logFile) {
  std::vector<std::string> argv{"flowlens-cli"};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  std::vector<char*> pointers;
  for (auto& a : argv) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, logFile.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int failed =
      posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, pointers.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed) return std::string("could not start flowlens-cli process: ") + std::strerror(failed);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return "lost the flowlens-cli process of this case";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  return WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                           : "killed by signal " + std::to_string(WTERMSIG(status));
}

const char* runName(pipeline::CaseRun run) {
  switch (run) {
    case pipeline::CaseRun::Reused:
      return "reused";
    case pipeline::CaseRun::Processed:
      return "processed";
    default:
      return "failed";
  }
}

}  // namespace

int runCohort(const std::vector<std::string>& argv) {
  const CliArgs args(argv, commandOptions().at("cohort"));
  if (args.positional().size() != 1) throw UsageError("cohort needs one manifest (CSV)");
  if (!args.has("out")) throw UsageError("cohort needs --out DIR");
  const int jobs = args.integer("jobs", 1, 1, 64);
  const auto manifest = pipeline::readCohortManifest(args.positional()[0]);
  const pipeline::CohortLayout layout{fs::absolute(args.text("out", ""))};
  pipeline::prepareCohortFolder(layout, manifest);
  if (!args.has("tables-only")) {
    const nlohmann::json parameters = args.has("params")
                                          ? pipeline::readParameterFile(args.text("params", ""))
                                          : nlohmann::json::object();
    std::vector<std::string> cacheOptions;
    if (args.has("no-cache")) cacheOptions = {"--no-cache"};
    if (args.has("cache")) cacheOptions = {"--cache", args.text("cache", "")};
    const auto caseJobs = pipeline::writeCaseJobs(layout, manifest, parameters, cacheOptions);
    if (args.has("emit")) {
      if (args.text("emit", "") != "snakemake")
        throw UsageError("--emit takes snakemake, not " + args.text("emit", ""));
      const fs::path snakefile = layout.root / pipeline::kSnakefile;
      writeTextFileAtomically(snakefile,
                              pipeline::snakemakeWorkflow(layout, manifest, caseJobs,
                                                          fs::read_symlink("/proc/self/exe")));
      std::cout << "workflow: " << snakefile.string() << " (run: snakemake --snakefile "
                << snakefile.string() << " --cores " << jobs << ")\n";
      return 0;
    }
    const auto runs = pipeline::runCohortCases(layout, manifest, caseJobs, jobs, runSelf,
                                               makeProgressLine(args.has("quiet")));
    for (std::size_t i = 0; i < runs.size(); ++i)
      std::cout << manifest.cases[i].id << ": " << runName(runs[i]) << "\n";
  }
  const auto tables = pipeline::writeCohortTables(layout, manifest);
  std::cout << tables.done << " of " << manifest.cases.size() << " cases done";
  if (tables.failed)
    std::cout << ", " << tables.failed << " failed (" << layout.failureTable().string() << ")";
  std::cout << "\ntables: " << layout.caseTable().string() << ", "
            << layout.comparisonTable().string() << "\n";
  for (const auto& c : manifest.cases)
    if (!pipeline::caseIsDone(layout, c))
      std::cerr << "flowlens-cli: case " << c.id << " (" << c.input.string() << ") failed: see "
                << layout.logFile(c.id).string() << "\n";
  return tables.failed ? 1 : 0;
}

}  // namespace flowlens::cli
