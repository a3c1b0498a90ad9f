// flowlens-cli regress: one case processed and compared with its baseline
// (pipeline/Regression.h, docs/regression.md); exit 0 when every check holds, 1 otherwise.

#include <chrono>
#include <filesystem>
#include <iostream>

#include "CliArgs.h"
#include "Commands.h"
#include "ProgressLine.h"
#include "ScratchFolder.h"
#include "SelfProcess.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/ProcessCase.h"
#include "flowlens/pipeline/Regression.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

// The render a baseline keeps and a run is compared with (docs/regression.md): this program's
// own `render`, opaque so that the picture does not depend on the transparency's diffusion.
const std::vector<std::string> kRegressionRender{"--style", "phong",   "--view", "left",
                                                 "--size",  "320x240", "--quiet"};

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
  const ScratchFolder scratch("regress");
  const fs::path result = scratch.path() / "case", image = scratch.path() / "render.png";
  pipeline::processCase(input, result, caseParameters, cache, makeProgressLine(args.has("quiet")));
  std::vector<std::string> render{"render", result.string(), "--out", image.string()};
  render.insert(render.end(), kRegressionRender.begin(), kRegressionRender.end());
  const std::string renderError = runSelf(render, scratch.path() / "render.log");
  if (!renderError.empty())
    std::cerr << "flowlens-cli: warning: the case could not be rendered (" << renderError
              << "): no image " << (update ? "in the baseline" : "to compare") << "\n";
  const auto rendered = renderError.empty() ? std::optional<fs::path>(image) : std::nullopt;
  if (update) {
    pipeline::writeBaseline(baseline, input, result, rendered);
    std::cout << "baseline written: " << baseline.string() << "\n";
    return 0;
  }
  const auto checks = pipeline::compareWithBaseline(baseline, input, result, rendered, tolerances);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << pipeline::regressionSummary(checks);
  if (args.has("junit")) {
    const fs::path junit = args.text("junit", "");
    // Inside the input it would make the baseline stale; inside the baseline, change it.
    for (const auto& [kept, role] : {std::pair{input, "the input"}, {baseline, "the baseline"}}) {
      const auto relative = resolvedPath(junit).lexically_relative(resolvedPath(kept));
      if (!relative.empty() && *relative.begin() != "..")
        throw InputError("--junit " + junit.string() + " lies inside " + role + " (" +
                         kept.string() + "): write it elsewhere");
    }
    checkResultFile(junit, {{input, "the input"}, {baseline, "the baseline"}}, "<?xml");
    writeTextFileAtomically(junit, pipeline::junitXml(checks, input.filename().string(), seconds));
    std::cout << "JUnit report: " << junit.string() << "\n";
  }
  const bool passed = std::all_of(checks.begin(), checks.end(),
                                  [](const pipeline::RegressionCheck& c) { return c.passed; });
  return passed ? 0 : 1;
}

}  // namespace flowlens::cli
