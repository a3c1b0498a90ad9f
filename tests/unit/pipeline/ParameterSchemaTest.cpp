// The parameter schema drives the JSON checks and the command-line options: every range is
// enforced at its edges, every option changes its parameter, and the options that do more
// than set one key do what their help says.

#include <gtest/gtest.h>

#include <cmath>

#include "flowlens/core/Error.h"
#include "flowlens/pipeline/ParameterSchema.h"

using namespace flowlens;
using namespace flowlens::pipeline;
using nlohmann::json;

namespace {

// The parameters with `key` set to `value` on top of the defaults ("" : accepted), else the error.
std::string errorWith(const std::string& key, const json& value) {
  json j = json::object();
  j[pointerOf(key)] = value;
  try {
    parametersFromJson(j, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A value inside the range, away from the default when the range allows.
double insideValue(const ParameterSpec& s, double fallback) {
  const auto& r = *s.range;
  double v = std::isfinite(r.high) && std::isfinite(r.low) ? 0.5 * (r.low + r.high)
             : std::isfinite(r.low)                        ? r.low + 1.0
                                                           : r.high - 1.0;
  if (s.kind == ParameterKind::Integer) v = std::ceil(v);
  return r.contains(v) ? v : fallback;
}

}  // namespace

TEST(ParameterSchema, KeysAreUniqueAndDefaultsAreValid) {
  std::set<std::string> keys, options;
  const CaseParameters defaults;
  for (const auto& s : parameterSchema()) {
    EXPECT_TRUE(keys.insert(s.key).second) << s.key << " twice";
    if (!s.cliOption.empty()) {
      EXPECT_TRUE(options.insert(s.cliOption).second) << s.cliOption;
    }
    EXPECT_FALSE(s.help.empty()) << s.key;
    const json v = s.get(defaults);
    if (s.range && !v.is_null()) {
      EXPECT_TRUE(s.range->contains(v.get<double>())) << s.key;
    }
    if (s.kind == ParameterKind::Choice) {
      EXPECT_NE(std::find(s.choices.begin(), s.choices.end(), v.get<std::string>()),
                s.choices.end())
          << s.key;
    }
  }
  EXPECT_EQ(errorWith("filter.method", "none"), "");
}

TEST(ParameterSchema, EveryRangeIsEnforcedAtItsEdges) {
  int checked = 0;
  for (const auto& s : parameterSchema()) {
    if (!s.range) continue;
    const auto& r = *s.range;
    // The smallest step that leaves the range at an edge: one for whole numbers.
    auto stepAt = [&](double edge) {
      return s.kind == ParameterKind::Integer ? 1.0 : 1e-9 * std::max(1.0, std::abs(edge));
    };
    for (const auto& [edge, open, outward] :
         {std::tuple{r.low, r.lowOpen, -1.0}, std::tuple{r.high, r.highOpen, 1.0}}) {
      if (!std::isfinite(edge)) continue;
      const double outside = open ? edge : edge + outward * stepAt(edge);
      const double inside = open ? edge - outward * stepAt(edge) : edge;
      const std::string refused = errorWith(s.key, outside);
      EXPECT_NE(refused.find("'" + s.key + "'"), std::string::npos)
          << s.key << " = " << outside << " accepted";
      // An inside edge is accepted, unless a condition across parameters forbids it with the
      // defaults (seed 0 puts the default extent above it): then the error is that condition's.
      const std::string accepted = errorWith(s.key, inside);
      bool fromCondition = false;
      for (const auto& other : parameterSchema())
        if (other.check && accepted.find("'" + other.key + "' ") != std::string::npos) {
          CaseParameters p;
          s.set(p, inside);
          fromCondition =
              other.check(p) != "" && accepted.find(other.check(p)) != std::string::npos;
        }
      EXPECT_TRUE(accepted.empty() || fromCondition)
          << s.key << " = " << inside << ": " << accepted;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

TEST(ParameterSchema, ConditionsOnOtherParametersAreChecked) {
  EXPECT_NE(errorWith("vortices.extent_fraction", 0.35).find("seed_fraction"), std::string::npos);
  json j = {{"segmentation", {{"threshold", "fraction-of-max"}, {"threshold_parameter", 1.5}}}};
  EXPECT_THROW(parametersFromJson(j, "test"), InputError);
  j["segmentation"]["threshold_parameter"] = 0.4;
  EXPECT_EQ(parametersFromJson(j, "test").segmentation.parameter, 0.4);
  EXPECT_NE(errorWith("segmentation.coherent_flow_factor", 1.0).find("2.5"), std::string::npos);
  EXPECT_NE(errorWith("import.permute_lps", json::array({"L", "L", "S"})).find("each once"),
            std::string::npos);
  EXPECT_NE(errorWith("import.venc_override_cm_s", json::array({100.0, 120.0})).find("0, 1 or 3"),
            std::string::npos);
  // The range --venc takes: a parameter file cannot give a VENC the command line refuses.
  for (double venc : {0.05, 20000.0})
    EXPECT_NE(errorWith("import.venc_override_cm_s", json::array({venc})).find("0.1 to 10000 cm/s"),
              std::string::npos)
        << venc;
}

TEST(ParameterSchema, EveryOptionChangesItsParameter) {
  const CaseParameters defaults;
  for (const auto& s : parameterSchema()) {
    if (s.cliOption.empty()) continue;
    std::string text;
    if (s.cliOption == "plane") {
      text = "1,2,3,0,0,1,12";
    } else if (s.cliOption == "pod-modes") {
      text = "5";
    } else if (s.cliOption == "eddy-order") {
      text = "2";
    } else if (s.kind == ParameterKind::Choice) {
      for (const auto& c : s.choices)
        if (c != s.get(defaults).get<std::string>()) text = c;
    } else if (s.range) {
      const json d = s.get(defaults);
      const double v = insideValue(s, d.is_null() ? 1.0 : d.get<double>());
      std::ostringstream out;
      out.precision(17);
      out << v;
      text = out.str();
    }
    json j = json::object();
    applyCliOption(s.cliOption, text, j);
    CaseParameters p;
    // extent <= seed: raise the seed with the extent.
    if (s.cliOption == "extent-fraction") applyCliOption("seed-fraction", "0.9", j);
    ASSERT_NO_THROW(p = parametersFromJson(j, "options")) << "--" << s.cliOption << " " << text;
    EXPECT_NE(s.get(p), s.get(defaults))
        << "--" << s.cliOption << " " << text << " changed nothing";
    // A plain value option sets exactly the value given.
    if (!s.fromCli && !s.cliFlagValue && s.range) {
      EXPECT_DOUBLE_EQ(s.get(p).get<double>(), std::stod(text)) << "--" << s.cliOption;
    }
  }
}

TEST(ParameterSchema, OptionsThatDoMoreThanSetOneKey) {
  auto parse = [](std::vector<std::pair<std::string, std::string>> options) {
    json j = json::object();
    for (const auto& [option, text] : options) applyCliOption(option, text, j);
    return parametersFromJson(j, "options");
  };
  // --no-robust keeps the correction on (it once switched it off); after --eddy-order -1 it
  // has nothing to change.
  const CaseParameters plain = parse({{"no-robust", ""}});
  ASSERT_TRUE(plain.correction.eddy.has_value());
  EXPECT_FALSE(plain.correction.eddy->robust);
  EXPECT_FALSE(parse({{"eddy-order", "-1"}, {"no-robust", ""}}).correction.eddy.has_value());
  EXPECT_EQ(parse({{"pod-modes", "4"}}).filter.podModes, analysis::PodModeRule::Count);
  EXPECT_EQ(parse({{"pod-modes", "4"}}).filter.podModeCount, 4);
  EXPECT_EQ(parse({{"pod-energy", "0.8"}}).filter.podModes, analysis::PodModeRule::Energy);
  const auto planes = parse({{"plane", "1,2,3,0,0,2,12"}}).quantification.planes;
  ASSERT_EQ(planes.size(), 1u);
  EXPECT_DOUBLE_EQ(planes[0].normalLps.z(), 1.0);
  EXPECT_DOUBLE_EQ(planes[0].radiusMm, 12.0);
  EXPECT_THROW(parse({{"temporal-weight", "two"}}), InputError);
  EXPECT_THROW(parse({{"plane", "1,2,3"}}), InputError);
  EXPECT_THROW(parse({{"derivative-sigma", "nan"}}), InputError);
}
