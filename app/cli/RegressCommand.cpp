// flowlens-cli regress: one case processed and compared with its baseline
// (qa/Regression.h, docs/regression.md); exit 0 when every check holds, 1 otherwise.

#include <chrono>
#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "ProgressLine.h"
#include "ScratchFolder.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/PngFile.h"
#include "flowlens/pipeline/ProcessCase.h"
#include "flowlens/qa/Regression.h"
#include "flowlens/review/CaseRender.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

// The render a baseline keeps and a run is compared with (docs/regression.md): the case as
// `render --style phong --view left --size 320x240` draws it, opaque so that the picture does
// not depend on the transparency's diffusion. Returns why it could not be made ("" when made).
std::string renderForRegression(const fs::path& processed, const fs::path& png) {
  review::CaseView view;
  view.style = render::DisplayStyle::Phong;
  view.view = render::ViewPreset::Left;
  view.width = 320;
  view.height = 240;
  view.annotate = false;
  try {
    auto context = render::createHeadlessContext();
    render::Renderer renderer(*context);
    const auto made = review::renderCase(renderer, pipeline::ProcessedCase(processed), view);
    io::writePng(png, {made.image.width, made.image.height, made.image.pixels});
    return "";
  } catch (const CancelledError&) {
    throw;
  } catch (const Error& e) {
    return e.what();
  }
}

}  // namespace

int runRegress(const CommandLine& line) {
  const OptionValues& args = line.options;
  const fs::path input = line.operands[0];
  const fs::path baseline = args.text("baseline");
  const bool update = args.has("update-baseline");
  const qa::BaselineLayout layout{baseline};
  // The baseline's parameters, unless --params gives others (or there is no baseline yet).
  nlohmann::json parameters = nlohmann::json::object();
  if (args.has("params"))
    parameters = pipeline::readParameterFile(args.text("params"));
  else if (!update || fs::exists(layout.description()))
    parameters = qa::baselineParameters(baseline);
  const auto caseParameters = pipeline::parametersFromJson(
      parameters, args.has("params") ? args.text("params") : layout.root.string());
  qa::RegressionTolerances tolerances;
  if (args.has("tolerances"))
    tolerances = qa::readTolerances(args.text("tolerances"));
  else if (fs::exists(layout.tolerances()))
    tolerances = qa::readTolerances(layout.tolerances());
  // No cache unless asked: a regression run tests the software, all of it.
  const pipeline::StageCache cache(args.has("cache") ? std::optional<fs::path>(args.text("cache"))
                                                     : std::nullopt);
  const auto start = std::chrono::steady_clock::now();
  const ScratchFolder scratch("regress");
  const fs::path result = scratch.path() / "case", image = scratch.path() / "render.png";
  pipeline::processCase(input, result, caseParameters, cache, makeProgressLine(args.has("quiet")));
  const std::string renderError = renderForRegression(result, image);
  if (!renderError.empty())
    std::cerr << "flowlens-cli: warning: the case could not be rendered (" << renderError
              << "): no image " << (update ? "in the baseline" : "to compare") << "\n";
  const auto rendered = renderError.empty() ? std::optional<fs::path>(image) : std::nullopt;
  if (update) {
    qa::writeBaseline(baseline, input, result, rendered);
    std::cout << "baseline written: " << baseline.string() << "\n";
    return 0;
  }
  const auto checks = qa::compareWithBaseline(baseline, input, result, rendered, tolerances);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << qa::regressionSummary(checks);
  if (args.has("junit")) {
    const fs::path junit = args.text("junit");
    // Inside the input it would make the baseline stale; inside the baseline, change it.
    for (const auto& [kept, role] : {std::pair{input, "the input"}, {baseline, "the baseline"}}) {
      const auto relative = resolvedPath(junit).lexically_relative(resolvedPath(kept));
      if (!relative.empty() && *relative.begin() != "..")
        throw InputError("--junit " + junit.string() + " lies inside " + role + " (" +
                         kept.string() + "): write it elsewhere");
    }
    checkResultFile(junit, {{input, "the input"}, {baseline, "the baseline"}}, "<?xml");
    writeTextFileAtomically(junit, qa::junitXml(checks, input.filename().string(), seconds));
    std::cout << "JUnit report: " << junit.string() << "\n";
  }
  const bool passed = std::all_of(checks.begin(), checks.end(),
                                  [](const qa::RegressionCheck& c) { return c.passed; });
  return passed ? 0 : 1;
}

}  // namespace flowlens::cli
