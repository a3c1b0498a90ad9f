#pragma once
// Every parameter of a `process` run, with its default, and its JSON form (parameters.json). The
// JSON is written next to the results, and a run can be repeated from it (--params). Keys,
// units, ranges and help are in the parameter schema (ParameterSchema.h), which the JSON form
// and the command line are made from.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flowlens/analysis/FlowConsistency.h"
#include "flowlens/analysis/FlowFilter.h"
#include "flowlens/analysis/ParticleTraces.h"
#include "flowlens/analysis/VelocityGradient.h"
#include "flowlens/analysis/VortexDetection.h"
#include "flowlens/analysis/WallShearStress.h"
#include "flowlens/dicom/FlowImporter.h"
#include "flowlens/preprocess/CorrectionPipeline.h"
#include "flowlens/segment/VesselSegmentation.h"
#include "flowlens/segment/VesselSurface.h"

namespace flowlens::pipeline {

struct MeasurementPlaneParameters {
  std::string name;  // defaultPlaneName(index) unless the user names it
  Eigen::Vector3d centreLpsMm = Eigen::Vector3d::Zero();
  Eigen::Vector3d normalLps = Eigen::Vector3d::UnitZ();
  double radiusMm = 20.0;
  // The lumen's outline on the plane, in its in-plane coordinates (analysis::planeAxes, mm from
  // the centre): the lumen the flow is measured over. Empty: the vessel segmentation. The axes
  // follow the normal: a normal turned round reverses u (the contour's first coordinate).
  std::vector<Eigen::Vector2d> lumenContourMm;
};

// "plane1", "plane2", ...: the name of the plane at `index` (from 0) that has none.
std::string defaultPlaneName(std::size_t index);

struct QuantificationParameters {
  // RR interval for stroke volumes; unset = last trigger time plus one mean frame step.
  std::optional<double> rrIntervalMs;
  std::vector<MeasurementPlaneParameters> planes;
  // Pathlines released from each plane (written as pathlines.vtp; docs/methods/particle-traces.md).
  analysis::PlanePathlineParameters pathlines;
  // Pathlines released from the whole vessel at one time (pathlines_lumen.vtp), traced like the
  // planes' (pathlines.tracing): seeds lumenSeedSpacingMm apart (0: none), released at
  // lumenReleaseMs (unset: the trigger time of the frame of the vessel's highest mean speed).
  double lumenSeedSpacingMm = 0.0;
  std::optional<double> lumenReleaseMs;
  // Internal consistency of the planes' flows (none given: the first plane against the others).
  std::vector<analysis::ConsistencyCheck> consistencyChecks;
  double consistencyWarningFraction = analysis::kConsistencyWarningFraction;
  // What the wall shear stress and the relative pressure take blood to be.
  analysis::BloodProperties blood;
  // The vessel wall's shear stress (wall_shear_stress.pvd; docs/methods/wall-shear-stress.md),
  // summarised over the whole wall and over the wall within wallShearBandMm of each plane.
  analysis::WallShearParameters wallShear;
  double wallShearBandMm = 10.0;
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
  analysis::FilterParameters filter;
  analysis::GradientOptions derivatives = analysis::kVortexDerivatives;
  analysis::VortexParameters vortices;
  QuantificationParameters quantification;
  LastStage lastStage = LastStage::All;

  static preprocess::CorrectionOptions defaultCorrection() {
    preprocess::CorrectionOptions c;
    c.eddy = preprocess::EddyOptions{};
    return c;
  }
};

// What a case's wall shear stress depends on beside its results.
using WallShearInputs = std::pair<analysis::WallShearParameters, analysis::BloodProperties>;
inline WallShearInputs wallShearInputs(const CaseParameters& p) {
  return {p.quantification.wallShear, p.quantification.blood};
}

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

std::string lastStageName(LastStage stage);
LastStage parseLastStage(const std::string& name);                  // throws InputError
analysis::FilterMethod parseFilterMethod(const std::string& name);  // throws InputError

}  // namespace flowlens::pipeline
