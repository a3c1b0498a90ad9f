#include "flowlens/io/StudyJson.h"

#include <cmath>

namespace flowlens::io {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

// Replaces every NaN or infinite number below `value` by null and collects its JSON pointer.
void nullNonFinite(nlohmann::json& value, const nlohmann::json::json_pointer& at,
                   std::vector<std::string>& paths) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    value = nullptr;
    paths.push_back(at.to_string());
  } else if (value.is_object()) {
    for (auto& [key, member] : value.items()) nullNonFinite(member, at / key, paths);
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) nullNonFinite(value[i], at / i, paths);
  }
}

}  // namespace

std::string jsonText(const nlohmann::json& json) {
  nlohmann::json out = json;
  std::vector<std::string> paths;
  nullNonFinite(out, nlohmann::json::json_pointer(), paths);
  if (!paths.empty() && out.is_object()) out[kNonFiniteNumbersKey] = paths;
  return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

nlohmann::json geometryToJson(const VolumeGeometry& g) {
  nlohmann::json direction = nlohmann::json::array();
  for (int c = 0; c < 3; ++c) {
    direction.push_back(vec(g.direction.col(c)));
  }
  return {{"frame", "LPS"},
          {"size_ijk", {g.size[0], g.size[1], g.size[2]}},
          {"spacing_mm", vec(g.spacingMm)},
          {"origin_lps_mm", vec(g.originLps)},
          {"direction_columns_lps", direction}};
}

nlohmann::json studyToJson(const FlowSeries& s) {
  nlohmann::json encoding = nlohmann::json::array();
  for (const auto& axis : s.encoding) {
    encoding.push_back(
        {{"direction_lps", vec(axis.directionLps)}, {"venc_cm_per_s", axis.vencCmS}});
  }
  return {{"format", "FlowLens study"},
          {"units",
           {{"velocity", "cm/s along patient L, P, S"},
            {"length", "mm"},
            {"time", "ms"},
            {"magnitude", "scanner units"}}},
          {"geometry", geometryToJson(s.geometry)},
          {"frame_count", s.frameCount()},
          {"trigger_times_ms", s.triggerTimesMs},
          {"encoding", encoding},
          {"patient",
           {{"name", s.patient.name},
            {"id", s.patient.id},
            {"birth_date", s.patient.birthDate},
            {"sex", s.patient.sex}}},
          {"study",
           {{"study_instance_uid", s.study.studyInstanceUid},
            {"study_date", s.study.studyDate},
            {"description", s.study.studyDescription},
            {"frame_of_reference_uid", s.study.frameOfReferenceUid},
            {"manufacturer", s.study.manufacturer},
            {"model", s.study.modelName},
            {"field_strength_t", s.study.fieldStrengthT}}},
          {"provenance",
           {{"source", s.provenance.source},
            {"vendor_style", s.provenance.vendorStyle},
            {"series_instance_uids", s.provenance.seriesInstanceUids},
            {"series_descriptions", s.provenance.seriesDescriptions},
            {"file_count", s.provenance.fileCount},
            {"software", s.provenance.software},
            {"notes", s.provenance.notes}}}};
}

}  // namespace flowlens::io
