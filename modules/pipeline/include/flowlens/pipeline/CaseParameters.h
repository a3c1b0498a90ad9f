#pragma once
// Every parameter of a `process` run, with its default, and its JSON form (parameters.json). The
// JSON is written next to the results, and a run can be repeated from it (--params). Keys,
// units, ranges and help are in the parameter schema (ParameterSchema.h), which the JSON form
// and the command line are made from.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "flowlens/analysis/VelocityGradient.h"
#include "flowlens/dicom/FlowImporter.h"
#include "flowlens/preprocess/CorrectionPipeline.h"
#include "flowlens/segment/VesselSegmentation.h"
#include "flowlens/segment/VesselSurface.h"

namespace flowlens::pipeline {

enum class FilterMethod { Pod, Gaussian, None };
enum class PodModeRule { Noise, Energy, Count };

struct FilterParameters {
  // None by default: on phantoms with transient vortices POD's temporal mean carries a vortex
  // into frames that have none (issue 12; docs/methods/vortex-regions.md has the scores).
  FilterMethod method = FilterMethod::None;
  bool podInVesselOnly = true;  // decompose the vessel mask's voxels (else the whole grid)
  // Noise: Gavish-Donoho threshold for the velocity noise estimated from the magnitude (falls
  // back to Energy when the field of view has no air to measure it); Energy: fewest modes
  // reaching energyFraction; Count: podModeCount modes.
  PodModeRule podModes = PodModeRule::Noise;
  double podEnergyFraction = 0.9;
  int podModeCount = 3;
  // Gaussian: sigma in voxels; unset = matched to the change(t) a POD with the settings above
  // would make (thesis 4.3).
  std::optional<double> gaussianSigmaVoxels;
};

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

struct MeasurementPlaneParameters {
  std::string name;
  Eigen::Vector3d centreLpsMm = Eigen::Vector3d::Zero();
  Eigen::Vector3d normalLps = Eigen::Vector3d::UnitZ();
  double radiusMm = 20.0;
};

struct QuantificationParameters {
  // RR interval for stroke volumes; unset = last trigger time plus one mean frame step.
  std::optional<double> rrIntervalMs;
  std::vector<MeasurementPlaneParameters> planes;
};

enum class LastStage { Correction, Segmentation, All };

struct CaseParameters {
  dicom::ImportOptions import;
  // Refuse the case (exit 1) when the encoding-direction check finds another mapping clearly
  // better (QA use); otherwise it is a warning.
  bool strictEncodingCheck = false;
  preprocess::CorrectionOptions correction = defaultCorrection();
  segment::SegmentationOptions segmentation;
  segment::SurfaceOptions surface;
  FilterParameters filter;
  // Gaussian derivatives by default: at clinical SNR central differences leave lambda2 speckled.
  // Sigma 1.25 voxels (issue 12's round 6; was 1): at SNR 10 sigma 1 leaves lambda2's noise past
  // the extent level in a fifth of a weak, wall-hugging vortex (the torus' bend); a wider kernel
  // widens small cores (docs/methods/vortex-regions.md, section 5).
  analysis::GradientOptions derivatives = {analysis::DerivativeMethod::GaussianDerivative, 1.25};
  VortexParameters vortices;
  QuantificationParameters quantification;
  LastStage lastStage = LastStage::All;

  static preprocess::CorrectionOptions defaultCorrection() {
    preprocess::CorrectionOptions c;
    c.eddy = preprocess::EddyOptions{};
    return c;
  }
};

// The JSON form, with every value spelled out (units in the key names).
nlohmann::json toJson(const CaseParameters& parameters);
// Parameters from JSON: keys not given keep their defaults; an unknown key, a wrong type or an
// out-of-range value throws InputError naming the key (`source` names the file).
CaseParameters parametersFromJson(const nlohmann::json& json, const std::string& source);
// A parameter file's JSON object (not yet checked: parametersFromJson does that); InputError
// when it is not a regular file, not JSON or not an object.
nlohmann::json readParameterFile(const std::string& file);
// One measurement plane's JSON form (an item of quantification.planes), and back: errors start
// with the item's path ("[0].normal_lps: ...").
nlohmann::json toJson(const MeasurementPlaneParameters& plane);
MeasurementPlaneParameters planeFromJson(const nlohmann::json& json, std::size_t index);
// The same JSON of one section, for cache keys.
nlohmann::json sectionJson(const CaseParameters& parameters, const std::string& section);

std::string filterMethodName(FilterMethod method);
std::string lastStageName(LastStage stage);
LastStage parseLastStage(const std::string& name);        // throws InputError
FilterMethod parseFilterMethod(const std::string& name);  // throws InputError

}  // namespace flowlens::pipeline
