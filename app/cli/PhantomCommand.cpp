// flowlens-cli phantom: writes a phantom study as DICOM plus its ground truth as .vti.

#include <cmath>
#include <iostream>

#include "CliArgs.h"
#include "Commands.h"
#include "ProgressLine.h"
#include "flowlens/core/Error.h"
#include "flowlens/phantom/Phantoms.h"
#include "flowlens/pipeline/PhantomCase.h"

namespace fs = std::filesystem;

namespace flowlens::cli {

int runPhantom(const std::vector<std::string>& argv) {
  const CliArgs args(argv, commandOptions().at("phantom"));
  if (!args.has("out")) throw UsageError("phantom needs --out DIR");
  const fs::path out = args.text("out", "");
  pipeline::PhantomRecipe r;
  r.style = dicom::parseStyle(args.text("style", dicom::styleName(r.style)));
  r.variant = dicom::parseVariant(args.text("variant", "usual"), r.style);
  r.shape = args.text("shape", r.shape);
  if (args.has("size")) {
    const auto size = args.numbers("size", 3, 1, 1024);
    for (int a = 0; a < 3; ++a) {
      if (size[a] != std::floor(size[a])) throw UsageError("--size needs whole positive numbers");
      r.size[a] = static_cast<int>(size[a]);
    }
  }
  if (args.has("spacing")) {
    const auto spacing = args.numbers("spacing", 3, 0.01, 100);
    r.spacingMm = Eigen::Vector3d(spacing[0], spacing[1], spacing[2]);
  }
  if (args.has("tilt-deg")) {
    const auto tilt = args.numbers("tilt-deg", 3, -360, 360);
    r.tiltDeg = Eigen::Vector3d(tilt[0], tilt[1], tilt[2]);
  }
  r.orientation = args.text("orientation", r.orientation);
  try {
    phantom::standardOrientation(r.orientation);
  } catch (const InputError& e) {
    throw UsageError(std::string("--") + e.what());
  }
  r.vencCmS = args.number("venc", r.vencCmS, dicom::kMinVencCmS, dicom::kMaxVencCmS);
  r.peakVelocityCmS = args.number("peak-velocity", r.peakVelocityCmS, 0, 10000);
  r.eddyOrder = args.integer("eddy-order", r.eddyOrder, -1, 3);
  r.eddyAmplitudeCmS = args.number("eddy-amplitude", r.eddyAmplitudeCmS, 0, 1000);
  r.seed =
      static_cast<std::uint64_t>(args.integer("seed", static_cast<int>(r.seed), 0, 2000000000));
  r.frames = args.integer("frames", r.frames, 1, 500);
  r.rrIntervalMs = args.number("rr-interval", r.rrIntervalMs, 1, 100000);
  r.snr = args.number("snr", r.snr, 0, 1e6);
  r.foldOverRows = args.integer("fold-over-rows", r.foldOverRows, 0, r.size[1] / 2);
  r.airAroundBody = !args.has("no-air");

  const auto written = pipeline::writePhantomCase(r, out, makeProgressLine(args.has("quiet")));
  const auto& g = written.geometry;
  std::cout << "wrote " << written.dicomFiles << " DICOM files (" << dicom::styleName(r.style)
            << " style, " << r.shape << " phantom, " << g.size[0] << "x" << g.size[1] << "x"
            << g.size[2] << " voxels, " << r.frames << " frames) to " << (out / "dicom").string()
            << "\nground truth in " << (out / "truth").string() << "\n";
  return 0;
}

}  // namespace flowlens::cli
