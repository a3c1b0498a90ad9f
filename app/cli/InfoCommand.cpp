// flowlens-cli info: what was found below a directory and what it was recognised as.

#include <algorithm>
#include <cctype>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "Commands.h"
#include "ImportOptionsFromArgs.h"
#include "ProgressLine.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/TerminalText.h"
#include "flowlens/io/StudyJson.h"
#include "flowlens/pipeline/StudyScan.h"

namespace flowlens::cli {

dicom::ImportOptions importOptionsFromArgs(const CliArgs& args) {
  dicom::ImportOptions options;
  if (args.has("venc")) {
    options.vencOverrideCmS = args.numbers("venc", 3, dicom::kMinVencCmS, dicom::kMaxVencCmS, true);
  }
  if (args.has("flip")) {
    std::string list = args.text("flip", "");
    for (char c : list) {
      if (c == ',') continue;
      const std::string axes = "LPS";
      const auto pos = axes.find(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
      if (pos == std::string::npos) throw UsageError("--flip takes L, P and/or S, e.g. --flip L,S");
      options.flip[pos] = true;
    }
  }
  if (args.has("permute")) {
    std::string list = args.text("permute", "");
    std::string letters;
    for (char c : list)
      if (c != ',') letters += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const std::string axes = "LPS";
    if (letters.size() != 3 || !std::is_permutation(letters.begin(), letters.end(), axes.begin()))
      throw UsageError("--permute takes L, P and S in a new order, e.g. --permute S,P,L");
    for (int a = 0; a < 3; ++a) options.permute[a] = static_cast<int>(axes.find(letters[a]));
  }
  options.studyInstanceUid = args.text("study", "");
  options.magnitudeSeriesNumber = args.integer("magnitude-series", 0, 0, 1000000);
  return options;
}

int runInfo(const std::vector<std::string>& argv) {
  const CliArgs args(argv, commandOptions().at("info"));
  if (args.positional().size() != 1) throw UsageError("info needs one input directory");
  const auto options = importOptionsFromArgs(args);
  const pipeline::StudyScanReport report =
      pipeline::scanStudy(args.positional()[0], options, makeProgressLine(true));
  const auto& scan = report.scan;
  const auto& used = report.usedSeries;
  const auto& error = report.error;
  const auto& check = report.encoding;
  const bool refused = error.empty() && check.anotherIsBetter && args.has("strict-encoding");
  if (args.has("json")) {
    std::cout << io::jsonText(report.toJson()) << "\n";
    return error.empty() && !refused ? 0 : 1;
  }

  // Header text and file names reach the terminal only through terminalText.
  std::ostringstream out;
  out << "Input: " << scan.root.string() << " (" << scan.filesSeen << " files)\n";
  for (const auto& w : scan.warnings) out << "warning: " << w << "\n";
  out << "Series:\n";
  for (std::size_t s = 0; s < scan.series.size(); ++s) {
    const auto& x = scan.series[s];
    out << "  " << (used.count(s) ? "[used]    " : "[ignored] ") << x.label() << ", " << x.fileCount
        << " files";
    if (!x.vendorStyle.empty()) out << ", " << x.vendorStyle << " conventions";
    if (x.magnitudeImages) out << ", " << x.magnitudeImages << " magnitude images";
    if (x.velocityImages) out << ", " << x.velocityImages << " velocity images";
    if (x.velocityImages && !x.vencSource.empty()) out << ", VENC from " << x.vencSource;
    if (!x.ignoredReason.empty() && !used.count(s)) out << "\n      reason: " << x.ignoredReason;
    out << "\n";
  }
  if (!error.empty()) {
    out << "No 4D flow study could be assembled:\n" << error << "\n";
    std::cout << terminalText(out.str());
    return 1;
  }
  const auto& plan = *report.plan;
  const auto& g = plan.geometry;
  out << std::fixed << std::setprecision(3);
  out << "4D flow study (" << plan.vendorStyle << " conventions):\n"
      << "  grid: " << g.size[0] << " x " << g.size[1] << " x " << g.size[2] << " voxels, "
      << plan.triggerTimesMs.size() << " frames\n"
      << "  spacing (mm): " << g.spacingMm.transpose() << "\n"
      << "  origin (mm, LPS): " << g.originLps.transpose() << "\n"
      << "  voxel axes (LPS): i " << g.direction.col(0).transpose() << " | j "
      << g.direction.col(1).transpose() << " | k " << g.direction.col(2).transpose() << "\n"
      << "  trigger times (ms): " << plan.triggerTimesMs.front() << " to "
      << plan.triggerTimesMs.back() << "\n";
  for (int e = 0; e < 3; ++e) {
    out << "  encoding " << e + 1 << ": direction (LPS) "
        << plan.encoding[e].directionLps.transpose() << ", VENC " << plan.encoding[e].vencCmS
        << " cm/s\n";
  }
  out << "  patient: " << scan.patient.name << " (" << scan.patient.id << ")\n";
  for (const auto& n : plan.notes) out << "  note: " << n << "\n";
  out << "  " << check.summary() << "\n";
  std::cout << terminalText(out.str());
  if (refused) {
    std::cerr << "flowlens-cli: error: another encoding mapping fits the data clearly better "
                 "(--strict-encoding)\n";
    return 1;
  }
  return 0;
}

}  // namespace flowlens::cli
