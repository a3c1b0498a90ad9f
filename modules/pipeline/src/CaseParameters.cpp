// parameters.json written and read through the parameter schema (ParameterSchema.cpp), which
// holds every key, kind, range and check; this file only walks it.

#include "flowlens/pipeline/CaseParameters.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "EnumNames.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/JsonFile.h"
#include "flowlens/pipeline/ParameterSchema.h"

namespace flowlens::pipeline {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "FlowLens process parameters";
// 2: vortices.min_region_voxels and residual_vorticity_time_window_ms replace version 1's
// min_region_volume_ml and residual_vorticity_time_average (issue 33). 3: blood's viscosity is
// quantification.blood's, not quantification.wall_shear's (the relative pressure shares it).
// Version 1 and 2 files are read.
constexpr int kVersion = 3;

// A version 1 file in version 2's keys: the time average's switch becomes the window (off: 0,
// on: the default); the minimum region volume in ml has no exact voxel count without the study's
// grid, so the default voxel count replaces it.
json fromVersion1(json j) {
  if (!j.contains("vortices") || !j["vortices"].is_object()) return j;
  auto& v = j["vortices"];
  if (v.contains("residual_vorticity_time_average")) {
    if (v["residual_vorticity_time_average"] == false) v["residual_vorticity_time_window_ms"] = 0.0;
    v.erase("residual_vorticity_time_average");
  }
  v.erase("min_region_volume_ml");
  return j;
}

// A version 2 file in version 3's keys.
json fromVersion2(json j) {
  if (!j.contains("quantification") || !j["quantification"].is_object()) return j;
  auto& q = j["quantification"];
  if (q.contains("wall_shear") && q["wall_shear"].is_object() &&
      q["wall_shear"].contains("viscosity_mPa_s")) {
    q["blood"]["viscosity_mPa_s"] = q["wall_shear"]["viscosity_mPa_s"];
    q["wall_shear"].erase("viscosity_mPa_s");
  }
  return j;
}

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& why) {
  throw InputError(source + ": parameter '" + key + "' " + why);
}

// Every key of `object` (at `prefix`) is a parameter, or an object on the way to one.
void checkKnownKeys(const json& object, const std::string& prefix, const std::string& source) {
  for (const auto& [name, value] : object.items()) {
    const std::string key = prefix + name;
    if (prefix.empty() && (key == "format" || key == "version")) continue;
    bool isParameter = false, leadsToOne = false, isGroup = false;
    for (const auto& s : parameterSchema()) {
      if (s.key == key) {
        isParameter = true;
        isGroup = s.kind == ParameterKind::Group;
      }
      if (isWithinGroup(s.key, key)) leadsToOne = true;
    }
    if (isParameter && !(isGroup && value.is_object())) continue;
    if (!isParameter && !leadsToOne) fail(source, key, "is not a known parameter");
    if (value.is_null()) continue;
    if (!value.is_object()) fail(source, key, "must be an object");
    checkKnownKeys(value, key + ".", source);
  }
}

// The JSON kind the parameter needs; "" when `v` has it.
std::string kindProblem(const ParameterSpec& s, const json& v) {
  switch (s.kind) {
    case ParameterKind::Number:
      if (!v.is_number()) return "has the wrong type (a number is needed)";
      if (!std::isfinite(v.get<double>())) return "must be a finite number";
      return "";
    case ParameterKind::Integer: {
      const double d = v.is_number() ? v.get<double>() : NAN;
      // 2.7 would otherwise become 2, and 1e300 an undefined conversion.
      if (!v.is_number() || d != std::floor(d) ||
          d < static_cast<double>(std::numeric_limits<int>::min()) ||
          d > static_cast<double>(std::numeric_limits<int>::max()))
        return "must be a whole number";
      return "";
    }
    case ParameterKind::Boolean:
      return v.is_boolean() ? "" : "has the wrong type (true or false)";
    case ParameterKind::Choice:
    case ParameterKind::Text:
      return v.is_string() ? "" : "has the wrong type (text is needed)";
    case ParameterKind::List:
      return v.is_array() ? "" : "must be a list";
    case ParameterKind::Group:
      return v.is_object() ? "" : "must be an object";
  }
  return "";
}

}  // namespace

std::string defaultPlaneName(std::size_t index) { return "plane" + std::to_string(index + 1); }

std::string lastStageName(LastStage stage) { return detail::nameOf(detail::kStageNames, stage); }
LastStage parseLastStage(const std::string& name) {
  return detail::parseName(detail::kStageNames, name, "last stage");
}
analysis::FilterMethod parseFilterMethod(const std::string& name) {
  return detail::parseName(detail::kFilterNames, name, "filter method");
}

nlohmann::json toJson(const CaseParameters& p) {
  json j = {{"format", kFormat}, {"version", kVersion}};
  for (const auto& s : parameterSchema()) {
    if (!hasValue(s, p)) continue;
    const json value = s.get(p);
    if (s.kind == ParameterKind::Group && !value.is_null()) continue;  // its members fill it
    j[pointerOf(s.key)] = value;
  }
  return j;
}

nlohmann::json sectionJson(const CaseParameters& p, const std::string& section) {
  const json j = toJson(p);
  if (!j.contains(section) || section == "format" || section == "version")
    throw std::logic_error("no parameter section " + section);
  return j.at(section);
}

CaseParameters parametersFromJson(const nlohmann::json& given, const std::string& source) {
  if (!given.is_object()) throw InputError(source + ": the parameters must be a JSON object");
  if (given.contains("format") && given.at("format") != kFormat)
    fail(source, "format", std::string("must be \"") + kFormat + "\"");
  const json version = given.value("version", json(kVersion));
  if (version != 1 && version != 2 && version != kVersion)
    fail(source, "version", "must be 1, 2 or " + std::to_string(kVersion));
  const json j = version == 1   ? fromVersion2(fromVersion1(given))
                 : version == 2 ? fromVersion2(given)
                                : given;
  checkKnownKeys(j, "", source);
  CaseParameters p;
  for (const auto& s : parameterSchema()) {
    const auto pointer = pointerOf(s.key);
    if (!hasValue(s, p) || !j.contains(pointer)) continue;
    const json& v = j.at(pointer);
    if (v.is_null() && s.nullMeaning.empty()) continue;  // null: the default
    if (!v.is_null()) {
      const std::string problem = kindProblem(s, v);
      if (!problem.empty()) fail(source, s.key, problem);
      if (s.range && !s.range->contains(v.get<double>())) {
        const std::string range = s.range->text();
        const bool interval = range[0] == '(' || range[0] == '[';
        fail(source, s.key,
             "must be " + std::string(interval ? "in " : "") + range +
                 (s.nullMeaning.empty() ? "" : " (null: " + s.nullMeaning + ")"));
      }
    }
    try {
      s.set(p, v);
    } catch (const InputError& e) {
      // A list's item is named by its index: "[2].radius_mm: must be positive".
      std::string why = e.what(), key = s.key;
      if (why[0] == '[' && why.find(": ") != std::string::npos) {
        key += why.substr(0, why.find(": "));
        why = why.substr(why.find(": ") + 2);
      }
      fail(source, key, why);
    }
  }
  for (const auto& s : parameterSchema()) {
    if (!s.check || !hasValue(s, p)) continue;
    const std::string problem = s.check(p);
    if (!problem.empty()) fail(source, s.key, problem);
  }
  return p;
}

nlohmann::json readParameterFile(const std::string& file) {
  // A parameter file is a few kilobytes; 1 MiB leaves room for any formatting.
  const nlohmann::json j = io::readJsonFile(file, 1 << 20, "parameter file");
  if (!j.is_object())
    throw InputError("parameter file " + file + " must hold a JSON object, not " +
                     std::string(j.type_name()));
  return j;
}

}  // namespace flowlens::pipeline
