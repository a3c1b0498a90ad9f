#include "flowlens/cutaway/CutawayFile.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"

namespace flowlens::cutaway {
namespace {

using Json = nlohmann::ordered_json;

Json vector3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }
Json cells(const std::array<int, 3>& v) { return Json::array({v[0], v[1], v[2]}); }

Eigen::Vector3d readVector3(const Json& object, const char* key, const std::string& where) {
  // mm within a float's reach: the renderer draws in single precision.
  const std::string wrong = where + ": '" + key + "' must be three numbers of at most 1e7 mm";
  if (!object.contains(key) || !object[key].is_array() || object[key].size() != 3)
    throw InputError(wrong);
  Eigen::Vector3d v;
  for (int a = 0; a < 3; ++a) {
    if (!object[key][a].is_number() || !(std::abs(object[key][a].get<double>()) <= 1e7))
      throw InputError(wrong);
    v[a] = object[key][a].get<double>();
  }
  return v;
}

}  // namespace

const std::string kCutawayFileSignature = "{\n  \"format\": \"flowlens-cutaways\"";

void writeCutawayFile(const std::filesystem::path& file, const CutawayFile& cutaways) {
  Json out;
  out["format"] = "flowlens-cutaways";
  out["version"] = 1;
  out["frame"] = "LPS, mm";
  out["primitives"] = Json::array();
  for (std::size_t i = 0; i < cutaways.primitives.size(); ++i) {
    const auto& p = cutaways.primitives[i];
    Json primitive{{"shape", cutShapeName(p.shape)},
                   {"centre_lps_mm", vector3(p.centreLps)},
                   {"half_size_mm", vector3(p.halfSizeMm)}};
    if (cutaways.search && i < cutaways.search->configuration.size()) {
      primitive["grid_low"] = cells(cutaways.search->configuration[i].low);
      primitive["grid_high"] = cells(cutaways.search->configuration[i].high);
    }
    out["primitives"].push_back(primitive);
  }
  if (cutaways.search) {
    const auto& s = *cutaways.search;
    out["search"] = {{"method", "simulated annealing (thesis 3.2, Table 2 defaults)"},
                     {"grid_low_lps_mm", vector3(s.grid.lowLps)},
                     {"grid_high_lps_mm", vector3(s.grid.highLps)},
                     {"grid_cells", s.grid.cells},
                     {"objective", s.objective},
                     {"evaluations", s.evaluations},
                     {"seed", s.seed}};
  }
  writeTextFileAtomically(file, out.dump(2) + "\n");
}

CutawayFile readCutawayFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot be read");
  Json json;
  try {
    json = Json::parse(in);
  } catch (const Json::exception& e) {  // a syntax error, or a number no double holds
    throw InputError(file.string() + ": not JSON that can be read (" + e.what() + ")");
  }
  if (!json.is_object() || !json.contains("primitives") || !json["primitives"].is_array())
    throw InputError(file.string() + ": needs a 'primitives' array");
  CutawayFile out;
  for (std::size_t i = 0; i < json["primitives"].size(); ++i) {
    const Json& p = json["primitives"][i];
    const std::string where = file.string() + ", primitive " + std::to_string(i + 1);
    if (!p.is_object() || !p.contains("shape") || !p["shape"].is_string())
      throw InputError(where + ": needs a 'shape' (cuboid, sphere or cylinder)");
    PlacedPrimitive placed;
    try {
      placed.shape = parseCutShape(p["shape"].get<std::string>());
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
    if (placed.shape == CutShape::HalfSpace)
      throw InputError(where + ": a cutaway file holds cuboids, spheres and cylinders");
    placed.centreLps = readVector3(p, "centre_lps_mm", where);
    placed.halfSizeMm = readVector3(p, "half_size_mm", where);
    if (!(placed.halfSizeMm.minCoeff() >= 1e-3))
      throw InputError(where + ": 'half_size_mm' must be at least 0.001 mm");
    out.primitives.push_back(placed);
  }
  return out;
}

}  // namespace flowlens::cutaway
