#pragma once
// A JSON file read whole; InputError naming the file when it cannot be read or parsed.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "flowlens/core/Error.h"

namespace flowlens::io {

// A regular file of at most `maxBytes` (a FIFO or device would block the read or never end it,
// and an 80 MB parameter file is not one), without NUL bytes: nlohmann's parser takes a NUL for
// the end of the text, so "{}" followed by megabytes of zeros would read as an empty object.
// `kind` ("parameter file") starts each message when given.
inline nlohmann::json readJsonFile(const std::filesystem::path& file,
                                   std::uintmax_t maxBytes = std::uintmax_t{256} << 20,
                                   const std::string& kind = "") {
  const std::string name = (kind.empty() ? "" : kind + " ") + file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(
        name + (std::filesystem::exists(file, ec) ? " is not a regular file" : " does not exist"));
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec || size > maxBytes)
    throw InputError(name + " holds " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(maxBytes) + " a JSON file of this kind may");
  std::ifstream in(file, std::ios::binary);
  std::string text(size, '\0');
  if (!in || !in.read(text.data(), static_cast<std::streamsize>(size)))
    throw InputError("cannot read " + name);
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw InputError(name + " is not JSON text: a NUL byte at offset " + std::to_string(nul));
  // The last key read, for errors such as a number out of range, which give no position.
  std::string lastKey;
  const auto trackKeys = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    if (event == nlohmann::json::parse_event_t::key) lastKey = parsed.get<std::string>();
    return true;
  };
  try {
    return nlohmann::json::parse(text, trackKeys);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name + " is not valid JSON: " + e.what() +
                     (lastKey.empty() ? "" : " (at or after key '" + lastKey + "')"));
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

}  // namespace flowlens::io
