// How well `process` with its defaults finds the true vortices (issue 12): for each phantom case
// it runs `flowlens-cli phantom` and `flowlens-cli process`, reads each frame's vortex regions
// (analysis/frame_NNN.vti, `<criterion>_vortex`), and scores them against the phantom's true
// vortex (phantom/VortexTruth.h: lambda2 of the analytic gradient below 0.2 of the cycle's most
// negative value, in the lumen). Prints voxel recall and precision (one-voxel tolerance) over
// the cycle, false regions per frame, and false regions in the frames where the truth has none.
// Usage: vortex_detection_score CLI [WORKDIR [PROCESS-OPTIONS...]]  (e.g. --filter none)

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "flowlens/io/PvdFile.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/phantom/Phantoms.h"
#include "flowlens/phantom/VortexTruth.h"

namespace fs = std::filesystem;
using namespace flowlens;

namespace {

constexpr double kTruthFraction = 0.2;

struct Case {
  const char* shape;
  double snr;
};

int run(const std::string& command) {
  std::cout << std::flush;
  return std::system((command + " > /dev/null 2>&1").c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: vortex_detection_score CLI [WORKDIR [PROCESS-OPTIONS...]]\n";
    return 2;
  }
  const std::string cli = argv[1];
  const fs::path work =
      argc > 2 ? fs::path(argv[2]) : fs::temp_directory_path() / "flowlens-vortex-score";
  std::string setting;  // process options beyond the defaults
  for (int a = 3; a < argc; ++a) setting += std::string(" ") + argv[a];
  // Only a folder this benchmark made (its marker file) or a new or empty one is used: it
  // deletes what it wrote there before, never anything else.
  const fs::path marker = work / ".vortex_detection_score";
  if (fs::exists(work) && !fs::is_empty(work) && !fs::exists(marker)) {
    std::cerr << "vortex_detection_score: " << work << " holds files it did not write; give a new "
              << "or empty folder\n";
    return 2;
  }
  fs::create_directories(work);
  std::ofstream(marker) << "written by bench/vortex_detection_score\n";
  const Case cases[] = {{"aneurysm", 10.0},      {"aneurysm", 20.0},
                        {"aneurysm", 0.0},       {"aneurysm-transient", 10.0},
                        {"tube-swirl", 10.0},    {"tube-swirl", 20.0},
                        {"aorta", 10.0},         {"aorta", 20.0},
                        {"tube-womersley", 20.0}};
  std::printf(
      "64x80x24 voxels of 2 mm, 16 frames, VENC 150, peak 100 cm/s; truth lambda2 < %.1f of "
      "the cycle's extreme; process defaults%s%s\n",
      kTruthFraction, setting.empty() ? "" : " with", setting.c_str());
  std::printf("%-20s %5s %-20s %9s %8s %10s %14s %22s\n", "phantom", "SNR", "criterion",
              "in vessel", "recall", "precision", "false/frame", "false in vortex-free");
  for (const auto& c : cases) {
    const fs::path dir = work / (std::string(c.shape) + "_snr" + std::to_string(int(c.snr)));
    fs::remove_all(dir);  // this case's earlier run
    const std::string phantomArgs = " --shape " + std::string(c.shape) +
                                    " --size 64x80x24 --spacing 2x2x2 --frames 16 --venc 150"
                                    " --peak-velocity 100 --snr " +
                                    std::to_string(c.snr) + " --eddy-order 1 --quiet";
    if (run(cli + " phantom --out " + (dir / "case").string() + phantomArgs) != 0 ||
        run(cli + " process " + (dir / "case" / "dicom").string() + " --out " +
            (dir / "out").string() + " --no-cache --eddy-order 1 --quiet" + setting) != 0) {
      std::printf("%-20s %5.0f  (phantom or process failed)\n", c.shape, c.snr);
      continue;
    }
    nlohmann::json description;
    std::ifstream(dir / "case" / "phantom.json") >> description;
    auto flow = phantom::makePhantom(c.shape, description["peak_speed_cm_per_s"].get<double>());
    const auto centre = description["centre_lps_mm"];
    flow->setCentre(
        Eigen::Vector3d(centre[0].get<double>(), centre[1].get<double>(), centre[2].get<double>()));
    const auto entries = io::readPvd(dir / "out" / "analysis.pvd");
    std::vector<io::VtiContents> frames;
    for (const auto& e : entries) frames.push_back(io::readVti(dir / "out" / e.relativeFile));
    const auto& g = frames.front().geometry;
    const auto truth = phantom::trueVortexMasks(*flow, g, frames.size(), kTruthFraction);
    // The truth beside the outputs, for a closer look (true_vortex_frame_NN, 1 = vortex).
    std::vector<io::VolumeArray> truthArrays;
    for (std::size_t f = 0; f < truth.size(); ++f)
      truthArrays.push_back({"true_vortex_frame_" + std::to_string(f), {}, truth[f]});
    io::writeVti(dir / "true_vortex.vti", g, truthArrays);
    // How much of the true vortex the segmentation leaves to the analysis at all.
    const auto segmentation = io::readVti(dir / "out" / "segmentation.vti");
    const auto& vessel = segmentation.array("vessel_mask")[0];
    std::size_t trueVoxels = 0, trueInVessel = 0;
    for (const auto& frame : truth)
      for (std::size_t v = 0; v < frame.size(); ++v) {
        trueVoxels += frame[v];
        trueInVessel += frame[v] && vessel[v] > 0.5f;
      }
    for (const std::string criterion : {"lambda2", "residual_vorticity"}) {
      phantom::VortexDetectionScore total;
      std::size_t falseRegions = 0, falseInFree = 0, freeFrames = 0;
      for (std::size_t f = 0; f < frames.size(); ++f) {
        const auto& values = frames[f].array(criterion + "_vortex")[0];
        std::vector<std::uint8_t> detected(values.size());
        for (std::size_t v = 0; v < values.size(); ++v) detected[v] = values[v] > 0.5f;
        const auto s = phantom::scoreVortexDetection(g, truth[f], detected);
        total.trueVoxels += s.trueVoxels;
        total.detectedVoxels += s.detectedVoxels;
        total.recalled += s.recalled;
        total.confirmed += s.confirmed;
        falseRegions += s.falseRegions;
        if (s.trueVoxels == 0) {
          ++freeFrames;
          falseInFree += s.falseRegions;
        }
      }
      std::printf("%-20s %5.0f %-20s %9.3f %8.3f %10.3f %14.2f %12zu in %2zu frames\n", c.shape,
                  c.snr, criterion.c_str(),
                  trueVoxels ? static_cast<double>(trueInVessel) / static_cast<double>(trueVoxels)
                             : 1.0,
                  total.recall(), total.precision(),
                  static_cast<double>(falseRegions) / static_cast<double>(frames.size()),
                  falseInFree, freeFrames);
    }
  }
  return 0;
}
