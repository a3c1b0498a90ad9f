#pragma once
// Internal: a JSON file read whole; InputError naming the file when it cannot be read or parsed.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "flowlens/core/Error.h"

namespace flowlens::pipeline::detail {

inline nlohmann::json readJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read " + file.string());
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + " is not valid JSON: " + e.what());
  }
}

// object[key] when it is a number (a string), else `fallback`: metrics.json writes NaN as null,
// and nlohmann's value() throws on a null it cannot convert.
inline double numberOr(const nlohmann::json& object, const char* key, double fallback) {
  return object.is_object() && object.contains(key) && object[key].is_number()
             ? object[key].get<double>()
             : fallback;
}
inline std::string textOr(const nlohmann::json& object, const char* key,
                          const std::string& fallback) {
  return object.is_object() && object.contains(key) && object[key].is_string()
             ? object[key].get<std::string>()
             : fallback;
}

// Every leaf of a JSON object by its dotted key ("vortices.seed_fraction"), in key order; an
// empty object is a leaf.
inline std::vector<std::pair<std::string, nlohmann::json>> flattenedJson(
    const nlohmann::json& j, const std::string& key = "") {
  if (!j.is_object() || j.empty()) return {{key, j}};
  std::vector<std::pair<std::string, nlohmann::json>> out;
  for (const auto& [k, v] : j.items())
    for (auto& leaf : flattenedJson(v, key.empty() ? k : key + "." + k)) out.push_back(leaf);
  return out;
}

}  // namespace flowlens::pipeline::detail
