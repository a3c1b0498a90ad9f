// flowlens-cli info: what was found below a directory and what it was recognised as.

#include <iomanip>
#include <iostream>
#include <sstream>

#include "Commands.h"
#include "ProgressLine.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/TerminalText.h"
#include "flowlens/dicom/ImportCommandOptions.h"
#include "flowlens/io/StudyJson.h"
#include "flowlens/pipeline/StudyScan.h"

namespace flowlens::cli {

int runInfo(const CommandLine& line) {
  const OptionValues& args = line.options;
  const pipeline::StudyScanReport report =
      pipeline::scanStudy(line.operands[0], dicom::importOptionsFrom(args), makeProgressLine(true));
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
