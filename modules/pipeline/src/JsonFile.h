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

}  // namespace flowlens::pipeline::detail
