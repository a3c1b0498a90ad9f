// flowlens-cli phantom: writes a phantom study as DICOM plus its ground truth as .vti.

#include <iostream>

#include "Commands.h"
#include "ProgressLine.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/PhantomCase.h"
#include "flowlens/pipeline/PhantomOptions.h"

namespace fs = std::filesystem;

namespace flowlens::cli {

int runPhantom(const CommandLine& line) {
  const OptionValues& options = line.options;
  const fs::path out = options.text("out");
  pipeline::PhantomRecipe r;
  try {
    r = pipeline::phantomRecipeFromOptions(options);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  const auto written = pipeline::writePhantomCase(r, out, makeProgressLine(options.has("quiet")));
  const auto& g = written.geometry;
  std::cout << "wrote " << written.dicomFiles << " DICOM files (" << dicom::styleName(r.style)
            << " style, " << r.shape << " phantom, " << g.size[0] << "x" << g.size[1] << "x"
            << g.size[2] << " voxels, " << r.frames << " frames) to " << (out / "dicom").string()
            << "\nground truth in " << (out / "truth").string() << "\n";
  return 0;
}

}  // namespace flowlens::cli
