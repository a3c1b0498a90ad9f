#pragma once
// Internal: a JSON file read whole; InputError naming the file when it cannot be read or parsed.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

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

}  // namespace flowlens::pipeline::detail
