// How well `process` finds the true vortices (issue 12): for each phantom case it runs
// `flowlens-cli phantom` and `flowlens-cli process` (defaults plus any options given) and scores
// each frame's vortex regions against the phantom's analytic truth (tests/support/
// VortexCaseScore.h): voxel recall, precision (one-voxel tolerance), false regions per frame,
// and false regions in the frames where the truth has none. The defaults were chosen on the
// "tuning" cases only; "held-out" is every other case of the grid (docs/methods/vortex-regions.md).
// Usage: vortex_detection_score CLI WORKDIR [tuning|held-out|all] [PROCESS-OPTIONS...]

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "VortexCaseScore.h"

namespace fs = std::filesystem;
using flowlens::test::VortexCase;

namespace {

constexpr const char* kOblique = "20,0,10";

std::vector<VortexCase> tuningCases() {
  return {{"aneurysm", 10.0},      {"aneurysm", 20.0},
          {"aneurysm", 0.0},       {"aneurysm-transient", 10.0},
          {"tube-swirl", 10.0},    {"tube-swirl", 20.0},
          {"aorta", 10.0},         {"aorta", 20.0},
          {"tube-womersley", 20.0}};
}

std::vector<VortexCase> heldOutCases() {
  const auto tuning = tuningCases();
  std::vector<VortexCase> out;
  for (const char* shape : {"aneurysm", "aneurysm-transient", "tube-swirl", "tube-swirl-pair",
                            "aorta", "torus", "tube-womersley", "stenosis"})
    for (const double snr : {10.0, 20.0, 5.0, 30.0, 0.0})
      for (const char* tilt : {"0,0,0", kOblique}) {
        const VortexCase c{shape, snr, tilt};
        if (std::none_of(tuning.begin(), tuning.end(), [&](const VortexCase& t) {
              return t.shape == c.shape && t.snr == c.snr && t.tiltDeg == c.tiltDeg;
            }))
          out.push_back(c);
      }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: vortex_detection_score CLI WORKDIR [tuning|held-out|all] "
                 "[PROCESS-OPTIONS...]\n";
    return 2;
  }
  const std::string cli = argv[1];
  const fs::path work = argv[2];
  const std::string set = argc > 3 ? argv[3] : "tuning";
  if (set != "tuning" && set != "held-out" && set != "all") {
    std::cerr << "vortex_detection_score: the set is tuning, held-out or all, not " << set << "\n";
    return 2;
  }
  std::string options;  // process options beyond the defaults
  for (int a = 4; a < argc; ++a) options += std::string(" ") + argv[a];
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
  std::vector<VortexCase> cases;
  if (set != "held-out") cases = tuningCases();
  if (set != "tuning") {
    const auto more = heldOutCases();
    cases.insert(cases.end(), more.begin(), more.end());
  }
  std::printf(
      "%s cases: 64x80x24 voxels of 2 mm, 16 frames, VENC 150, peak 100 cm/s; oblique = tilt "
      "%s deg; truth lambda2 < 0.2 of the cycle's extreme; process defaults%s%s\n",
      set.c_str(), kOblique, options.empty() ? "" : " with", options.c_str());
  std::printf("%-20s %5s %-8s %-19s %9s %7s %9s %11s %21s\n", "phantom", "SNR", "grid", "criterion",
              "in vessel", "recall", "precision", "false/frame", "false in vortex-free");
  for (const auto& c : cases) {
    const fs::path dir = work / flowlens::test::vortexCaseName(c);
    fs::remove_all(dir);  // this case's earlier run
    const char* grid = c.tiltDeg == "0,0,0" ? "axial" : "oblique";
    std::string log;
    if (flowlens::test::runVortexCase(cli, c, dir, options, &log) != 0) {
      std::replace(log.begin(), log.end(), '\n', ' ');
      std::printf("%-20s %5.0f %-8s (phantom or process failed: %s)\n", c.shape.c_str(), c.snr,
                  grid, log.substr(0, 200).c_str());
      continue;
    }
    const auto score = flowlens::test::scoreVortexCase(dir);
    for (const auto& [criterion, s] : score.criteria)
      std::printf("%-20s %5.0f %-8s %-19s %9.3f %7.3f %9.3f %11.2f %11zu in %2zu frames\n",
                  c.shape.c_str(), c.snr, grid, criterion.c_str(), score.trueInVesselFraction,
                  s.total.recall(), s.total.precision(), s.falseRegionsPerFrame(),
                  s.falseRegionsInFreeFrames, s.freeFrames);
    std::fflush(stdout);
  }
  return 0;
}
