// flowlens-cli import: DICOM -> .pvd/.vti study (velocity cm/s along LPS) plus study.json.

#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "ProgressLine.h"
#include "flowlens/analysis/EncodingCheck.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/OutputSafety.h"
#include "flowlens/dicom/ImportCommandOptions.h"
#include "flowlens/io/StudyExport.h"

namespace fs = std::filesystem;

namespace flowlens::cli {

int runImport(const CommandLine& line) {
  const OptionValues& args = line.options;
  const auto options = dicom::importOptionsFrom(args);
  const fs::path input = line.operands[0], out = args.text("out");
  checkResultDirectory(out, {{input, "input"}});  // before the import, not after it
  const Progress progress = makeProgressLine(args.has("quiet"));
  FlowSeries series = dicom::importFlowStudy(input, options, progress);
  const analysis::EncodingCheck check = analysis::checkEncoding(series);
  series.provenance.notes.push_back(check.summary());
  if (check.anotherIsBetter && args.has("strict-encoding"))
    throw InputError(check.summary() + " (--strict-encoding)");
  io::exportStudy(series, out, progress, {}, {{input, "input"}});
  const auto& g = series.geometry;
  std::cout << "imported " << g.size[0] << "x" << g.size[1] << "x" << g.size[2] << " voxels x "
            << series.frameCount() << " frames (" << series.provenance.vendorStyle
            << " conventions, " << series.provenance.fileCount << " files) to " << args.text("out")
            << "/study.pvd\n";
  for (const auto& n : series.provenance.notes) std::cout << "note: " << n << "\n";
  return 0;
}

}  // namespace flowlens::cli
