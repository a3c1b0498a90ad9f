#include "flowlens/review/SessionCutaways.h"

#include <cmath>

#include "flowlens/core/Error.h"

namespace flowlens::review {
namespace {

using Json = nlohmann::json;

[[noreturn]] void fail(const std::string& key, const std::string& why) {
  throw InputError("cutaways." + key + " " + why);
}

template <typename Vector>
Json numbers(const Vector& v, int n) {
  Json out = Json::array();
  for (int i = 0; i < n; ++i) out.push_back(v[i]);
  return out;
}

// `n` finite numbers at `key` of `j`.
std::vector<double> numbersAt(const Json& j, const std::string& key, std::size_t n,
                              const std::string& where) {
  if (!j.contains(key) || !j.at(key).is_array() || j.at(key).size() != n)
    fail(where + key, "needs " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const Json& v : j.at(key)) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      fail(where + key, "needs finite numbers");
    out.push_back(v.get<double>());
  }
  return out;
}

CutShape shapeAt(const Json& j, const std::string& where) {
  if (!j.contains("shape") || !j.at("shape").is_string()) fail(where + "shape", "must be text");
  try {
    return parseCutShape(j.at("shape").get<std::string>());
  } catch (const InputError& e) {
    fail(where + "shape", e.what());
  }
}

}  // namespace

Json toJson(const SessionCutaways& c) {
  Json manual = Json::array();
  for (const auto& m : c.manual) {
    Json axes = Json::array();
    for (int a = 0; a < 3; ++a) axes.push_back(numbers(m.axesLps[a], 3));
    manual.push_back({{"shape", cutShapeName(m.shape)},
                      {"centre_lps_mm", numbers(m.centreLps, 3)},
                      {"axes_lps", axes},
                      {"half_size_mm", numbers(m.halfSizeMm, 3)}});
  }
  Json found = nullptr;
  if (c.found) {
    Json primitives = Json::array();
    for (const auto& p : c.found->configuration)
      primitives.push_back({{"shape", cutShapeName(p.shape)},
                            {"low_cells", numbers(p.low, 3)},
                            {"high_cells", numbers(p.high, 3)}});
    found = {{"grid",
              {{"low_lps_mm", numbers(c.found->grid.lowLps, 3)},
               {"high_lps_mm", numbers(c.found->grid.highLps, 3)},
               {"cells", c.found->grid.cells}}},
             {"primitives", primitives}};
  }
  return {{"manual", manual}, {"found", found}, {"automatic", c.automatic}};
}

SessionCutaways sessionCutawaysFromJson(const Json& j) {
  if (!j.is_object()) throw InputError("cutaways must be an object");
  SessionCutaways c;
  if (j.contains("automatic")) {
    if (!j.at("automatic").is_boolean()) fail("automatic", "must be true or false");
    c.automatic = j.at("automatic").get<bool>();
  }
  if (j.contains("manual")) {
    if (!j.at("manual").is_array()) fail("manual", "must be a list");
    for (std::size_t i = 0; i < j.at("manual").size(); ++i) {
      const Json& m = j.at("manual")[i];
      const std::string where = "manual[" + std::to_string(i) + "].";
      render::Cutaway cut;
      cut.shape = shapeAt(m, where);
      const auto centre = numbersAt(m, "centre_lps_mm", 3, where);
      const auto half = numbersAt(m, "half_size_mm", 3, where);
      for (int a = 0; a < 3; ++a) {
        cut.centreLps[a] = static_cast<float>(centre[a]);
        cut.halfSizeMm[a] = static_cast<float>(half[a]);
        if (!(half[a] >= 0.0)) fail(where + "half_size_mm", "must not be negative");
      }
      if (!m.contains("axes_lps") || !m.at("axes_lps").is_array() || m.at("axes_lps").size() != 3)
        fail(where + "axes_lps", "needs 3 axes of 3 numbers");
      for (int a = 0; a < 3; ++a) {
        const auto axis = numbersAt(Json{{"axis", m.at("axes_lps")[a]}}, "axis", 3, where);
        cut.axesLps[a] = glm::vec3(axis[0], axis[1], axis[2]);
      }
      c.manual.push_back(cut);
    }
  }
  if (j.contains("found") && !j.at("found").is_null()) {
    const Json& f = j.at("found");
    if (!f.is_object() || !f.contains("grid") || !f.contains("primitives") ||
        !f.at("primitives").is_array())
      fail("found", "needs a grid and a list of primitives");
    SessionCutaways::Found found;
    const Json& g = f.at("grid");
    const auto low = numbersAt(g, "low_lps_mm", 3, "found.grid.");
    const auto high = numbersAt(g, "high_lps_mm", 3, "found.grid.");
    found.grid.lowLps = Eigen::Vector3d(low[0], low[1], low[2]);
    found.grid.highLps = Eigen::Vector3d(high[0], high[1], high[2]);
    if (!g.contains("cells") || !g.at("cells").is_number_integer() || g.at("cells").get<int>() < 1)
      fail("found.grid.cells", "must be a positive whole number");
    found.grid.cells = g.at("cells").get<int>();
    for (std::size_t i = 0; i < f.at("primitives").size(); ++i) {
      const Json& p = f.at("primitives")[i];
      const std::string where = "found.primitives[" + std::to_string(i) + "].";
      cutaway::GridPrimitive primitive;
      primitive.shape = shapeAt(p, where);
      const auto from = numbersAt(p, "low_cells", 3, where);
      const auto to = numbersAt(p, "high_cells", 3, where);
      for (int a = 0; a < 3; ++a) {
        primitive.low[a] = static_cast<int>(from[a]);
        primitive.high[a] = static_cast<int>(to[a]);
        if (primitive.low[a] < 0 || primitive.low[a] >= primitive.high[a] ||
            primitive.high[a] > found.grid.cells)
          fail(where + "low_cells", "must lie on the grid, below high_cells");
      }
      found.configuration.push_back(primitive);
    }
    c.found = found;
  }
  return c;
}

}  // namespace flowlens::review
