// flowlens-cli phantom: writes a phantom study as DICOM plus its ground truth as .vti.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "CliArgs.h"
#include "Commands.h"
#include "ProgressLine.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/OutputSafety.h"
#include "flowlens/dicom/PhantomStudyWriter.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/StudyJson.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/phantom/Phantoms.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

Eigen::Matrix3d orientationAxes(const std::string& name) {
  try {
    return phantom::standardOrientation(name);
  } catch (const InputError& e) {
    throw UsageError(std::string("--") + e.what());
  }
}

void writeGroundTruth(const phantom::SimulatedAcquisition& acq, const fs::path& dir) {
  fs::create_directories(dir / "frames");
  const std::size_t n = acq.geometry.voxelCount();
  std::vector<std::uint8_t> lumen(n);
  for (std::size_t v = 0; v < n; ++v) {
    lumen[v] = acq.tissueClass[v] == static_cast<std::uint8_t>(phantom::TissueClass::Blood);
  }
  const auto& b = acq.backgroundVelocityCmS;
  io::writeVti(dir / "static.vti", acq.geometry,
               {{"tissue_class", {}, acq.tissueClass},
                {"lumen_mask", {}, lumen},
                {"background_velocity", {b[0], b[1], b[2]}, {}}});
  std::vector<io::PvdEntry> entries;
  for (std::size_t f = 0; f < acq.triggerTimesMs.size(); ++f) {
    char name[40];
    std::snprintf(name, sizeof name, "frames/frame_%03zu.vti", f);
    const auto& v = acq.trueVelocityCmS[f];
    io::writeVti(dir / name, acq.geometry, {{"velocity_true", {v[0], v[1], v[2]}, {}}});
    entries.push_back({acq.triggerTimesMs[f], name});
  }
  io::writePvd(dir / "truth.pvd", entries);
}

}  // namespace

int runPhantom(const std::vector<std::string>& argv) {
  const CliArgs args(argv, commandOptions().at("phantom"));
  if (!args.has("out")) throw UsageError("phantom needs --out DIR");
  const fs::path out = args.text("out", "");
  checkResultDirectory(out, {});  // before the simulation, not after it
  const auto style = dicom::parseStyle(args.text("style", "siemens"));
  const auto variant = dicom::parseVariant(args.text("variant", "usual"), style);
  const std::string shape = args.text("shape", "aorta");
  const auto size =
      args.has("size") ? args.numbers("size", 3, 1, 1024) : std::vector<double>{192, 144, 26};
  const auto spacing = args.has("spacing") ? args.numbers("spacing", 3, 0.01, 100)
                                           : std::vector<double>{1.7, 1.7, 2.2};
  const auto tilt =
      args.has("tilt-deg") ? args.numbers("tilt-deg", 3, -360, 360) : std::vector<double>{0, 0, 0};
  const double venc = args.number("venc", 150.0, 0.1, 10000);
  const double peak = args.number("peak-velocity", 120.0, 0, 10000);
  const int eddyOrder = args.integer("eddy-order", -1, -1, 3);
  const double eddyAmplitude = args.number("eddy-amplitude", 2.0, 0, 1000);
  const auto seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0, 2000000000));
  for (int a = 0; a < 3; ++a) {
    if (size[a] != std::floor(size[a])) throw UsageError("--size needs whole positive numbers");
  }

  phantom::AcquisitionParams params;
  const Eigen::Matrix3d direction = rotationFromLpsAnglesDeg(tilt[0], tilt[1], tilt[2]) *
                                    orientationAxes(args.text("orientation", "sagittal"));
  const Eigen::Vector3d centre(4.0, -12.0, 20.0);  // off the origin, as in a real scan
  params.geometry = phantom::centredGrid(
      {static_cast<int>(size[0]), static_cast<int>(size[1]), static_cast<int>(size[2])},
      Eigen::Vector3d(spacing[0], spacing[1], spacing[2]), direction, centre);
  params.frames = args.integer("frames", 20, 1, 500);
  params.rrIntervalMs = args.number("rr-interval", 1000.0, 1, 100000);
  params.snr = args.number("snr", 15.0, 0, 1e6);
  params.seed = seed;
  params.foldOverRows = args.integer("fold-over-rows", 0, 0, static_cast<int>(size[1]) / 2);
  params.encoding = dicom::encodingAxesFor(style, params.geometry, venc);
  if (eddyOrder >= 0) {
    params.background =
        phantom::EddyCurrentField::random(eddyOrder, eddyAmplitude, params.geometry, seed);
  }
  auto flow = phantom::makePhantom(shape, peak);
  flow->setCentre(centre);
  flow->setBodySemiAxes(phantom::bodySemiAxesFor(params.geometry, args.has("no-air")));

  const Progress progress = makeProgressLine(args.has("quiet"));
  const auto acquisition = phantom::simulateAcquisition(*flow, params, progress);
  StagedDirectory staged(out);
  dicom::StudyWriteOptions writeOptions;
  writeOptions.style = style;
  writeOptions.variant = variant;
  writeOptions.rrIntervalMs = params.rrIntervalMs;
  writeOptions.studyDescription = "FlowLens " + shape + " phantom";
  const std::size_t files =
      dicom::writePhantomStudy(acquisition, writeOptions, staged.path() / "dicom", progress);
  writeGroundTruth(acquisition, staged.path() / "truth");

  nlohmann::json encoding = nlohmann::json::array();
  for (const auto& axis : params.encoding) {
    encoding.push_back(
        {{"direction_lps", {axis.directionLps[0], axis.directionLps[1], axis.directionLps[2]}},
         {"venc_cm_per_s", axis.vencCmS}});
  }
  const double sigmaV =
      params.snr > 0 ? std::sqrt(2.0) * venc / (std::numbers::pi * params.snr) : 0.0;
  const nlohmann::json description = {
      {"format", "FlowLens phantom"},
      {"shape", shape},
      {"dicom_style", dicom::styleName(style)},
      {"dicom_variant", dicom::variantName(variant)},
      {"dicom_files", files},
      {"geometry", io::geometryToJson(params.geometry)},
      {"frames", params.frames},
      {"rr_interval_ms", params.rrIntervalMs},
      {"trigger_times_ms", acquisition.triggerTimesMs},
      {"encoding", encoding},
      {"peak_speed_cm_per_s", peak},
      {"centre_lps_mm", {centre[0], centre[1], centre[2]}},  // where the phantom's field sits
      {"snr", params.snr},
      {"fold_over_rows", params.foldOverRows},
      {"air_around_body", !args.has("no-air")},
      {"velocity_noise_sigma_cm_per_s", sigmaV},
      {"eddy_order", eddyOrder},
      {"eddy_amplitude_cm_per_s", eddyOrder >= 0 ? eddyAmplitude : 0.0},
      {"seed", seed},
      {"truth",
       {{"frames", "truth/truth.pvd (velocity_true, cm/s along LPS)"},
        {"static",
         "truth/static.vti (tissue_class 0 air / 1 static / 2 blood, lumen_mask, "
         "background_velocity cm/s along LPS)"}}}};
  writeTextFileAtomically(staged.path() / "phantom.json", description.dump(2) + "\n");
  staged.commit();
  std::cout << "wrote " << files << " DICOM files (" << dicom::styleName(style) << " style, "
            << shape << " phantom, " << params.geometry.size[0] << "x" << params.geometry.size[1]
            << "x" << params.geometry.size[2] << " voxels, " << params.frames << " frames) to "
            << (out / "dicom").string() << "\nground truth in " << (out / "truth").string() << "\n";
  return 0;
}

}  // namespace flowlens::cli
