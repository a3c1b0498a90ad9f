// How well `process` finds the true vortices (issue 12): for each phantom case it runs
// `flowlens-cli phantom` and `flowlens-cli process` (defaults plus any options given) and scores
// each frame's vortex regions against the phantom's analytic truth (tests/support/
// VortexCaseScore.h): voxel recall, precision (one-voxel tolerance), false regions per frame,
// and false regions in the frames where the truth has none. Two rounds chose the defaults
// (docs/methods/vortex-regions.md, section 5): the first on the "tuning" cases, reported on
// "held-out", every other case of the grid; the second on "all" of those, reported on
// "held-out-2" (another noise seed and obliquity, never run before its defaults were fixed); the
// third on all of those, reported on "held-out-3" (a third seed and obliquity); the fourth (the
// segmentation's growth along flow that follows the vessel) on all of those, reported on
// "held-out-4"; the fifth (the seed fraction 0.3) on all of those, reported on "held-out-5"; the
// sixth (the derivative's sigma 1.25 voxels and the regions' minimum volume 0.2 ml) on all of
// those, reported on "held-out-6"; the seventh (issue 33: levels per vortex track, regions in
// voxels, residual vorticity's window in ms) on held-out-6 and the independent strong/weak and
// small-vessel studies, reported on "held-out-7".
// Usage: vortex_detection_score CLI WORKDIR [SET|PHANTOM|SET:PHANTOM] [PROCESS-OPTIONS...]
//        SET: tuning (default), held-out, all, held-out-2 ... held-out-7, per-vortex (issue 33's
//        phantoms whose truth is per vortex; the last column counts events found);
//        PHANTOM: one of the score's phantoms, its cases in SET ("all" when no set is named).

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
constexpr const char* kShapes[] = {
    "aneurysm", "aneurysm-transient", "tube-swirl", "tube-swirl-pair", "aorta",
    "torus",    "tube-womersley",     "stenosis"};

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
  for (const char* shape : kShapes)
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

// A later round's held-out cases: the goals' SNRs on the axial grid and a new obliquity, and the
// noiseless copy on the latter, all with a new noise seed. Round 2: tilt -15,25,5, seed 2;
// round 3: tilt 10,-20,25, seed 3; round 4: tilt 25,-10,-20, seed 4; round 5: tilt -20,-15,15,
// seed 5; round 6: tilt 15,20,-25, seed 6; round 7 (issue 33): tilt -25,10,20, seed 7.
// Issue 33's phantoms whose truth is per vortex (a weak swirl after a strong one; a 7 mm tube at
// 1.4 mm voxels): the goals' SNRs and noiseless, axial and oblique.
std::vector<VortexCase> perVortexCases() {
  std::vector<VortexCase> out;
  for (const auto& [shape, spacing] :
       {std::pair<const char*, double>{"tube-swirl-weak", 2.0}, {"tube-swirl-small", 1.4}})
    for (const double snr : {10.0, 20.0, 0.0})
      for (const char* tilt : {"0,0,0", kOblique}) out.push_back({shape, snr, tilt, 1, spacing});
  return out;
}

std::vector<VortexCase> laterHeldOutCases(const char* tilt, int seed) {
  std::vector<VortexCase> out;
  for (const char* shape : kShapes) {
    for (const double snr : {10.0, 20.0})
      for (const char* t : {"0,0,0", tilt}) out.push_back({shape, snr, t, seed});
    out.push_back({shape, 0.0, tilt, seed});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: vortex_detection_score CLI WORKDIR "
                 "[SET|PHANTOM|SET:PHANTOM] "
                 "[PROCESS-OPTIONS...]\n";
    return 2;
  }
  const std::string cli = argv[1];
  const fs::path work = argv[2];
  const std::string choice = argc > 3 ? argv[3] : "tuning";
  const auto isPhantom = [](const std::string& name) {
    return std::find(std::begin(kShapes), std::end(kShapes), name) != std::end(kShapes);
  };
  const auto colon = choice.find(':');
  const std::string phantom = colon != std::string::npos ? choice.substr(colon + 1)
                              : isPhantom(choice)        ? choice
                                                         : "";
  const std::string set = colon != std::string::npos ? choice.substr(0, colon)
                          : phantom.empty()          ? choice
                                                     : "all";
  const bool onePhantom = !phantom.empty();
  const bool later = set == "held-out-2" || set == "held-out-3" || set == "held-out-4" ||
                     set == "held-out-5" || set == "held-out-6" || set == "held-out-7" ||
                     set == "per-vortex";
  if ((set != "tuning" && set != "held-out" && set != "all" && !later) ||
      (onePhantom && !isPhantom(phantom))) {
    std::cerr << "vortex_detection_score: the set is tuning, held-out, all, held-out-2, "
                 "held-out-3, held-out-4, held-out-5, held-out-6, held-out-7 or per-vortex, "
                 "optionally with :PHANTOM, "
                 "or a "
                 "phantom's "
                 "name, not "
              << choice << "\n";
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
  if (set == "held-out-2") cases = laterHeldOutCases("-15,25,5", 2);
  if (set == "held-out-3") cases = laterHeldOutCases("10,-20,25", 3);
  if (set == "held-out-4") cases = laterHeldOutCases("25,-10,-20", 4);
  if (set == "held-out-5") cases = laterHeldOutCases("-20,-15,15", 5);
  if (set == "held-out-6") cases = laterHeldOutCases("15,20,-25", 6);
  if (set == "held-out-7") cases = laterHeldOutCases("-25,10,20", 7);
  if (set == "per-vortex") cases = perVortexCases();
  if (set != "held-out" && !later) cases = tuningCases();
  if (set != "tuning" && !later) {
    const auto more = heldOutCases();
    cases.insert(cases.end(), more.begin(), more.end());
  }
  if (onePhantom)
    cases.erase(std::remove_if(cases.begin(), cases.end(),
                               [&](const VortexCase& c) { return c.shape != phantom; }),
                cases.end());
  std::printf(
      "%s cases: 64x80x24 voxels of 2 mm, 16 frames, VENC 150, peak 100 cm/s; grid axial or its "
      "tilt about L,P,S in deg; noise seed 1 (held-out-2: 2, held-out-3: 3, held-out-4: 4, "
      "held-out-5: 5, held-out-6: 6, held-out-7: 7); truth "
      "lambda2 < 0.2 "
      "of the cycle's "
      "extreme; process defaults%s%s\n",
      choice.c_str(), options.empty() ? "" : " with", options.c_str());
  std::printf("%-20s %5s %-9s %-19s %9s %7s %9s %11s %21s %7s\n", "phantom", "SNR", "grid",
              "criterion", "in vessel", "recall", "precision", "false/frame",
              "false in vortex-free", "events");
  for (const auto& c : cases) {
    const fs::path dir = work / flowlens::test::vortexCaseName(c);
    fs::remove_all(dir);  // this case's earlier run
    const std::string grid = c.tiltDeg == "0,0,0" ? "axial" : c.tiltDeg;
    std::string log;
    if (flowlens::test::runVortexCase(cli, c, dir, options, &log) != 0) {
      std::replace(log.begin(), log.end(), '\n', ' ');
      std::printf("%-20s %5.0f %-9s (phantom or process failed: %s)\n", c.shape.c_str(), c.snr,
                  grid.c_str(), log.substr(0, 200).c_str());
      continue;
    }
    const auto score = flowlens::test::scoreVortexCase(dir);
    for (const auto& [criterion, s] : score.criteria)
      std::printf("%-20s %5.0f %-9s %-19s %9.3f %7.3f %9.3f %11.2f %11zu in %2zu frames %3zu/%zu\n",
                  c.shape.c_str(), c.snr, grid.c_str(), criterion.c_str(),
                  score.trueInVesselFraction, s.total.recall(), s.total.precision(),
                  s.falseRegionsPerFrame(), s.falseRegionsInFreeFrames, s.freeFrames, s.eventsFound,
                  s.events);
    std::fflush(stdout);
  }
  return 0;
}
