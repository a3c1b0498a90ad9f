#include "flowlens/pipeline/CaseParameters.h"

#include <cmath>
#include <limits>
#include <set>
#include <type_traits>

#include "flowlens/core/Error.h"
#include "flowlens/preprocess/PhaseUnwrapping.h"

namespace flowlens::pipeline {
namespace {

using nlohmann::json;

// Name tables for the enumerations, in one place for both directions.
template <typename E>
using Names = std::vector<std::pair<E, const char*>>;

const Names<segment::PcmraVariant> kPcmraNames = {
    {segment::PcmraVariant::MagnitudeWeighted, "eq5"},
    {segment::PcmraVariant::PseudoComplexDifference, "pseudo-complex-difference"}};
const Names<segment::ThresholdMethod> kThresholdNames = {
    {segment::ThresholdMethod::AboveNoise, "above-noise"},
    {segment::ThresholdMethod::Otsu, "otsu"},
    {segment::ThresholdMethod::FractionOfMax, "fraction-of-max"},
    {segment::ThresholdMethod::Percentile, "percentile"}};
const Names<FilterMethod> kFilterNames = {
    {FilterMethod::Pod, "pod"}, {FilterMethod::Gaussian, "gaussian"}, {FilterMethod::None, "none"}};
const Names<PodModeRule> kModeRuleNames = {
    {PodModeRule::Noise, "noise"}, {PodModeRule::Energy, "energy"}, {PodModeRule::Count, "count"}};
const Names<analysis::DerivativeMethod> kDerivativeNames = {
    {analysis::DerivativeMethod::CentralDifference, "central-difference"},
    {analysis::DerivativeMethod::GaussianDerivative, "gaussian-derivative"}};
const Names<LastStage> kStageNames = {{LastStage::Correction, "correction"},
                                      {LastStage::Segmentation, "segmentation"},
                                      {LastStage::All, "all"}};

template <typename E>
std::string nameOf(const Names<E>& names, E value) {
  for (const auto& [e, n] : names)
    if (e == value) return n;
  return "?";
}

template <typename E>
E parseName(const Names<E>& names, const std::string& text, const std::string& what) {
  std::string known;
  for (const auto& [e, n] : names) {
    if (text == n) return e;
    known += (known.empty() ? "" : ", ") + std::string(n);
  }
  throw InputError("unknown " + what + " '" + text + "' (known: " + known + ")");
}

template <typename T>
json optionalJson(const std::optional<T>& value) {
  return value ? json(*value) : json(nullptr);
}

json vectorJson(const Eigen::Vector3d& v) { return json::array({v[0], v[1], v[2]}); }

// One JSON object being read: typed access by key, and a check that no unknown key is left.
class Section {
 public:
  Section(const json& object, std::string path, std::string source)
      : object_(object.is_null() ? emptyObject() : object),
        path_(std::move(path)),
        source_(std::move(source)) {
    if (!object_.is_object()) {
      throw InputError(source_ + ": parameter '" + path_.substr(0, path_.size() - 1) +
                       "' must be an object");
    }
  }
  static const json& emptyObject() {
    static const json empty = json::object();
    return empty;
  }
  bool has(const std::string& key) {
    seen_.insert(key);
    return object_.contains(key) && !object_.at(key).is_null();
  }
  bool isNull(const std::string& key) {
    seen_.insert(key);
    return object_.contains(key) && object_.at(key).is_null();
  }
  template <typename T>
  void get(const std::string& key, T& value) {
    if (!has(key)) return;
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      // nlohmann converts any number with a cast: 2.7 would become 2, and 1e300 is undefined.
      const json& j = object_.at(key);
      const double d = j.is_number() ? j.get<double>() : NAN;
      if (!j.is_number() || d != std::floor(d) ||
          d < static_cast<double>(std::numeric_limits<T>::min()) ||
          d > static_cast<double>(std::numeric_limits<T>::max()))
        fail(key, "must be a whole number");
      value = static_cast<T>(d);
    } else {
      try {
        value = object_.at(key).get<T>();
      } catch (const json::exception&) {
        fail(key, "has the wrong type");
      }
    }
  }
  template <typename T>
  void get(const std::string& key, std::optional<T>& value) {
    if (isNull(key)) value.reset();
    if (!has(key)) return;
    T v{};
    get(key, v);
    value = v;
  }
  template <typename E>
  void getName(const std::string& key, const Names<E>& names, E& value) {
    std::string text;
    get(key, text);
    if (!text.empty()) {
      try {
        value = parseName(names, text, "value");
      } catch (const InputError& e) {
        fail(key, e.what());
      }
    }
  }
  void getVector(const std::string& key, Eigen::Vector3d& value) {
    std::vector<double> v;
    get(key, v);
    if (!has(key)) return;
    if (v.size() != 3) fail(key, "needs 3 numbers (L, P, S)");
    value = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  Section child(const std::string& key) {
    seen_.insert(key);
    return Section(object_.contains(key) ? object_.at(key) : emptyObject(), path_ + key + ".",
                   source_);
  }
  const json& at(const std::string& key) const { return object_.at(key); }
  const std::string& source() const { return source_; }
  void finish() const {
    for (const auto& [key, value] : object_.items()) {
      if (!seen_.count(key)) fail(key, "is not a known parameter");
    }
  }
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw InputError(source_ + ": parameter '" + path_ + key + "' " + why);
  }
  void require(bool ok, const std::string& key, const std::string& why) const {
    if (!ok) fail(key, why);
  }

 private:
  const json& object_;
  std::string path_;
  std::string source_;
  std::set<std::string> seen_;
};

const char* kAxisNames[3] = {"L", "P", "S"};

std::vector<std::string> permuteNames(const std::array<int, 3>& permute) {
  return {kAxisNames[permute[0]], kAxisNames[permute[1]], kAxisNames[permute[2]]};
}

json importJson(const dicom::ImportOptions& o, bool strictEncodingCheck) {
  return {{"venc_override_cm_s", o.vencOverrideCmS},
          {"strict_encoding_check", strictEncodingCheck},
          {"magnitude_series_number", o.magnitudeSeriesNumber},
          {"permute_lps", permuteNames(o.permute)},
          {"flip_lps", {o.flip[0], o.flip[1], o.flip[2]}},
          {"study_instance_uid", o.studyInstanceUid}};
}

json correctionJson(const preprocess::CorrectionOptions& c) {
  const auto& u = c.unwrap;
  json eddy = nullptr;
  if (c.eddy) {
    const auto& m = c.eddy->mask;
    eddy = {{"order", c.eddy->order},
            {"robust", c.eddy->robust},
            {"static_mask",
             {{"magnitude_fraction", m.magnitudeFraction},
              {"noise_factor", m.noiseFactor},
              {"std_fraction_of_venc", m.stdFraction},
              {"pcmra_fraction", m.pcmraFraction},
              {"flow_margin_voxels", m.flowMarginVoxels}}}};
  }
  return {{"unwrap",
           {{"method", preprocess::methodName(u.method)},
            {"temporal_weight", u.temporalWeight},
            {"temporal_jump_venc", u.temporalJumpVenc},
            {"signal_fraction", u.signalFraction},
            {"spatial_passes", u.spatialPasses}}},
          {"eddy", eddy}};
}

json segmentationJson(const CaseParameters& p) {
  const auto& s = p.segmentation;
  return {{"pcmra", nameOf(kPcmraNames, s.variant)},
          {"threshold", nameOf(kThresholdNames, s.method)},
          {"threshold_parameter", s.parameter},
          {"coherent_flow_factor", s.coherentFlowFactor},
          {"min_vessel_volume_ml", s.minVesselVolumeMl},
          {"slice_hole_max_area_mm2", s.sliceHoleMaxAreaMm2},
          {"fill_holes", s.fillHoles},
          {"closing_radius_voxels", s.closingRadiusVoxels},
          {"surface",
           {{"smoothing_iterations", p.surface.smoothingIterations},
            {"pass_band", p.surface.passBand},
            {"decimation", p.surface.decimation}}}};
}

json filterJson(const FilterParameters& f) {
  return {{"method", nameOf(kFilterNames, f.method)},
          {"pod_in_vessel_only", f.podInVesselOnly},
          {"pod_modes", nameOf(kModeRuleNames, f.podModes)},
          {"pod_energy_fraction", f.podEnergyFraction},
          {"pod_mode_count", f.podModeCount},
          {"gaussian_sigma_voxels", optionalJson(f.gaussianSigmaVoxels)}};
}

json derivativesJson(const analysis::GradientOptions& d) {
  return {{"method", nameOf(kDerivativeNames, d.method)}, {"sigma_voxels", d.sigmaVoxels}};
}

json vorticesJson(const VortexParameters& v) {
  return {{"lambda2_level_1_per_s2", optionalJson(v.lambda2Level1PerS2)},
          {"false_alarm_rate", v.falseAlarmRate},
          {"seed_fraction", v.seedFraction},
          {"extent_fraction", v.extentFraction},
          {"residual_vorticity", v.residualVorticity},
          {"core_lines", v.coreLines},
          {"residual_vorticity_level_1_per_s", optionalJson(v.residualVorticityLevel1PerS)},
          {"min_region_volume_ml", v.minRegionVolumeMl}};
}

json quantificationJson(const QuantificationParameters& q) {
  json planes = json::array();
  for (const auto& p : q.planes) {
    planes.push_back({{"name", p.name},
                      {"centre_lps_mm", vectorJson(p.centreLpsMm)},
                      {"normal_lps", vectorJson(p.normalLps)},
                      {"radius_mm", p.radiusMm}});
  }
  return {{"rr_interval_ms", optionalJson(q.rrIntervalMs)}, {"planes", planes}};
}

void readCorrection(Section s, preprocess::CorrectionOptions& c) {
  Section u = s.child("unwrap");
  std::string method = preprocess::methodName(c.unwrap.method);
  u.get("method", method);
  try {
    c.unwrap.method = preprocess::parseUnwrapMethod(method);
  } catch (const InputError& e) {
    u.fail("method", e.what());
  }
  u.get("temporal_weight", c.unwrap.temporalWeight);
  u.get("temporal_jump_venc", c.unwrap.temporalJumpVenc);
  u.get("signal_fraction", c.unwrap.signalFraction);
  u.get("spatial_passes", c.unwrap.spatialPasses);
  u.require(c.unwrap.temporalWeight > 0.0, "temporal_weight", "must be positive");
  u.require(c.unwrap.signalFraction >= 0.0 && c.unwrap.signalFraction < 1.0, "signal_fraction",
            "must be in [0, 1)");
  u.require(c.unwrap.spatialPasses >= 0, "spatial_passes", "must be 0 or more");
  u.finish();
  if (s.isNull("eddy")) {
    c.eddy.reset();
  } else if (s.has("eddy")) {
    if (!c.eddy) c.eddy = preprocess::EddyOptions{};
    Section e = s.child("eddy");
    e.get("order", c.eddy->order);
    e.get("robust", c.eddy->robust);
    e.require(c.eddy->order >= 0 && c.eddy->order <= 3, "order", "must be 0 to 3 (null: none)");
    Section m = e.child("static_mask");
    auto& mask = c.eddy->mask;
    m.get("magnitude_fraction", mask.magnitudeFraction);
    m.get("noise_factor", mask.noiseFactor);
    m.get("std_fraction_of_venc", mask.stdFraction);
    m.get("pcmra_fraction", mask.pcmraFraction);
    m.get("flow_margin_voxels", mask.flowMarginVoxels);
    m.finish();
    e.finish();
  }
  s.finish();
}

void readSegmentation(Section s, CaseParameters& p) {
  auto& o = p.segmentation;
  s.getName("pcmra", kPcmraNames, o.variant);
  s.getName("threshold", kThresholdNames, o.method);
  s.get("threshold_parameter", o.parameter);
  s.get("coherent_flow_factor", o.coherentFlowFactor);
  s.get("min_vessel_volume_ml", o.minVesselVolumeMl);
  s.get("slice_hole_max_area_mm2", o.sliceHoleMaxAreaMm2);
  s.get("fill_holes", o.fillHoles);
  s.get("closing_radius_voxels", o.closingRadiusVoxels);
  s.require(o.coherentFlowFactor == 0.0 || o.coherentFlowFactor >= 2.5, "coherent_flow_factor",
            "must be 0 (off) or at least 2.5");
  s.require(o.minVesselVolumeMl >= 0.0, "min_vessel_volume_ml", "must be 0 or more");
  s.require(o.sliceHoleMaxAreaMm2 >= 0.0, "slice_hole_max_area_mm2", "must be 0 (off) or more");
  s.require(o.closingRadiusVoxels >= 0 && o.closingRadiusVoxels <= 5, "closing_radius_voxels",
            "must be 0 to 5");
  Section surface = s.child("surface");
  surface.get("smoothing_iterations", p.surface.smoothingIterations);
  surface.get("pass_band", p.surface.passBand);
  surface.get("decimation", p.surface.decimation);
  surface.require(p.surface.smoothingIterations >= 0 && p.surface.smoothingIterations <= 500,
                  "smoothing_iterations", "must be 0 to 500");
  surface.require(p.surface.passBand > 0.0 && p.surface.passBand <= 2.0, "pass_band",
                  "must be in (0, 2]");
  surface.require(p.surface.decimation >= 0.0 && p.surface.decimation <= 0.95, "decimation",
                  "must be in [0, 0.95]");
  surface.finish();
  s.finish();
}

void readFilter(Section s, FilterParameters& f) {
  s.getName("method", kFilterNames, f.method);
  s.get("pod_in_vessel_only", f.podInVesselOnly);
  s.getName("pod_modes", kModeRuleNames, f.podModes);
  s.get("pod_energy_fraction", f.podEnergyFraction);
  s.get("pod_mode_count", f.podModeCount);
  s.get("gaussian_sigma_voxels", f.gaussianSigmaVoxels);
  s.require(f.podEnergyFraction > 0.0 && f.podEnergyFraction <= 1.0, "pod_energy_fraction",
            "must be in (0, 1]");
  s.require(f.podModeCount >= 1, "pod_mode_count", "must be 1 or more");
  s.require(!f.gaussianSigmaVoxels || (*f.gaussianSigmaVoxels > 0 && *f.gaussianSigmaVoxels <= 10),
            "gaussian_sigma_voxels", "must be in (0, 10] (null: matched to POD)");
  s.finish();
}

void readVortices(Section s, VortexParameters& v) {
  s.get("lambda2_level_1_per_s2", v.lambda2Level1PerS2);
  s.get("false_alarm_rate", v.falseAlarmRate);
  s.get("seed_fraction", v.seedFraction);
  s.get("extent_fraction", v.extentFraction);
  s.get("residual_vorticity", v.residualVorticity);
  s.get("core_lines", v.coreLines);
  s.get("residual_vorticity_level_1_per_s", v.residualVorticityLevel1PerS);
  s.get("min_region_volume_ml", v.minRegionVolumeMl);
  s.require(!v.lambda2Level1PerS2 || *v.lambda2Level1PerS2 < 0.0, "lambda2_level_1_per_s2",
            "must be negative (null: from the noise)");
  s.require(v.falseAlarmRate >= 1e-4 && v.falseAlarmRate <= 0.01, "false_alarm_rate",
            "must be in [1e-4, 0.01]");
  s.require(v.seedFraction >= 0.0 && v.seedFraction < 1.0, "seed_fraction", "must be in [0, 1)");
  s.require(v.extentFraction >= 0.0 && v.extentFraction <= v.seedFraction, "extent_fraction",
            "must be in [0, seed_fraction]");
  s.require(!v.residualVorticityLevel1PerS || *v.residualVorticityLevel1PerS > 0.0,
            "residual_vorticity_level_1_per_s", "must be positive (null: from the noise)");
  s.require(v.minRegionVolumeMl >= 0.0, "min_region_volume_ml", "must be 0 or more");
  s.finish();
}

void readQuantification(Section s, QuantificationParameters& q) {
  s.get("rr_interval_ms", q.rrIntervalMs);
  s.require(!q.rrIntervalMs || *q.rrIntervalMs > 0.0, "rr_interval_ms", "must be positive");
  if (s.has("planes")) {
    if (!s.at("planes").is_array()) s.fail("planes", "must be a list");
    q.planes.clear();
    for (std::size_t i = 0; i < s.at("planes").size(); ++i) {
      MeasurementPlaneParameters plane;
      plane.name = "plane" + std::to_string(i + 1);
      Section ps(s.at("planes").at(i), "quantification.planes[" + std::to_string(i) + "].",
                 s.source());
      ps.get("name", plane.name);
      ps.getVector("centre_lps_mm", plane.centreLpsMm);
      ps.getVector("normal_lps", plane.normalLps);
      ps.get("radius_mm", plane.radiusMm);
      ps.require(plane.normalLps.norm() > 1e-9, "normal_lps", "must not be zero");
      ps.require(plane.radiusMm > 0.0, "radius_mm", "must be positive");
      ps.finish();
      // A normal that is already unit length is kept to the bit, so that parameters.json read
      // back gives the same file (normalising again can change the last digit).
      if (std::abs(plane.normalLps.norm() - 1.0) > 1e-12) plane.normalLps.normalize();
      q.planes.push_back(plane);
    }
  }
  s.finish();
}

}  // namespace

std::string filterMethodName(FilterMethod method) { return nameOf(kFilterNames, method); }
std::string lastStageName(LastStage stage) { return nameOf(kStageNames, stage); }
LastStage parseLastStage(const std::string& name) {
  return parseName(kStageNames, name, "last stage");
}
FilterMethod parseFilterMethod(const std::string& name) {
  return parseName(kFilterNames, name, "filter method");
}

nlohmann::json sectionJson(const CaseParameters& p, const std::string& section) {
  if (section == "import") return importJson(p.import, p.strictEncodingCheck);
  if (section == "correction") return correctionJson(p.correction);
  if (section == "segmentation") return segmentationJson(p);
  if (section == "filter") return filterJson(p.filter);
  if (section == "derivatives") return derivativesJson(p.derivatives);
  if (section == "vortices") return vorticesJson(p.vortices);
  if (section == "quantification") return quantificationJson(p.quantification);
  throw std::logic_error("no parameter section " + section);
}

nlohmann::json toJson(const CaseParameters& p) {
  json j = {{"format", "FlowLens process parameters"}, {"version", 1}};
  for (const char* s : {"import", "correction", "segmentation", "filter", "derivatives", "vortices",
                        "quantification"})
    j[s] = sectionJson(p, s);
  j["last_stage"] = lastStageName(p.lastStage);
  return j;
}

CaseParameters parametersFromJson(const nlohmann::json& j, const std::string& source) {
  CaseParameters p;
  Section top(j, "", source);
  std::string format = "FlowLens process parameters";
  int version = 1;
  top.get("format", format);
  top.get("version", version);
  top.require(format == "FlowLens process parameters", "format",
              "must be \"FlowLens process parameters\"");
  top.require(version == 1, "version", "must be 1");
  {
    Section s = top.child("import");
    s.get("venc_override_cm_s", p.import.vencOverrideCmS);
    std::vector<bool> flip = {p.import.flip[0], p.import.flip[1], p.import.flip[2]};
    s.get("flip_lps", flip);
    s.require(flip.size() == 3, "flip_lps", "needs 3 booleans (L, P, S)");
    for (int c = 0; c < 3; ++c) p.import.flip[c] = flip[c];
    std::vector<std::string> permute = permuteNames(p.import.permute);
    s.get("permute_lps", permute);
    std::set<std::string> distinct(permute.begin(), permute.end());
    const bool valid = permute.size() == 3 && distinct == std::set<std::string>{"L", "P", "S"};
    s.require(valid, "permute_lps", "needs L, P and S, each once");
    if (valid)
      for (int c = 0; c < 3; ++c)
        p.import.permute[c] = permute[c] == "L" ? 0 : (permute[c] == "P" ? 1 : 2);
    s.get("study_instance_uid", p.import.studyInstanceUid);
    s.get("strict_encoding_check", p.strictEncodingCheck);
    s.get("magnitude_series_number", p.import.magnitudeSeriesNumber);
    s.require(p.import.magnitudeSeriesNumber >= 0, "magnitude_series_number",
              "must be a series number, or 0 for the automatic choice");
    s.require(p.import.vencOverrideCmS.size() <= 3 && p.import.vencOverrideCmS.size() != 2,
              "venc_override_cm_s", "needs 0, 1 or 3 values");
    s.finish();
  }
  readCorrection(top.child("correction"), p.correction);
  readSegmentation(top.child("segmentation"), p);
  readFilter(top.child("filter"), p.filter);
  {
    Section s = top.child("derivatives");
    s.getName("method", kDerivativeNames, p.derivatives.method);
    s.get("sigma_voxels", p.derivatives.sigmaVoxels);
    s.require(p.derivatives.sigmaVoxels >= 0.3 && p.derivatives.sigmaVoxels <= 10.0, "sigma_voxels",
              "must be 0.3 to 10");
    s.finish();
  }
  readVortices(top.child("vortices"), p.vortices);
  readQuantification(top.child("quantification"), p.quantification);
  std::string stage = lastStageName(p.lastStage);
  top.get("last_stage", stage);
  try {
    p.lastStage = parseLastStage(stage);
  } catch (const InputError& e) {
    top.fail("last_stage", e.what());
  }
  top.finish();
  return p;
}

}  // namespace flowlens::pipeline
