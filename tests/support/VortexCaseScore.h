#pragma once
// Issue 12's score of a whole case: a phantom written by `flowlens-cli phantom`, processed by
// `flowlens-cli process`, its vortex regions (analysis/frame_NNN.vti, `<criterion>_vortex`)
// scored against the phantom's analytic truth (phantom/VortexTruth.h). Shared by the benchmark
// bench/vortex_detection_score and the tests that assert the goals on a CI-sized subset.

#include <filesystem>
#include <map>
#include <string>

#include "flowlens/phantom/VortexTruth.h"

namespace flowlens::test {

// The score grid: 64 x 80 x 24 voxels of 2 mm (or `spacingMm`), 16 frames, VENC 150, peak
// 100 cm/s, order-1 eddy currents, air around the body.
struct VortexCase {
  std::string shape;
  double snr = 10.0;              // 0: noiseless
  std::string tiltDeg = "0,0,0";  // the grid's rotation about L, P, S (oblique slabs)
  int seed = 1;                   // the phantom's noise and background
  double spacingMm = 2.0;         // isotropic voxel size
};
// A case's folder name, e.g. "tube-swirl_snr10_tilt20,0,10" (and "_seed2" for another seed).
std::string vortexCaseName(const VortexCase& c);

// Writes the phantom (dir/case) and processes it (dir/out) with the defaults and `options`.
// Returns the failing command's exit status (0: both ran) and its output in `log`.
int runVortexCase(const std::string& cli, const VortexCase& c, const std::filesystem::path& dir,
                  const std::string& options, std::string* log = nullptr);

struct CriterionScore {
  phantom::VortexDetectionScore total;  // summed over the frames
  std::size_t frames = 0, falseRegions = 0;
  std::size_t freeFrames = 0, falseRegionsInFreeFrames = 0;  // frames with no true vortex
  // Per vortex and frame whose core holds at least kEventVoxels voxels: an event, found when a
  // detected voxel lies within one voxel (26-neighbourhood) of the core.
  std::size_t events = 0, eventsFound = 0;
  double falseRegionsPerFrame() const {
    return frames ? static_cast<double>(falseRegions) / static_cast<double>(frames) : 0.0;
  }
};

constexpr std::size_t kEventVoxels = 5;

struct CaseScore {
  double trueInVesselFraction = 1.0;  // of the true vortex voxels, those in the vessel mask
  std::map<std::string, CriterionScore> criteria;  // "lambda2", "residual_vorticity"
};

// Scores a case run by runVortexCase; the truth's level is `truthFraction` of the cycle's most
// negative true lambda2 (of each vortex's own, for a phantom whose truth is per vortex:
// phantom::trueVortexMasksPerVortex). Writes the truth as dir/true_vortex.vti (true_vortex_frame_N)
// for a closer look.
CaseScore scoreVortexCase(const std::filesystem::path& dir, double truthFraction = 0.2);

}  // namespace flowlens::test
