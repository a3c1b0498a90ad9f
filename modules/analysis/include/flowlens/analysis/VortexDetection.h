#pragma once
// Velocity gradients, vortex criteria, levels, regions and tracks over all frames.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "flowlens/analysis/Criterion.h"
#include "flowlens/analysis/FlowFilter.h"
#include "flowlens/analysis/MaskedField.h"
#include "flowlens/analysis/VelocityGradient.h"
#include "flowlens/analysis/VortexRegions.h"
#include "flowlens/core/Polylines.h"
#include "flowlens/core/Progress.h"
#include "flowlens/core/TriangleMesh.h"

namespace flowlens::analysis {

// Gaussian derivatives by default: at clinical SNR central differences leave lambda2 speckled.
// Sigma 1.25 voxels (issue 12's round 6; was 1): at SNR 10 sigma 1 leaves lambda2's noise past
// the extent level in a fifth of a weak, wall-hugging vortex (the torus' bend); a wider kernel
// widens small cores (docs/methods/vortex-regions.md, section 5).
inline constexpr GradientOptions kVortexDerivatives = {DerivativeMethod::GaussianDerivative, 1.25};

struct VortexParameters {
  // lambda2 vortex: lambda2 < level, 1/s^2, absolute when set. Otherwise each criterion's level
  // is the one that velocity noise alone passes at `falseAlarmRate` per voxel
  // (analysis/CriterionNoise.h): the noise measured in the air or tissue, through the filter and
  // the derivative (docs/methods/vortex-regions.md).
  std::optional<double> lambda2Level1PerS2;
  double falseAlarmRate = 1e-3;
  // ... raised, where that is higher, to fractions of the strongest extreme of the region's own
  // track over the cycle (the regions at the noise level linked by overlap from frame to frame),
  // on lambda2's scale (residual vorticity: their square roots): a region must reach
  // `seedFraction` of it somewhere and extends down to `extentFraction` of it (hysteresis).
  // Per track, so that a weak vortex is not dropped because a stronger one exists elsewhere or
  // at another time, while a vortex forming or fading is still judged against its own peak
  // (above the phantoms' truth rule of 0.2: noise inflates measured maxima, and a vortex in the
  // frame where it forms or fades reaches just under 0.2 of its extreme;
  // docs/methods/vortex-regions.md, section 5). 0 and 0: the noise level alone.
  double seedFraction = 0.3;
  double extentFraction = 0.1;
  // ... and a track whose strongest extreme stays below this fraction of the cycle's strongest
  // is not a vortex: on noiseless data numerical shear, at SNR 20 noise, makes such tracks of
  // 0.000-0.008 (held-out-6), while the independent studies' weak swirl reaches 0.14.
  double weakestTrackFraction = 0.05;
  bool residualVorticity = true;  // compute the 3D residual vorticity field (fast method)
  // Residual vorticity of the gradient averaged over each frame and its two neighbours (weights
  // 1/4, 1/2, 1/4, the cycle periodic; 0.61 of a frame's noise) when the two neighbours' trigger
  // times lie within this window (ms) of each other, in every frame: a longer average would blur
  // a vortex's timing and strength (a cycle-long sine at 6 frames loses a quarter of its peak).
  // Studies of fewer, wider-spaced frames are computed per frame; 0: always per frame.
  double residualVorticityTimeWindowMs = 130.0;
  bool coreLines = false;  // vortex core lines (parallel vectors), per frame
  // Residual vorticity regions: RV > level, 1/s (absolute when set, else from the noise).
  std::optional<double> residualVorticityLevel1PerS;
  // Connected regions of fewer voxels than this are dropped as noise. In voxels, since noise's
  // blobs are as large as the derivative kernel, which is set in voxels: 26 voxels is what round
  // 6's 0.2 ml (0.1 ml times 1.25^3 for the derivative's sigma) came to on the phantoms' oblique
  // 2 mm grids, whose slice spacing imports a hair under 2 mm (0.2 ml over 7.9999999998 mm^3
  // rounds up to 26; 25 on the axial grid), and a vortex in a small vessel at 1.2-1.5 mm voxels
  // is not dropped by a volume of millilitres.
  int minRegionVoxels = 26;
};

// One frame's vortex surface: the isosurface at the level around the frame's kept regions (LPS
// mm), and the track of each point (0 where none is near).
struct VortexSurface {
  TriangleMesh mesh;
  std::vector<float> trackPerPoint;
};

// The levels that made a vortex region: its voxels pass `extent`, its extreme `seed`.
struct RegionLevels {
  double extent = 0.0;
  double seed = 0.0;
};

struct CriterionResult {
  Criterion criterion = kPrimaryCriterion;
  std::string name() const { return criterionName(criterion); }
  std::string unit() const { return criterionUnit(criterion); }
  VortexSide side() const { return criterionSide(criterion); }
  MaskedField field;  // per frame, 0 outside the vessel
  // The level velocity noise alone passes at the false-alarm rate; `level` is it unless an
  // absolute level was given.
  double noiseLevel = 0.0;
  double strongest = 0.0;  // the strongest region's extreme at the noise level (0: none)
  // The regions at the noise (or absolute) level that the tracks were formed from pass `level`
  // and `seedLevel`; with "fractions of its track's strongest" each kept region has its own
  // (regionLevels).
  double level = 0.0;
  double seedLevel = 0.0;
  std::string levelRule;        // "noise", "fractions of its track's strongest" or "absolute"
  std::string confirmedBy;      // what else a region must pass ("" = nothing)
  std::string gradient;         // the gradient the criterion is computed on
  int borderLayersLeftOut = 0;  // grid border layers where its regions are not looked for
  std::vector<analysis::FrameVortexRegions> regions;    // per frame
  std::vector<std::vector<RegionLevels>> regionLevels;  // per frame and region (label - 1)
  std::vector<analysis::VortexTrack> tracks;
  std::vector<VortexSurface> surfaces;  // per frame
  nlohmann::json summary() const;       // its part of metrics.json
};

struct VortexDetection {
  // lambda2, then residual vorticity when asked.
  std::vector<CriterionResult> criteria;
  // The result of that criterion; nullptr when it was not computed.
  const CriterionResult* find(Criterion criterion) const;
  const CriterionResult* primary() const { return find(kPrimaryCriterion); }
  std::vector<PolylineSet> coreLines;  // per frame, when asked (else empty)
  // For the user to compare with: Q (1/s^2) and |vorticity| (1/s) per frame, 0 outside the
  // vessel.
  MaskedField q, vorticityMagnitude;
};

// lambda2 always, residual vorticity and core lines when asked, on the filtered velocity inside
// the vessel; `rrIntervalMs` closes the cycle for residual vorticity's time window.
VortexDetection detectVortices(const FlowSeries& filtered, const std::vector<std::uint8_t>& vessel,
                               const VelocityNoise& noise, const VortexParameters& parameters,
                               const GradientOptions& derivatives, double rrIntervalMs,
                               const Progress& progress);

// The longest time from a frame's previous to its next frame's trigger (ms), the cycle closed
// by the RR interval: what a three-frame average spans (infinite when the RR interval is not
// longer than the triggers' range).
double threeFrameSpanMs(const std::vector<double>& triggerTimesMs, double rrIntervalMs);

}  // namespace flowlens::analysis
