// flowlens-cli regress: one case processed and compared with its baseline
// (pipeline/Regression.h, docs/regression.md); exit 0 when every check holds, 1 otherwise.

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "CliArgs.h"
#include "Commands.h"
#include "ProgressLine.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/ProcessCase.h"
#include "flowlens/pipeline/Regression.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

// A scratch folder for the run's result, removed whatever happens.
class ScratchFolder {
 public:
  ScratchFolder()
      : path_(fs::temp_directory_path() / ("flowlens-regress-" + std::to_string(::getpid()))) {}
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

int runRegress(const std::vector<std::string>& argv) {
  const CliArgs args(argv, commandOptions().at("regress"));
  if (args.positional().size() != 1) throw UsageError("regress needs one case (DICOM directory)");
  if (!args.has("baseline")) throw UsageError("regress needs --baseline DIR");
  const fs::path input = args.positional()[0];
  const fs::path baseline = args.text("baseline", "");
  const bool update = args.has("update-baseline");
  const pipeline::BaselineLayout layout{baseline};
  // The baseline's parameters, unless --params gives others (or there is no baseline yet).
  nlohmann::json parameters = nlohmann::json::object();
  if (args.has("params"))
    parameters = pipeline::readParameterFile(args.text("params", ""));
  else if (!update || fs::exists(layout.description()))
    parameters = pipeline::baselineParameters(baseline);
  const auto caseParameters = pipeline::parametersFromJson(
      parameters, args.has("params") ? args.text("params", "") : layout.root.string());
  pipeline::RegressionTolerances tolerances;
  if (args.has("tolerances"))
    tolerances = pipeline::readTolerances(args.text("tolerances", ""));
  else if (fs::exists(layout.tolerances()))
    tolerances = pipeline::readTolerances(layout.tolerances());
  // No cache unless asked: a regression run tests the software, all of it.
  const pipeline::StageCache cache(
      args.has("cache") ? std::optional<fs::path>(args.text("cache", "")) : std::nullopt);
  const auto start = std::chrono::steady_clock::now();
  const ScratchFolder scratch;
  pipeline::processCase(input, scratch.path(), caseParameters, cache,
                        makeProgressLine(args.has("quiet")));
  if (update) {
    pipeline::writeBaseline(baseline, input, scratch.path());
    std::cout << "baseline written: " << baseline.string() << "\n";
    return 0;
  }
  const auto checks = pipeline::compareWithBaseline(baseline, input, scratch.path(), tolerances);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << pipeline::regressionSummary(checks);
  if (args.has("junit")) {
    const fs::path junit = args.text("junit", "");
    checkResultFile(junit, {{input, "the input"}, {baseline, "the baseline"}}, "<?xml");
    writeTextFileAtomically(junit, pipeline::junitXml(checks, input.filename().string(), seconds));
    std::cout << "JUnit report: " << junit.string() << "\n";
  }
  const bool passed = std::all_of(checks.begin(), checks.end(),
                                  [](const pipeline::RegressionCheck& c) { return c.passed; });
  return passed ? 0 : 1;
}

}  // namespace flowlens::cli
