// flowlens-cli process: the whole analysis of one case (pipeline::processCase). Parameters come
// from --params FILE (the parameters.json of an earlier run, or a preset), then the options
// given on the command line; all of them are written to OUT/parameters.json.

#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "ProgressLine.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/TerminalText.h"
#include "flowlens/dicom/ImportCommandOptions.h"
#include "flowlens/pipeline/ParameterSchema.h"
#include "flowlens/pipeline/ProcessCase.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

// The command-line options as changes to the parameter JSON, so that one validation covers both;
// in the schema's order, so that e.g. --eddy-order -1 comes before --no-robust.
void applyOptions(const OptionValues& args, nlohmann::json& j) {
  for (const auto& spec : pipeline::parameterSchema()) {
    if (spec.cliOption.empty() || !args.has(spec.cliOption)) continue;
    try {
      pipeline::applyCliOption(spec.cliOption, args.text(spec.cliOption), j);
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
  }
}

}  // namespace

int runProcess(const CommandLine& line) {
  const OptionValues& args = line.options;
  nlohmann::json j = args.has("params") ? pipeline::readParameterFile(args.text("params"))
                                        : nlohmann::json::object();
  applyOptions(args, j);
  pipeline::CaseParameters parameters;
  try {
    parameters =
        pipeline::parametersFromJson(j, args.has("params") ? args.text("params") : "command line");
  } catch (const InputError& e) {
    if (args.has("params")) throw;
    throw UsageError(e.what());  // only options were given: it is the command line's fault
  }
  const auto importOptions = dicom::importOptionsFrom(args);
  if (args.has("venc")) parameters.import.vencOverrideCmS = importOptions.vencOverrideCmS;
  if (args.has("flip")) parameters.import.flip = importOptions.flip;
  if (args.has("permute")) parameters.import.permute = importOptions.permute;
  if (args.has("magnitude-series"))
    parameters.import.magnitudeSeriesNumber = importOptions.magnitudeSeriesNumber;
  if (args.has("study")) parameters.import.studyInstanceUid = importOptions.studyInstanceUid;

  std::optional<fs::path> cacheDirectory;
  if (!args.has("no-cache"))
    cacheDirectory = args.has("cache") ? std::optional<fs::path>(args.text("cache"))
                                       : pipeline::defaultCacheDirectory();
  const double maxGb = args.number("cache-max-gb");
  const pipeline::StageCache cache(cacheDirectory,
                                   static_cast<std::uintmax_t>(maxGb * 1024 * 1024 * 1024));
  const Progress progress = makeProgressLine(args.has("quiet"));
  const fs::path out = args.text("out");
  const auto result = pipeline::processCase(line.operands[0], out, parameters, cache, progress);

  for (const auto& w : result.warnings)
    std::cerr << "flowlens-cli: warning: " << terminalText(w) << "\n";
  for (const auto& s : result.stages) {
    std::cout << s.name << ": " << (s.fromCache ? "from cache" : "computed") << ", " << s.seconds
              << " s\n";
  }
  const auto& m = result.metrics;
  if (m.contains("vessel")) {
    std::cout << "vessel: " << m["vessel"]["vessel_volume_ml"].get<double>() << " ml\n";
  }
  if (m.contains("vortices")) {
    for (const auto& [name, v] : m["vortices"].items()) {
      if (!v.contains("level")) continue;  // core lines have no level
      double largest = 0.0;
      for (double x : v["vortex_volume_ml_per_frame"]) largest = std::max(largest, x);
      std::cout << name << " vortices: noise level " << v["noise_level"].get<double>() << " "
                << v["unit"].get<std::string>() << " (" << v["level_rule"].get<std::string>()
                << "), " << v["tracks"].size() << " tracks, largest vortex volume " << largest
                << " ml\n";
    }
  }
  std::cout << "results: " << out.string() << " (metrics.json, parameters.json)\n";
  return 0;
}

int runParameters(const CommandLine&) {
  std::cout << pipeline::parameterTableMarkdown();
  return 0;
}

}  // namespace flowlens::cli
