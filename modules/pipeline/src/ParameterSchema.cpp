#include "flowlens/pipeline/ParameterSchema.h"

#include <array>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "EnumNames.h"
#include "flowlens/core/Error.h"
#include "flowlens/dicom/FlowImporter.h"

namespace flowlens::pipeline {
namespace {

std::string formatNumber(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

using nlohmann::json;
using Kind = ParameterKind;
using Stage = ParameterStage;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ranges by what they say.
ParameterRange closed(double low, double high) { return {low, high, false, false}; }
ParameterRange lowOpen(double low, double high) { return {low, high, true, false}; }
ParameterRange highOpen(double low, double high) { return {low, high, false, true}; }
ParameterRange positive() { return {0.0, kInf, true, true}; }
ParameterRange nonNegative() { return {0.0, kInf, false, true}; }

// The builders take the parameter's place in CaseParameters as a lambda that works on a const
// and a non-const CaseParameters alike: FLOWLENS_FIELD(vortices.seedFraction).
#define FLOWLENS_FIELD(member) \
  [](auto& p) -> auto& { return p.member; }

// One of quantification.consistency.checks: {"name", "inlets": [...], "outlets": [...]}.
analysis::ConsistencyCheck consistencyCheckFromJson(const json& j, std::size_t index) {
  const std::string where = "[" + std::to_string(index) + "].";
  if (!j.is_object()) throw InputError("[" + std::to_string(index) + "]: must be an object");
  for (const auto& [key, value] : j.items())
    if (key != "name" && key != "inlets" && key != "outlets")
      throw InputError(where + key + ": is not a known parameter");
  analysis::ConsistencyCheck check;
  check.name = "check " + std::to_string(index + 1);
  if (j.contains("name")) {
    if (!j.at("name").is_string()) throw InputError(where + "name: must be text");
    check.name = j.at("name").get<std::string>();
  }
  for (const auto& [key, names] :
       {std::pair{"inlets", &check.inlets}, std::pair{"outlets", &check.outlets}}) {
    const std::string why = where + key + ": needs one plane name or more";
    if (!j.contains(key) || !j.at(key).is_array() || j.at(key).empty()) throw InputError(why);
    for (const json& name : j.at(key)) {
      if (!name.is_string()) throw InputError(why);
      names->push_back(name.get<std::string>());
    }
  }
  return check;
}

ParameterSpec base(std::string key, Kind kind, Stage stage, std::string unit, std::string help) {
  ParameterSpec s;
  s.key = std::move(key);
  s.kind = kind;
  s.stage = stage;
  s.unit = std::move(unit);
  s.help = std::move(help);
  return s;
}

// A number, whole number or boolean held as it is in CaseParameters. The JSON value has been
// checked for its kind and range before `set` (a whole number: also that it fits an int).
template <typename F>
ParameterSpec plain(std::string key, Kind kind, Stage stage, std::string unit,
                    std::optional<ParameterRange> range, std::string help, F field) {
  ParameterSpec s = base(std::move(key), kind, stage, std::move(unit), std::move(help));
  s.range = range;
  s.get = [field](const CaseParameters& p) { return json(field(p)); };
  s.set = [field](CaseParameters& p, const json& v) {
    using T = std::remove_reference_t<decltype(field(p))>;
    field(p) = std::is_same_v<T, bool> ? v.get<bool>() : static_cast<T>(v.get<double>());
  };
  return s;
}

template <typename F>
ParameterSpec number(std::string key, Stage stage, std::string unit, ParameterRange range,
                     std::string help, F field) {
  return plain(std::move(key), Kind::Number, stage, std::move(unit), range, std::move(help), field);
}

template <typename F>
ParameterSpec integer(std::string key, Stage stage, std::string unit, ParameterRange range,
                      std::string help, F field) {
  return plain(std::move(key), Kind::Integer, stage, std::move(unit), range, std::move(help),
               field);
}

template <typename F>
ParameterSpec boolean(std::string key, Stage stage, std::string help, F field) {
  return plain(std::move(key), Kind::Boolean, stage, "", std::nullopt, std::move(help), field);
}

// A number that may be unset (null), which means `nullMeaning`.
template <typename F>
ParameterSpec optionalNumber(std::string key, Stage stage, std::string unit, ParameterRange range,
                             std::string nullMeaning, std::string help, F field) {
  ParameterSpec s = base(std::move(key), Kind::Number, stage, std::move(unit), std::move(help));
  s.range = range;
  s.nullMeaning = std::move(nullMeaning);
  s.get = [field](const CaseParameters& p) { return field(p) ? json(*field(p)) : json(nullptr); };
  s.set = [field](CaseParameters& p, const json& v) {
    if (v.is_null()) {
      field(p).reset();
    } else {
      field(p) = v.get<double>();
    }
  };
  return s;
}

template <typename E, typename F>
ParameterSpec choice(std::string key, Stage stage, const detail::Names<E>& names, std::string help,
                     F field) {
  ParameterSpec s = base(std::move(key), Kind::Choice, stage, "", std::move(help));
  s.choices = detail::namesOf(names);
  s.get = [field, &names](const CaseParameters& p) {
    return json(detail::nameOf(names, field(p)));
  };
  s.set = [field, &names](CaseParameters& p, const json& v) {
    field(p) = detail::parseName(names, v.get<std::string>(), "value");
  };
  return s;
}

ParameterSpec cli(ParameterSpec s, std::string option, std::string hint = "") {
  s.cliOption = std::move(option);
  s.cliHint = std::move(hint);
  return s;
}

ParameterSpec flag(ParameterSpec s, std::string option, bool value) {
  s.cliOption = std::move(option);
  s.cliFlagValue = value;
  return s;
}

const char* kAxisNames[3] = {"L", "P", "S"};

double parseCliNumber(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double value = NAN;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(value))
    throw InputError("--" + option + " needs a finite number, not '" + text + "'");
  return value;
}

std::vector<double> parseCliNumbers(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(parseCliNumber(option, item));
  return values;
}

std::vector<ParameterSpec> importParameters() {
  std::vector<ParameterSpec> out;
  {
    ParameterSpec s = base("import.venc_override_cm_s", Kind::List, Stage::Correction, "cm/s",
                           "VENC used instead of the headers': none, one for all axes, or one "
                           "per axis L, P, S, each " +
                               formatNumber(dicom::kMinVencCmS) + "-" +
                               formatNumber(dicom::kMaxVencCmS) + " (--venc)");
    s.get = [](const CaseParameters& p) { return json(p.import.vencOverrideCmS); };
    s.set = [](CaseParameters& p, const json& v) {
      std::vector<double> venc;
      for (const auto& x : v) {
        // The range --venc and the headers are held to (FlowImporter.h).
        if (!x.is_number() || !(x.get<double>() >= dicom::kMinVencCmS) ||
            !(x.get<double>() <= dicom::kMaxVencCmS))
          throw InputError("needs numbers from " + formatNumber(dicom::kMinVencCmS) + " to " +
                           formatNumber(dicom::kMaxVencCmS) + " cm/s");
        venc.push_back(x.get<double>());
      }
      if (venc.size() == 2 || venc.size() > 3) throw InputError("needs 0, 1 or 3 values");
      p.import.vencOverrideCmS = venc;
    };
    out.push_back(s);
  }
  out.push_back(boolean("import.strict_encoding_check", Stage::Correction,
                        "refuse the case (exit 1) when the encoding-direction check finds another "
                        "axis mapping clearly better; otherwise it is a warning",
                        FLOWLENS_FIELD(strictEncodingCheck)));
  out.back() = flag(out.back(), "strict-encoding", true);
  out.push_back(integer("import.magnitude_series_number", Stage::Correction, "", nonNegative(),
                        "the series to take the magnitude from; 0: the automatic choice "
                        "(--magnitude-series)",
                        FLOWLENS_FIELD(import.magnitudeSeriesNumber)));
  {
    ParameterSpec s = base("import.permute_lps", Kind::List, Stage::Correction, "",
                           "which patient axis each velocity component measures, as a "
                           "permutation of L, P, S (--permute)");
    s.get = [](const CaseParameters& p) {
      json names = json::array();
      for (int c = 0; c < 3; ++c) names.push_back(kAxisNames[p.import.permute[c]]);
      return names;
    };
    s.set = [](CaseParameters& p, const json& v) {
      std::array<int, 3> permute{};
      std::set<int> seen;
      for (std::size_t c = 0; c < v.size() && c < 3; ++c) {
        const std::string name = v[c].is_string() ? v[c].get<std::string>() : "";
        permute[c] = name == "L" ? 0 : name == "P" ? 1 : name == "S" ? 2 : -1;
        seen.insert(permute[c]);
      }
      if (v.size() != 3 || seen != std::set<int>{0, 1, 2})
        throw InputError("needs L, P and S, each once");
      p.import.permute = permute;
    };
    out.push_back(s);
  }
  {
    ParameterSpec s = base("import.flip_lps", Kind::List, Stage::Correction, "",
                           "negate the velocity along L, P, S (three booleans; --flip)");
    s.get = [](const CaseParameters& p) {
      return json::array({p.import.flip[0], p.import.flip[1], p.import.flip[2]});
    };
    s.set = [](CaseParameters& p, const json& v) {
      if (v.size() != 3 || !v[0].is_boolean() || !v[1].is_boolean() || !v[2].is_boolean())
        throw InputError("needs 3 booleans (L, P, S)");
      for (int c = 0; c < 3; ++c) p.import.flip[c] = v[c].get<bool>();
    };
    out.push_back(s);
  }
  {
    ParameterSpec s = base("import.study_instance_uid", Kind::Text, Stage::Correction, "",
                           "the study to import when the folder holds several; empty: the "
                           "only one (--study)");
    s.get = [](const CaseParameters& p) { return json(p.import.studyInstanceUid); };
    s.set = [](CaseParameters& p, const json& v) {
      p.import.studyInstanceUid = v.get<std::string>();
    };
    out.push_back(s);
  }
  return out;
}

std::vector<ParameterSpec> correctionParameters() {
  const Stage c = Stage::Correction;
  std::vector<ParameterSpec> out;
  out.push_back(cli(choice("correction.unwrap.method", c, detail::kUnwrapNames,
                           "phase unwrapping: auto (Laplacian, then clean-ups of noise, "
                           "temporal spikes and spatial outliers), laplacian4d, temporal or none",
                           FLOWLENS_FIELD(correction.unwrap.method)),
                    "unwrap"));
  out.push_back(cli(number("correction.unwrap.temporal_weight", c, "", positive(),
                           "Laplacian unwrapping: weight of the time axis against one spatial axis",
                           FLOWLENS_FIELD(correction.unwrap.temporalWeight)),
                    "temporal-weight"));
  out.push_back(number("correction.unwrap.temporal_jump_venc", c, "VENC", {1.0, 2.0, true, true},
                       "temporal unwrapping: a frame-to-frame change beyond this many VENC is a "
                       "wrap",
                       FLOWLENS_FIELD(correction.unwrap.temporalJumpVenc)));
  out.push_back(cli(number("correction.unwrap.signal_fraction", c, "", highOpen(0.0, 1.0),
                           "auto unwrapping: voxels whose mean magnitude is below this fraction "
                           "of its 99th percentile are noise and left alone",
                           FLOWLENS_FIELD(correction.unwrap.signalFraction)),
                    "signal-fraction"));
  out.push_back(integer("correction.unwrap.spatial_passes", c, "", nonNegative(),
                        "auto unwrapping: passes of the spatial consistency clean-up",
                        FLOWLENS_FIELD(correction.unwrap.spatialPasses)));
  {
    ParameterSpec s =
        base("correction.eddy", Kind::Group, c, "", "eddy-current (background phase) correction");
    s.nullMeaning = "no eddy-current correction";
    s.get = [](const CaseParameters& p) { return p.correction.eddy ? json::object() : json(); };
    s.set = [](CaseParameters& p, const json& v) {
      if (v.is_null()) {
        p.correction.eddy.reset();
      } else if (!p.correction.eddy) {
        p.correction.eddy = preprocess::EddyOptions{};
      }
    };
    out.push_back(s);
  }
  {
    ParameterSpec s = integer("correction.eddy.order", c, "", closed(0, 3),
                              "order of the polynomial background fitted in static tissue",
                              FLOWLENS_FIELD(correction.eddy->order));
    s = cli(s, "eddy-order", "-1..3 (1; -1: none)");
    s.fromCli = [](json& root, const std::string& text) {
      const double order = parseCliNumber("eddy-order", text);
      if (!(order >= -1.0 && order <= 3.0 && order == std::floor(order)))
        throw InputError("--eddy-order must be a whole number from -1 (none) to 3, not " + text);
      if (order == -1.0) {
        root["correction"]["eddy"] = nullptr;
      } else {
        root["correction"]["eddy"]["order"] = order;
      }
    };
    out.push_back(s);
  }
  {
    ParameterSpec s = boolean("correction.eddy.robust", c,
                              "robust fit (edge bands left out, outliers down-weighted); off: "
                              "every static voxel counts",
                              FLOWLENS_FIELD(correction.eddy->robust));
    s = flag(s, "no-robust", false);
    s.fromCli = [](json& root, const std::string&) {
      json& correction = root["correction"];
      // With the correction switched off (null) there is nothing to fit robustly or not.
      if (correction.contains("eddy") && correction.at("eddy").is_null()) return;
      correction["eddy"]["robust"] = false;
    };
    out.push_back(s);
  }
  out.push_back(boolean("correction.require_eddy_fit", c,
                        "refuse the study (exit 1) when it has too little static tissue for the "
                        "eddy-current fit (QA use); otherwise the run goes on without background "
                        "correction and every output says so",
                        FLOWLENS_FIELD(correction.requireEddyFit)));
  out.back() = flag(out.back(), "strict-eddy", true);
  const std::string mask = "correction.eddy.static_mask.";
  out.push_back(number(mask + "magnitude_fraction", c, "", highOpen(0.0, 1.0),
                       "static tissue has a mean magnitude above this fraction of its 99th "
                       "percentile (and above the noise floor)",
                       FLOWLENS_FIELD(correction.eddy->mask.magnitudeFraction)));
  out.push_back(number(mask + "noise_factor", c, "", positive(),
                       "static tissue varies over time by less than this many times the phase "
                       "noise its SNR predicts",
                       FLOWLENS_FIELD(correction.eddy->mask.noiseFactor)));
  out.push_back(number(mask + "std_fraction_of_venc", c, "", lowOpen(0.0, 1.0),
                       "without air to measure the noise: static tissue varies by less than "
                       "this fraction of the smallest VENC",
                       FLOWLENS_FIELD(correction.eddy->mask.stdFraction)));
  out.push_back(number(mask + "pcmra_fraction", c, "", highOpen(0.0, 1.0),
                       "voxels with a PCMRA above this fraction of its 99th percentile are "
                       "flowing, not static; 0: off",
                       FLOWLENS_FIELD(correction.eddy->mask.pcmraFraction)));
  out.push_back(integer(mask + "flow_margin_voxels", c, "voxels", closed(0, 10),
                        "voxels this close to flow are not static tissue",
                        FLOWLENS_FIELD(correction.eddy->mask.flowMarginVoxels)));
  return out;
}

std::vector<ParameterSpec> segmentationParameters() {
  const Stage s = Stage::Segmentation;
  std::vector<ParameterSpec> out;
  out.push_back(choice("segmentation.pcmra", s, detail::kPcmraNames,
                       "the angiogram: eq5 (magnitude-weighted speed) or pseudo-complex-difference",
                       FLOWLENS_FIELD(segmentation.variant)));
  out.push_back(cli(choice("segmentation.threshold", s, detail::kThresholdNames,
                           "how the PCMRA threshold is found", FLOWLENS_FIELD(segmentation.method)),
                    "threshold"));
  {
    ParameterSpec t = number("segmentation.threshold_parameter", s, "", nonNegative(),
                             "above-noise: times the PCMRA of noise alone; fraction-of-max: the "
                             "fraction (at most 1); percentile: the percentile (at most 100); "
                             "unused by otsu",
                             FLOWLENS_FIELD(segmentation.parameter));
    t.check = [](const CaseParameters& p) -> std::string {
      using segment::ThresholdMethod;
      const double x = p.segmentation.parameter;
      if (p.segmentation.method == ThresholdMethod::AboveNoise && x <= 0.0)
        return "must be positive for above-noise";
      if (p.segmentation.method == ThresholdMethod::FractionOfMax && x > 1.0)
        return "must be at most 1 for fraction-of-max";
      if (p.segmentation.method == ThresholdMethod::Percentile && x > 100.0)
        return "must be at most 100 for percentile";
      return "";
    };
    out.push_back(cli(t, "threshold-parameter"));
  }
  {
    ParameterSpec g = number("segmentation.coherent_flow_factor", s, "", nonNegative(),
                             "the vessel grows into neighbours whose velocity follows the "
                             "vessel's beside them by this many noise sigmas; 0: off, else at "
                             "least 2.5",
                             FLOWLENS_FIELD(segmentation.coherentFlowFactor));
    g.check = [](const CaseParameters& p) -> std::string {
      const double f = p.segmentation.coherentFlowFactor;
      return f == 0.0 || f >= 2.5 ? "" : "must be 0 (off) or at least 2.5";
    };
    out.push_back(g);
  }
  out.push_back(number("segmentation.min_vessel_volume_ml", s, "ml", nonNegative(),
                       "every vessel at least this large is kept, each with its own label",
                       FLOWLENS_FIELD(segmentation.minVesselVolumeMl)));
  out.push_back(number("segmentation.slice_hole_max_area_mm2", s, "mm^2", nonNegative(),
                       "holes up to this area in a slice are filled; 0: off",
                       FLOWLENS_FIELD(segmentation.sliceHoleMaxAreaMm2)));
  out.push_back(boolean("segmentation.fill_holes", s, "fill cavities enclosed in 3D",
                        FLOWLENS_FIELD(segmentation.fillHoles)));
  out.push_back(integer("segmentation.closing_radius_voxels", s, "voxels", closed(0, 5),
                        "morphological closing of the mask; 0: none",
                        FLOWLENS_FIELD(segmentation.closingRadiusVoxels)));
  out.push_back(integer("segmentation.surface.smoothing_iterations", s, "", closed(0, 500),
                        "windowed-sinc smoothing iterations of the vessel surface",
                        FLOWLENS_FIELD(surface.smoothingIterations)));
  out.push_back(number("segmentation.surface.pass_band", s, "", lowOpen(0.0, 2.0),
                       "pass band of that smoothing (smaller: smoother)",
                       FLOWLENS_FIELD(surface.passBand)));
  out.push_back(number("segmentation.surface.decimation", s, "", closed(0.0, 0.95),
                       "fraction of the surface's triangles removed",
                       FLOWLENS_FIELD(surface.decimation)));
  out.push_back(number("segmentation.surface.mask_smoothing_voxels", s, "voxels", closed(0.0, 3.0),
                       "sigma of the Gaussian over the vessel mask before its wall is contoured "
                       "(0: none; docs/methods/vessel-surface.md)",
                       FLOWLENS_FIELD(surface.maskSmoothingVoxels)));
  return out;
}

std::vector<ParameterSpec> analysisParameters() {
  const Stage a = Stage::Analysis;
  std::vector<ParameterSpec> out;
  out.push_back(cli(choice("filter.method", a, detail::kFilterNames,
                           "noise filter before the derivatives: none, pod, gaussian or "
                           "divergence-free (docs/methods/divergence-free-filter.md)",
                           FLOWLENS_FIELD(filter.method)),
                    "filter"));
  out.push_back(boolean("filter.pod_in_vessel_only", a,
                        "POD decomposes the vessel's voxels only (else the whole grid)",
                        FLOWLENS_FIELD(filter.podInVesselOnly)));
  {
    ParameterSpec m = choice("filter.pod_modes", a, detail::kModeRuleNames,
                             "POD's modes: noise (Gavish-Donoho threshold), energy (fewest "
                             "reaching pod_energy_fraction) or count (pod_mode_count)",
                             FLOWLENS_FIELD(filter.podModes));
    m = cli(m, "pod-modes", "noise|energy|N");
    m.fromCli = [](json& root, const std::string& text) {
      if (text == "noise" || text == "energy") {
        root["filter"]["pod_modes"] = text;
      } else {
        root["filter"]["pod_modes"] = "count";
        root["filter"]["pod_mode_count"] = parseCliNumber("pod-modes", text);
      }
    };
    out.push_back(m);
  }
  {
    ParameterSpec e = number("filter.pod_energy_fraction", a, "", lowOpen(0.0, 1.0),
                             "POD by energy: the fraction of the energy the modes keep",
                             FLOWLENS_FIELD(filter.podEnergyFraction));
    e = cli(e, "pod-energy");
    e.fromCli = [](json& root, const std::string& text) {
      root["filter"]["pod_modes"] = "energy";
      root["filter"]["pod_energy_fraction"] = parseCliNumber("pod-energy", text);
    };
    out.push_back(e);
  }
  out.push_back(integer("filter.pod_mode_count", a, "", {1.0, kInf, false, true},
                        "POD by count: the modes kept besides the mean",
                        FLOWLENS_FIELD(filter.podModeCount)));
  out.push_back(
      cli(optionalNumber("filter.gaussian_sigma_voxels", a, "voxels", lowOpen(0.0, 10.0),
                         "matched to the change POD would make", "Gaussian filter: its sigma",
                         FLOWLENS_FIELD(filter.gaussianSigmaVoxels)),
          "gaussian-sigma", "VOXELS"));
  out.push_back(cli(choice("derivatives.method", a, detail::kDerivativeNames,
                           "velocity derivatives: Gaussian derivatives or central differences",
                           FLOWLENS_FIELD(derivatives.method)),
                    "derivatives"));
  out.push_back(
      cli(number("derivatives.sigma_voxels", a, "voxels", closed(0.3, 10.0),
                 "Gaussian derivatives: their sigma", FLOWLENS_FIELD(derivatives.sigmaVoxels)),
          "derivative-sigma"));
  out.push_back(cli(
      optionalNumber("vortices.lambda2_level_1_per_s2", a, "1/s^2", {-kInf, 0.0, true, true},
                     "from the noise", "a fixed lambda2 level: a vortex where lambda2 is below it",
                     FLOWLENS_FIELD(vortices.lambda2Level1PerS2)),
      "lambda2-level", "L (1/s^2)"));
  out.push_back(cli(number("vortices.false_alarm_rate", a, "", closed(1e-4, 0.01),
                           "the fraction of voxels velocity noise alone may push past the level",
                           FLOWLENS_FIELD(vortices.falseAlarmRate)),
                    "false-alarm-rate"));
  out.push_back(cli(number("vortices.seed_fraction", a, "", highOpen(0.0, 1.0),
                           "a region must reach this fraction of the strongest extreme of its "
                           "track over the cycle (lambda2's scale; residual vorticity: its "
                           "square root)",
                           FLOWLENS_FIELD(vortices.seedFraction)),
                    "seed-fraction"));
  {
    ParameterSpec e = number("vortices.extent_fraction", a, "", highOpen(0.0, 1.0),
                             "a region extends down to this fraction of that extreme (at most "
                             "seed_fraction)",
                             FLOWLENS_FIELD(vortices.extentFraction));
    e.check = [](const CaseParameters& p) -> std::string {
      return p.vortices.extentFraction <= p.vortices.seedFraction ? ""
                                                                  : "must be at most seed_fraction";
    };
    out.push_back(cli(e, "extent-fraction"));
  }
  out.push_back(number("vortices.weakest_track_fraction", a, "", highOpen(0.0, 1.0),
                       "a vortex track must reach this fraction of the cycle's strongest extreme "
                       "(lambda2's scale; residual vorticity: its square root)",
                       FLOWLENS_FIELD(vortices.weakestTrackFraction)));
  out.push_back(flag(boolean("vortices.residual_vorticity", a,
                             "compute residual vorticity (it confirms lambda2's regions)",
                             FLOWLENS_FIELD(vortices.residualVorticity)),
                     "no-residual-vorticity", false));
  out.push_back(cli(number("vortices.residual_vorticity_time_window_ms", a, "ms", nonNegative(),
                           "residual vorticity of the gradient averaged over each frame and its "
                           "two neighbours (1/4, 1/2, 1/4) when the neighbours lie within this "
                           "window of each other in every frame; else, and at 0, per frame",
                           FLOWLENS_FIELD(vortices.residualVorticityTimeWindowMs)),
                    "residual-vorticity-window"));
  out.push_back(flag(boolean("vortices.core_lines", a, "vortex core lines (parallel vectors)",
                             FLOWLENS_FIELD(vortices.coreLines)),
                     "core-lines", true));
  out.push_back(optionalNumber("vortices.residual_vorticity_level_1_per_s", a, "1/s", positive(),
                               "from the noise",
                               "a fixed residual-vorticity level: a vortex where it is above",
                               FLOWLENS_FIELD(vortices.residualVorticityLevel1PerS)));
  out.push_back(integer("vortices.min_region_voxels", a, "voxels", closed(1, 100000),
                        "connected regions of fewer voxels are dropped as noise (noise's blobs "
                        "are as large as the derivative kernel, set in voxels)",
                        FLOWLENS_FIELD(vortices.minRegionVoxels)));
  out.push_back(cli(
      optionalNumber("quantification.rr_interval_ms", a, "ms", positive(),
                     "the last trigger time plus one mean frame step",
                     "RR interval for stroke volumes", FLOWLENS_FIELD(quantification.rrIntervalMs)),
      "rr-interval", "MS"));
  {
    ParameterSpec s =
        base(kPlanesKey, Kind::List, a, "mm",
             "measurement planes: name, centre_lps_mm, normal_lps, radius_mm and, optionally, "
             "lumen_contour_mm (the lumen's outline on the plane)");
    s.get = [](const CaseParameters& p) {
      json planes = json::array();
      for (const auto& plane : p.quantification.planes) planes.push_back(toJson(plane));
      return planes;
    };
    s.set = [](CaseParameters& p, const json& v) {
      p.quantification.planes.clear();
      for (std::size_t i = 0; i < v.size(); ++i)
        p.quantification.planes.push_back(planeFromJson(v[i], i));
    };
    s = cli(s, "plane", "L,P,S,nL,nP,nS,RADIUS (mm)");
    s.fromCli = [](json& root, const std::string& text) {
      const auto v = parseCliNumbers("plane", text);
      if (v.size() != 7) throw InputError("--plane needs 7 numbers: L,P,S,nL,nP,nS,RADIUS");
      root["quantification"]["planes"] = json::array({{{"name", defaultPlaneName(0)},
                                                       {"centre_lps_mm", {v[0], v[1], v[2]}},
                                                       {"normal_lps", {v[3], v[4], v[5]}},
                                                       {"radius_mm", v[6]}}});
    };
    out.push_back(s);
  }
  const std::string pathlines = "quantification.pathlines.";
  out.push_back(number(pathlines + "seed_spacing_mm", a, "mm", closed(0.0, 50.0),
                       "pathlines from each measurement plane: seeds this far apart on its lumen "
                       "(0: none; docs/methods/particle-traces.md)",
                       FLOWLENS_FIELD(quantification.pathlines.seedSpacingMm)));
  out.push_back(integer(pathlines + "releases", a, "", closed(1, 50),
                        "how often each plane's seeds are released, evenly over the cycle",
                        FLOWLENS_FIELD(quantification.pathlines.releases)));
  out.push_back(number(pathlines + "step_ms", a, "ms", closed(0.1, 100.0),
                       "the pathlines' Runge-Kutta time step",
                       FLOWLENS_FIELD(quantification.pathlines.tracing.stepMs)));
  out.push_back(number(pathlines + "lumen_seed_spacing_mm", a, "mm", closed(0.0, 50.0),
                       "pathlines from the whole vessel, released at one time: seeds this far "
                       "apart (0: none; written as pathlines_lumen.vtp)",
                       FLOWLENS_FIELD(quantification.lumenSeedSpacingMm)));
  out.push_back(optionalNumber(pathlines + "lumen_release_ms", a, "ms", closed(0.0, 1e5),
                               "the frame of the vessel's highest mean speed",
                               "when the vessel's pathlines are released (trigger time)",
                               FLOWLENS_FIELD(quantification.lumenReleaseMs)));
  {
    ParameterSpec s =
        base("quantification.consistency.checks", Kind::List, a, "",
             "flow balances between planes: name, inlets and outlets (plane names); the net volume "
             "in must equal the volume out (none: the first plane against the others)");
    s.get = [](const CaseParameters& p) {
      json checks = json::array();
      for (const auto& c : p.quantification.consistencyChecks)
        checks.push_back({{"name", c.name}, {"inlets", c.inlets}, {"outlets", c.outlets}});
      return checks;
    };
    s.set = [](CaseParameters& p, const json& v) {
      p.quantification.consistencyChecks.clear();
      for (std::size_t i = 0; i < v.size(); ++i)
        p.quantification.consistencyChecks.push_back(consistencyCheckFromJson(v[i], i));
    };
    s.check = [](const CaseParameters& p) -> std::string {
      for (const auto& c : p.quantification.consistencyChecks)
        for (const auto* names : {&c.inlets, &c.outlets})
          for (const auto& name : *names)
            if (std::none_of(p.quantification.planes.begin(), p.quantification.planes.end(),
                             [&](const auto& plane) { return plane.name == name; }))
              return "check '" + c.name + "' names plane '" + name +
                     "', which is not among quantification.planes";
      return "";
    };
    out.push_back(s);
  }
  out.push_back(number("quantification.consistency.warning_fraction", a, "", closed(0.0, 1.0),
                       "a consistency check is flagged when its bias (out less in, over in, either "
                       "sign) exceeds this",
                       FLOWLENS_FIELD(quantification.consistencyWarningFraction)));
  out.push_back(number("quantification.blood.viscosity_mPa_s", a, "mPa s", closed(0.5, 20.0),
                       "blood's dynamic viscosity, for the wall shear stress and the relative "
                       "pressure",
                       FLOWLENS_FIELD(quantification.blood.viscosityMPaS)));
  out.push_back(number("quantification.blood.density_kg_per_m3", a, "kg/m^3", closed(900.0, 1200.0),
                       "blood's density, for the relative pressure",
                       FLOWLENS_FIELD(quantification.blood.densityKgM3)));
  const std::string wall = "quantification.wall_shear.";
  out.push_back(number(wall + "profile_depth_voxels", a, "voxels", closed(0.75, 10.0),
                       "how deep into the lumen the wall's velocity profile is fitted "
                       "(docs/methods/wall-shear-stress.md)",
                       FLOWLENS_FIELD(quantification.wallShear.profileDepthVoxels)));
  out.push_back(number(wall + "wall_search_voxels", a, "voxels", closed(0.0, 3.0),
                       "how far outside the segmented wall the no-slip wall may lie, found from "
                       "the flow (0: at the segmented wall)",
                       FLOWLENS_FIELD(quantification.wallShear.wallSearchVoxels)));
  out.push_back(number(wall + "plane_band_mm", a, "mm", closed(1.0, 100.0),
                       "each plane's wall region: the wall this far from the plane either side, "
                       "within the plane's radius of its centre",
                       FLOWLENS_FIELD(quantification.wallShearBandMm)));
  return out;
}

std::vector<ParameterSpec> makeSchema() {
  std::vector<ParameterSpec> all;
  for (auto part :
       {importParameters(), correctionParameters(), segmentationParameters(), analysisParameters()})
    all.insert(all.end(), part.begin(), part.end());
  all.push_back(cli(
      choice("last_stage", Stage::Correction, detail::kStageNames,
             "stop after this stage: correction, segmentation or all", FLOWLENS_FIELD(lastStage)),
      "last-stage"));
  return all;
}

#undef FLOWLENS_FIELD

}  // namespace

bool measuredOnResults(const std::string& key) {
  return key == kPlanesKey || key.rfind("quantification.pathlines.", 0) == 0 ||
         key.rfind("quantification.consistency.", 0) == 0 ||
         key.rfind("quantification.wall_shear.", 0) == 0 ||
         key.rfind("quantification.blood.", 0) == 0;
}

MeasurementPlaneParameters planeFromJson(const json& j, std::size_t index) {
  const std::string where = "[" + std::to_string(index) + "].";
  if (!j.is_object()) throw InputError("[" + std::to_string(index) + "]: must be an object");
  MeasurementPlaneParameters plane;
  plane.name = defaultPlaneName(index);
  auto vector = [&](const char* key, Eigen::Vector3d& v) {
    if (!j.contains(key)) return;
    const json& a = j.at(key);
    if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() ||
        !a[2].is_number())
      throw InputError(where + key + ": needs 3 numbers (L, P, S)");
    v = Eigen::Vector3d(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
    if (!v.allFinite()) throw InputError(where + key + ": needs finite numbers");
  };
  for (const auto& [key, value] : j.items()) {
    if (key != "name" && key != "centre_lps_mm" && key != "normal_lps" && key != "radius_mm" &&
        key != "lumen_contour_mm")
      throw InputError(where + key + ": is not a known parameter");
  }
  if (j.contains("name")) {
    if (!j.at("name").is_string()) throw InputError(where + "name: must be text");
    plane.name = j.at("name").get<std::string>();
  }
  vector("centre_lps_mm", plane.centreLpsMm);
  vector("normal_lps", plane.normalLps);
  if (j.contains("radius_mm")) {
    const json& r = j.at("radius_mm");
    if (!r.is_number() || !(r.get<double>() > 0.0) || !std::isfinite(r.get<double>()))
      throw InputError(where + "radius_mm: must be a positive number");
    plane.radiusMm = r.get<double>();
  }
  if (j.contains("lumen_contour_mm")) {
    const json& c = j.at("lumen_contour_mm");
    const std::string why = where + "lumen_contour_mm: needs 3 or more points [u, v] (mm)";
    if (!c.is_array() || c.size() < 3) throw InputError(why);
    for (const json& point : c) {
      if (!point.is_array() || point.size() != 2 || !point[0].is_number() || !point[1].is_number())
        throw InputError(why);
      plane.lumenContourMm.emplace_back(point[0].get<double>(), point[1].get<double>());
      if (!plane.lumenContourMm.back().allFinite())
        throw InputError(where + "lumen_contour_mm: needs finite numbers");
    }
  }
  if (!(plane.normalLps.norm() > 1e-9)) throw InputError(where + "normal_lps: must not be zero");
  // A normal that is already unit length is kept to the bit, so that parameters.json read back
  // gives the same file (normalising again can change the last digit).
  if (std::abs(plane.normalLps.norm() - 1.0) > 1e-12) plane.normalLps.normalize();
  return plane;
}

json toJson(const MeasurementPlaneParameters& p) {
  auto vector = [](const Eigen::Vector3d& v) { return json::array({v[0], v[1], v[2]}); };
  json plane = {{"name", p.name},
                {"centre_lps_mm", vector(p.centreLpsMm)},
                {"normal_lps", vector(p.normalLps)},
                {"radius_mm", p.radiusMm}};
  if (!p.lumenContourMm.empty()) {
    json contour = json::array();
    for (const auto& point : p.lumenContourMm) contour.push_back({point.x(), point.y()});
    plane["lumen_contour_mm"] = contour;
  }
  return plane;
}

json::json_pointer pointerOf(const std::string& key) {
  std::string path = "/" + key;
  for (char& c : path)
    if (c == '.') c = '/';
  return json::json_pointer(path);
}

namespace {

std::string defaultText(const ParameterSpec& s) {
  const json v = s.get(CaseParameters{});
  if (s.kind == Kind::Group) return v.is_null() ? "off" : "on";
  if (v.is_null()) return "null";
  if (v.is_number()) return formatNumber(v.get<double>());
  if (v.is_string()) return v.get<std::string>().empty() ? "\"\"" : v.get<std::string>();
  return v.dump();
}

std::string kindText(const ParameterSpec& s) {
  switch (s.kind) {
    case Kind::Number:
      return "number";
    case Kind::Integer:
      return "whole number";
    case Kind::Boolean:
      return "true or false";
    case Kind::Choice: {
      std::string text = "one of ";
      for (std::size_t i = 0; i < s.choices.size(); ++i) text += (i ? ", " : "") + s.choices[i];
      return text;
    }
    case Kind::Text:
      return "text";
    case Kind::List:
      return "list";
    case Kind::Group:
      return "group";
  }
  return "";
}

}  // namespace

std::string stageName(ParameterStage stage) {
  switch (stage) {
    case Stage::Correction:
      return "correction";
    case Stage::Segmentation:
      return "segmentation";
    case Stage::Analysis:
      return "analysis";
  }
  return "";
}

bool ParameterRange::contains(double v) const {
  const bool aboveLow = lowOpen ? v > low : v >= low;
  const bool belowHigh = highOpen ? v < high : v <= high;
  return aboveLow && belowHigh;
}

std::string ParameterRange::text() const {
  if (low == 0.0 && high == kInf) return lowOpen ? "positive" : "0 or more";
  if (low == -kInf && high == 0.0) return highOpen ? "negative" : "0 or less";
  if (high == kInf) return (lowOpen ? "above " : "at least ") + formatNumber(low);
  return (lowOpen ? "(" : "[") + formatNumber(low) + ", " + formatNumber(high) +
         (highOpen ? ")" : "]");
}

const std::vector<ParameterSpec>& parameterSchema() {
  static const std::vector<ParameterSpec> schema = makeSchema();
  return schema;
}

bool isWithinGroup(const std::string& key, const std::string& group) {
  return key.size() > group.size() && key.compare(0, group.size(), group) == 0 &&
         key[group.size()] == '.';
}

bool hasValue(const ParameterSpec& spec, const CaseParameters& p) {
  for (const auto& s : parameterSchema())
    if (s.kind == Kind::Group && isWithinGroup(spec.key, s.key) && s.get(p).is_null()) return false;
  return true;
}

const ParameterSpec& parameterSpec(const std::string& key) {
  for (const auto& s : parameterSchema())
    if (s.key == key) return s;
  throw std::logic_error("no parameter " + key);
}

void applyCliOption(const std::string& option, const std::string& text, json& root) {
  for (const auto& s : parameterSchema()) {
    if (s.cliOption != option) continue;
    if (s.fromCli) {
      s.fromCli(root, text);
      return;
    }
    json& target = root[pointerOf(s.key)];
    if (s.cliFlagValue) {
      target = *s.cliFlagValue;
    } else if (s.kind == Kind::Number || s.kind == Kind::Integer) {
      target = parseCliNumber(option, text);
    } else {
      target = text;  // a choice is checked with the JSON, naming the key and the choices
    }
    return;
  }
  throw std::logic_error("no parameter has the option --" + option);
}

std::vector<OptionSpec> parameterCommandOptions() {
  std::vector<OptionSpec> options;
  for (const auto& s : parameterSchema()) {
    if (s.cliOption.empty()) continue;
    if (s.cliFlagValue) {
      options.push_back(flagOption(s.cliOption, s.help));
      continue;
    }
    std::string hint = s.cliHint;
    if (hint.empty() && s.kind == Kind::Choice) {
      for (std::size_t i = 0; i < s.choices.size(); ++i) hint += (i ? "|" : "") + s.choices[i];
    } else if (hint.empty()) {
      hint = defaultText(s);
    }
    OptionSpec option = textOption(s.cliOption, hint, s.help);
    if (s.cliHint.empty()) option.unit = s.unit;  // a hint says its unit itself
    // The text's kind now; its range with the whole parameter set (parametersFromJson).
    option.check = [name = s.cliOption](const std::string& text) {
      json scratch = json::object();
      applyCliOption(name, text, scratch);
    };
    options.push_back(std::move(option));
  }
  return options;
}

std::string parameterTableMarkdown() {
  std::string out =
      "| key | type | unit | default | valid | reruns from | option | what it does |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : parameterSchema()) {
    std::string valid = s.range ? s.range->text() : "";
    if (!s.nullMeaning.empty())
      valid += (valid.empty() ? "" : "; ") + std::string("null: ") + s.nullMeaning;
    std::string option = s.cliOption.empty() ? "" : "`--" + s.cliOption + "`";
    out += "| `" + s.key + "` | " + kindText(s) + " | " + s.unit + " | " + defaultText(s) + " | " +
           valid + " | " +
           (measuredOnResults(s.key) ? "nothing (measured on the results)" : stageName(s.stage)) +
           " | " + option + " | " + s.help + " |\n";
  }
  return out;
}

}  // namespace flowlens::pipeline
