#include "flowlens/pipeline/CaseMetrics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "flowlens/io/JsonFile.h"

namespace flowlens::pipeline {
namespace {

using Json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The value at a JSON pointer, NaN when it is absent or not a number.
double at(const Json& m, const std::string& pointer) {
  const Json::json_pointer p(pointer);
  return m.contains(p) && m[p].is_number() ? m[p].get<double>() : kNaN;
}

std::vector<double> series(const Json& m, const std::string& pointer) {
  const Json::json_pointer p(pointer);
  std::vector<double> out;
  if (m.contains(p) && m[p].is_array())
    for (const auto& x : m[p])
      if (x.is_number()) out.push_back(x.get<double>());
  return out;
}

double largest(const std::vector<double>& v) {
  return v.empty() ? kNaN : *std::max_element(v.begin(), v.end());
}
double average(const std::vector<double>& v) {
  return v.empty() ? kNaN : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

// The primary vortex criterion's part of metrics.json.
std::string vortexPointer(const Json& m) {
  const Json::json_pointer p("/vortices/primary_criterion");
  return m.contains(p) && m[p].is_string() ? "/vortices/" + m[p].get<std::string>() : "";
}

struct Definition {
  const char* name;
  const char* meaning;
  std::function<double(const Json&)> value;
};

const std::vector<Definition>& caseDefinitions() {
  static const std::vector<Definition> definitions{
      {"vessel_volume_ml", "volume of the segmented vessels",
       [](const Json& m) { return at(m, "/vessel/vessel_volume_ml"); }},
      {"peak_velocity_cm_per_s",
       "peak velocity in the vessel over the cycle (a speed at least 4 neighbouring voxels reach)",
       [](const Json& m) { return largest(series(m, "/flow/peak_velocity_cm_per_s_per_frame")); }},
      {"kinetic_energy_peak_mJ", "largest kinetic energy in the vessel over the cycle",
       [](const Json& m) { return largest(series(m, "/flow/kinetic_energy_mJ_per_frame")); }},
      {"kinetic_energy_mean_mJ", "kinetic energy in the vessel, averaged over the cycle",
       [](const Json& m) { return average(series(m, "/flow/kinetic_energy_mJ_per_frame")); }},
      {"vortex_volume_peak_ml", "largest vortex volume of a frame (the primary criterion)",
       [](const Json& m) {
         return largest(series(m, vortexPointer(m) + "/vortex_volume_ml_per_frame"));
       }},
      {"vortex_volume_mean_ml", "vortex volume averaged over the cycle (the primary criterion)",
       [](const Json& m) {
         return average(series(m, vortexPointer(m) + "/vortex_volume_ml_per_frame"));
       }},
      {"vortex_tracks", "vortex regions tracked over the cycle (the primary criterion)",
       [](const Json& m) {
         const Json::json_pointer p(vortexPointer(m) + "/tracks");
         return vortexPointer(m).empty() || !m.contains(p) ? kNaN : double(m[p].size());
       }},
      {"vortex_persistence_fraction", "share of the cycle the longest-lived vortex lasts",
       [](const Json& m) {
         const Json::json_pointer p(vortexPointer(m) + "/tracks");
         if (vortexPointer(m).empty() || !m.contains(p)) return kNaN;
         double longest = 0.0;
         for (const auto& t : m[p])
           longest = std::max(longest, io::numberOr(t, "persistence_fraction", 0.0));
         return longest;
       }},
      {"wall_shear_stress_peak_pa",
       "median wall shear stress of the vessel wall in its peak frame (Pa)",
       [](const Json& m) { return at(m, "/wall_shear_stress/regions/0/peak_median_pa"); }},
      {"wall_shear_stress_time_averaged_pa",
       "median time-averaged wall shear stress (TAWSS) of the vessel wall (Pa)",
       [](const Json& m) { return at(m, "/wall_shear_stress/regions/0/time_averaged_median_pa"); }},
      {"oscillatory_shear_index", "median oscillatory shear index of the vessel wall (0 to 0.5)",
       [](const Json& m) {
         return at(m, "/wall_shear_stress/regions/0/oscillatory_shear_index_median");
       }},
      {"pulse_wave_velocity_m_per_s",
       "pulse wave velocity along the planes, by cross-correlation of their flow waveforms",
       [](const Json& m) {
         return at(m, "/pulse_wave_velocity/velocity_m_per_s/cross_correlation");
       }},
      {"pressure_drop_peak_mmHg",
       "largest peak pressure drop from one plane to the next (work-energy balance)",
       [](const Json& m) {
         const Json::json_pointer p("/relative_pressure/drops");
         if (!m.contains(p) || !m[p].is_array()) return kNaN;
         double largestDrop = kNaN;
         for (const auto& d : m[p]) {
           const double v = io::numberOr(d, "peak_drop_mmHg", kNaN);
           if (std::isfinite(v) && !(v <= largestDrop)) largestDrop = v;  // replaces the NaN
         }
         return largestDrop;
       }},
      {"velocity_noise_cm_per_s", "velocity noise measured in the static tissue",
       [](const Json& m) { return at(m, "/velocity_noise/measured_cm_per_s"); }},
      {"eddy_residual_rms_cm_per_s",
       "RMS of the static tissue's velocity after the eddy-current fit, mean of L, P, S",
       [](const Json& m) {
         return average({at(m, "/correction/eddy/residual_rms_cm_per_s/L"),
                         at(m, "/correction/eddy/residual_rms_cm_per_s/P"),
                         at(m, "/correction/eddy/residual_rms_cm_per_s/S")});
       }},
      {"unwrapped_voxel_components", "voxel components changed by phase unwrapping, all frames",
       [](const Json& m) {
         const auto v = series(m, "/correction/unwrap/changed_voxel_components_per_frame");
         return v.empty() ? kNaN : std::accumulate(v.begin(), v.end(), 0.0);
       }},
  };
  return definitions;
}

struct PlaneDefinition {
  const char* suffix;
  const char* key;  // in metrics.json's flow.planes entry
  const char* meaning;
};
constexpr PlaneDefinition kPlaneMetrics[] = {
    {"stroke_volume_ml", "stroke_volume_ml", "net volume through the plane over one cycle"},
    {"forward_volume_ml", "forward_volume_ml", "volume through the plane in the forward frames"},
    {"backward_volume_ml", "backward_volume_ml", "volume back through the plane"},
    {"peak_flow_rate_ml_per_s", "peak_flow_rate_ml_per_s", "largest forward flow rate"},
    {"peak_through_plane_velocity_cm_per_s", "peak_through_plane_velocity_cm_per_s",
     "peak forward velocity through the plane"},
    {"regurgitant_fraction", "regurgitant_fraction", "backward over forward volume"},
};

}  // namespace

std::vector<CaseMetric> caseMetrics(const Json& metrics) {
  std::vector<CaseMetric> out;
  for (const auto& d : caseDefinitions()) {
    const double v = d.value(metrics);
    out.push_back({d.name, std::isfinite(v) ? v : kNaN});
  }
  const Json::json_pointer planes("/flow/planes");
  if (metrics.contains(planes) && metrics[planes].is_array())
    for (const auto& plane : metrics[planes])
      for (const auto& d : kPlaneMetrics) {
        const Json v = plane.value(d.key, Json());
        out.push_back({"plane_" + io::textOr(plane, "name", "?") + "_" + d.suffix,
                       v.is_number() ? v.get<double>() : kNaN});
      }
  return out;
}

std::vector<std::string> caseMetricDescriptions() {
  std::vector<std::string> out;
  for (const auto& d : caseDefinitions()) out.push_back(std::string(d.name) + ": " + d.meaning);
  for (const auto& d : kPlaneMetrics)
    out.push_back(std::string("plane_NAME_") + d.suffix + ": " + d.meaning);
  return out;
}

}  // namespace flowlens::pipeline
