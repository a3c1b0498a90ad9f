#include "flowlens/report/CaseReport.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <numeric>

#include "PlanesPicture.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/JsonFile.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/report/SvgPlot.h"
#include "flowlens/review/PatientBanner.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace flowlens::report {
namespace {

// The value at a JSON pointer, or null.
Json at(const Json& j, const std::string& pointer) {
  const Json::json_pointer p(pointer);
  return j.contains(p) ? j[p] : Json();
}

std::string number(const Json& v, int digits = 1) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) return "not available";
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, v.get<double>());
  return text;
}

std::string text(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "not available";
  return v.dump();
}

std::vector<double> numbers(const Json& v) {
  std::vector<double> out;
  if (v.is_array())
    for (const auto& x : v) out.push_back(x.is_number() ? x.get<double>() : std::nan(""));
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 |
                       (unsigned char)bytes[i + 2];
    for (int s : {18, 12, 6, 0}) out += alphabet[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 |
                       (i + 1 < bytes.size() ? (unsigned char)bytes[i + 1] << 8 : 0u);
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// A section's HTML, built row by row.
class Html {
 public:
  void heading(const std::string& title, const std::string& note = "") {
    closeTable();
    html_ += "<h2>" + htmlEscaped(title) +
             (note.empty() ? "" : " <span class=\"research\">" + htmlEscaped(note) + "</span>") +
             "</h2>\n";
  }
  void row(const std::string& label, const std::string& value) {
    if (!inTable_) html_ += "<table>\n", inTable_ = true;
    html_ += "<tr><th>" + htmlEscaped(label) + "</th><td>" + htmlEscaped(value) + "</td></tr>\n";
  }
  void paragraph(const std::string& text) {
    closeTable();
    html_ += "<p>" + htmlEscaped(text) + "</p>\n";
  }
  void raw(const std::string& html) {
    closeTable();
    html_ += html + "\n";
  }
  std::string done() {
    closeTable();
    return html_;
  }

 private:
  void closeTable() {
    if (inTable_) html_ += "</table>\n", inTable_ = false;
  }
  std::string html_;
  bool inTable_ = false;
};

std::string todayUtc() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return text;
}

// A row only for a value the study has: a reader is not shown empty or raw fields.
void rowIfKnown(Html& h, const std::string& label, const std::string& value) {
  if (!value.empty()) h.row(label, value);
}

std::string textOrEmpty(const Json& v) { return v.is_string() ? v.get<std::string>() : ""; }

void studySection(Html& h, const Json& study, const Json& metrics, const Json& parameters,
                  bool anonymise) {
  h.heading("Patient and study");
  if (anonymise) {
    h.row("Patient", "anonymised");
  } else {
    rowIfKnown(h, "Patient name", review::personName(textOrEmpty(at(study, "/patient/name"))));
    rowIfKnown(h, "Patient ID", textOrEmpty(at(study, "/patient/id")));
    rowIfKnown(h, "Birth date", review::isoDate(textOrEmpty(at(study, "/patient/birth_date"))));
    rowIfKnown(h, "Study date", review::isoDate(textOrEmpty(at(study, "/study/study_date"))));
    rowIfKnown(h, "Study instance UID", textOrEmpty(at(study, "/study/study_instance_uid")));
    rowIfKnown(h, "Input", textOrEmpty(at(metrics, "/input")));
  }
  rowIfKnown(h, "Sex", review::sexInWords(textOrEmpty(at(study, "/patient/sex"))));
  rowIfKnown(h, "Study", textOrEmpty(at(study, "/study/description")));
  std::string scanner = textOrEmpty(at(study, "/study/manufacturer"));
  for (const std::string& part : {textOrEmpty(at(study, "/study/model")),
                                  at(study, "/study/field_strength_t").is_number() &&
                                          at(study, "/study/field_strength_t").get<double>() > 0.0
                                      ? number(at(study, "/study/field_strength_t")) + " T"
                                      : std::string()})
    if (!part.empty()) scanner += (scanner.empty() ? "" : ", ") + part;
  rowIfKnown(h, "Scanner", scanner);
  h.heading("Acquisition");
  const Json size = at(study, "/geometry/size_ijk"), spacing = at(study, "/geometry/spacing_mm");
  if (size.is_array() && size.size() == 3 && spacing.is_array() && spacing.size() == 3) {
    h.row("Reconstructed matrix", text(size[0]) + " x " + text(size[1]) + " x " + text(size[2]) +
                                      " voxels (columns x rows x slices)");
    h.row("Reconstructed voxel size", number(spacing[0], 2) + " x " + number(spacing[1], 2) +
                                          " x " + number(spacing[2], 2) + " mm");
  }
  h.row("Acquired spatial resolution",
        "not recorded by the importer (the DICOM holds the reconstructed grid)");
  const auto times = numbers(at(study, "/trigger_times_ms"));
  h.row("Cardiac phases", std::to_string(times.size()));
  if (times.size() > 1)
    h.row("Temporal resolution (reconstructed)",
          number(Json((times.back() - times.front()) / double(times.size() - 1))) + " ms");
  const Json rr = at(metrics, "/flow/rr_interval_ms");
  const std::string rrSource = at(parameters, "/quantification/rr_interval_ms").is_number()
                                   ? " (as given)"
                                   : " (estimated: last trigger time plus one frame step)";
  h.row("RR interval", number(rr, 0) + " ms" + rrSource);
  if (rr.is_number() && rr.get<double>() > 0.0)
    h.row("Heart rate", number(Json(60000.0 / rr.get<double>()), 0) + " beats/min" + rrSource);
  std::string venc;
  for (const auto& e : at(study, "/encoding"))
    venc += (venc.empty() ? "" : ", ") + number(e.value("venc_cm_per_s", Json()), 0);
  h.row("VENC per encoding axis", venc + " cm/s");
  h.row("Vendor convention", text(at(study, "/provenance/vendor_style")));
}

void correctionSection(Html& h, const Json& m) {
  h.heading("Corrections applied");
  const auto changed = numbers(at(m, "/correction/unwrap/changed_voxel_components_per_frame"));
  h.row("Phase aliasing",
        "unwrapping " + text(at(m, "/correction/unwrap/method")) + ": " +
            number(Json(std::accumulate(changed.begin(), changed.end(), 0.0)), 0) +
            " voxel components changed over all frames");
  const Json eddy = at(m, "/correction/eddy");
  if (eddy.is_object() && !eddy.value("applied", true))
    h.row("Eddy currents",
          std::string(eddy.value("requested", true) ? "NOT CORRECTED: " : "not corrected: ") +
              eddy.value("reason", std::string("no reason given")));
  else if (eddy.is_object())
    h.row("Eddy currents",
          "background polynomial of order " + text(eddy.value("order", Json())) +
              " fitted to the static tissue (" +
              number(Json(100.0 * io::numberOr(at(eddy, "/static_mask"), "fraction_of_fov", NAN)),
                     1) +
              " % of the field of view) and subtracted");
  else
    h.row("Eddy currents", "not corrected");
  h.row("Noise filter", text(at(m, "/filter/method")));
}

void qualitySection(Html& h, const Json& m, const Json& study) {
  h.heading("Quality control");
  const auto changed = numbers(at(m, "/correction/unwrap/changed_voxel_components_per_frame"));
  h.row("Voxels unwrapped", number(Json(std::accumulate(changed.begin(), changed.end(), 0.0)), 0) +
                                " voxel components");
  if (!at(m, "/correction/eddy/applied").is_boolean() ||
      at(m, "/correction/eddy/applied").get<bool>())
    h.row("Background fit",
          "order " + text(at(m, "/correction/eddy/order")) + ", residual RMS L " +
              number(at(m, "/correction/eddy/residual_rms_cm_per_s/L"), 2) + ", P " +
              number(at(m, "/correction/eddy/residual_rms_cm_per_s/P"), 2) + ", S " +
              number(at(m, "/correction/eddy/residual_rms_cm_per_s/S"), 2) + " cm/s");
  else
    h.row("Background fit",
          "none: no background (eddy-current) correction was applied, so "
          "flow volumes may carry a background offset");
  const Json noise = at(m, "/velocity_noise/measured_cm_per_s");
  h.row("Velocity noise (static tissue)", number(noise, 2) + " cm/s");
  const Json venc = at(study, "/encoding/0/venc_cm_per_s");
  if (noise.is_number() && venc.is_number() && noise.get<double>() > 0.0)
    h.row("Estimated velocity SNR (VENC / noise)",
          number(Json(venc.get<double>() / noise.get<double>()), 0));
  h.row("Encoding-direction check",
        text(at(m, "/encoding_check/verdict")) + " (imported mapping's score " +
            number(at(m, "/encoding_check/imported_score"), 3) + ", best other " +
            text(at(m, "/encoding_check/best_other_options")) + " " +
            number(at(m, "/encoding_check/best_other_score"), 3) + ")");
  const Json planes = at(m, "/flow/planes");
  const Json spacing = at(study, "/geometry/spacing_mm");
  if (!planes.is_array() || planes.empty()) {
    h.row("Voxels across the vessel", "not measured: no measurement plane");
    h.row("Flow conservation between planes", "not measured: fewer than two planes");
    return;
  }
  // The lumen's equivalent diameter in the plane over the in-plane voxel size: how many voxels
  // span the vessel where it is measured.
  for (const auto& p : planes)
    if (p.contains("lumen_area_mm2") && spacing.is_array() && spacing.size() == 3)
      h.row("Voxels across the vessel at " + io::textOr(p, "name", "?"),
            number(Json(2.0 * std::sqrt(p["lumen_area_mm2"].get<double>() / std::numbers::pi) /
                        std::min(spacing[0].get<double>(), spacing[1].get<double>())),
                   1) +
                " (lumen of " + number(p["lumen_area_mm2"], 0) + " mm\u00b2 in the plane)");
  // The consistency checks as metrics.json has them (the first plane against the others unless
  // the parameters define balances), and Qp/Qs when planes are named for it.
  const Json checks = at(m, "/flow/consistency");
  if (!checks.is_array() || checks.empty())
    h.row("Flow conservation between planes", "not measured: fewer than two planes");
  for (const auto& c : checks.is_array() ? checks : Json::array()) {
    const auto names = [](const Json& list) {
      std::string joined;
      for (const auto& n : list) joined += (joined.empty() ? "" : ", ") + n.get<std::string>();
      return joined;
    };
    std::string value = number(c.value("outlets_ml", Json()), 1) + " ml out (" +
                        names(c.value("outlets", Json::array())) + ") against " +
                        number(c.value("inlet_ml", Json()), 1) + " ml in (" +
                        names(c.value("inlets", Json::array())) + "), relative bias " +
                        number(Json(100.0 * io::numberOr(c, "relative_bias", 0.0)), 1) + " %";
    if (c.value("flagged", false)) value += ". Warning: " + io::textOr(c, "warning", "");
    h.row("Flow consistency: " + io::textOr(c, "name", "?"), value);
  }
  const Json qpQs = at(m, "/flow/qp_qs");
  if (qpQs.is_number()) h.row("Qp/Qs", number(qpQs, 2));
}

// The pulse wave velocity along the planes (metrics.json's pulse_wave_velocity), or why there is
// none; nothing without planes.
void pulseWaveRow(Html& h, const Json& m) {
  const Json wave = at(m, "/pulse_wave_velocity");
  if (!wave.is_object() || !at(m, "/flow/planes").is_array() || at(m, "/flow/planes").empty())
    return;
  if (wave.value("not_measured", Json()).is_string()) {
    h.row("Pulse wave velocity", "not measured: " + wave["not_measured"].get<std::string>());
    return;
  }
  const Json planes = wave.value("planes", Json::array());
  const Json v = wave.value("velocity_m_per_s", Json::object());
  h.row("Pulse wave velocity",
        number(v.value("time_to_foot", Json()), 1) + " m/s (time to foot), " +
            number(v.value("time_to_upstroke", Json()), 1) + " m/s (time to upstroke), " +
            number(v.value("cross_correlation", Json()), 1) + " m/s (cross-correlation), over " +
            number(planes.empty() ? Json()
                                  : planes.back().value("distance_along_centreline_mm", Json()),
                   0) +
            " mm of centreline from " +
            (planes.empty() ? "?" : io::textOr(planes.front(), "name", "?")) + " to " +
            (planes.empty() ? "?" : io::textOr(planes.back(), "name", "?")) + " (" +
            std::to_string(planes.size()) + " planes)");
}

// The wall shear stress per region of the wall (metrics.json's wall_shear_stress), and the
// median of each region over the cycle.
void wallShearSection(Html& h, const Json& m, const std::vector<double>& times) {
  const Json wss = at(m, "/wall_shear_stress");
  if (!wss.is_object()) return;
  h.heading("Wall shear stress", "research");
  h.paragraph(
      "From the velocity profile along the wall's inward normal with no slip at the wall "
      "(viscosity " +
      number(wss.value("viscosity_mPa_s", Json()), 1) +
      " mPa s). 4D flow underestimates wall shear where the layer that carries it is thinner "
      "than about a voxel: compare cases scanned alike, not against CFD "
      "(docs/methods/wall-shear-stress.md). Medians over each region's wall.");
  std::vector<PlotSeries> curves;
  for (const auto& r : wss.value("regions", Json::array())) {
    const std::string name = io::textOr(r, "name", "?");
    const Json peakTime = r.value("peak_trigger_time_ms", Json());
    h.row("Wall shear stress: " + name,
          "peak " + number(r.value("peak_median_pa", Json()), 2) + " Pa" +
              (peakTime.is_number() ? " at " + number(peakTime, 0) + " ms" : std::string()) +
              ", time-averaged " + number(r.value("time_averaged_median_pa", Json()), 2) +
              " Pa, oscillatory shear index " +
              number(r.value("oscillatory_shear_index_median", Json()), 3) + " (" +
              text(r.value("vertices", Json())) + " points of the wall)");
    curves.push_back({name, times, numbers(r.value("median_pa_per_frame", Json()))});
  }
  if (!curves.empty())
    h.raw(svgLinePlot({"Wall shear stress (median of each region)", "trigger time (ms)",
                       "wall shear stress (Pa)"},
                      curves));
}

// The pressure drop from each plane to the next (metrics.json's relative_pressure), and its curve
// over the cycle.
void pressureSection(Html& h, const Json& m, const std::vector<double>& times) {
  const Json pressure = at(m, "/relative_pressure");
  if (!pressure.is_object() || pressure.value("drops", Json::array()).empty()) return;
  h.heading("Relative pressure", "research");
  h.paragraph(
      "The pressure drop the measured flow needs between consecutive planes, from the "
      "work-energy balance of the blood between them (density " +
      number(pressure.value("density_kg_per_m3", Json()), 0) + " kg/m^3, viscosity " +
      number(pressure.value("viscosity_mPa_s", Json()), 1) +
      " mPa s). Positive where the pressure falls downstream; not measured in frames of little "
      "flow. Not a catheter reading: compare cases scanned alike "
      "(docs/methods/relative-pressure.md).");
  std::vector<PlotSeries> curves;
  for (const auto& d : pressure["drops"]) {
    const std::string name = io::textOr(d, "from", "?") + " to " + io::textOr(d, "to", "?");
    if (d.value("not_measured", Json()).is_string()) {
      h.row("Pressure drop, " + name, "not measured: " + d["not_measured"].get<std::string>());
      continue;
    }
    const Json peakTime = d.value("peak_time_ms", Json());
    h.row("Pressure drop, " + name,
          "peak " + number(d.value("peak_drop_mmHg", Json()), 1) + " mmHg" +
              (peakTime.is_number() ? " at " + number(peakTime, 0) + " ms" : std::string()));
    curves.push_back({name, times, numbers(d.value("drop_mmHg_per_frame", Json()))});
  }
  if (!curves.empty())
    h.raw(
        svgLinePlot({"Pressure drop between planes", "trigger time (ms)", "drop (mmHg)"}, curves));
}

void resultSections(Html& h, const Json& m, const Json& study, const Json& parameters,
                    const fs::path& caseDirectory) {
  h.heading("Segmentation");
  h.row("Vessel volume", number(at(m, "/vessel/vessel_volume_ml"), 1) + " ml");
  for (const auto& v : at(m, "/vessel/vessels"))
    h.row("Vessel " + text(v.value("label", Json())),
          number(v.value("volume_ml", Json()), 1) + " ml");
  const auto times = numbers(at(study, "/trigger_times_ms"));
  h.heading("Flow");
  const auto peak = numbers(at(m, "/flow/peak_velocity_cm_per_s_per_frame"));
  const Json peakFrame = at(m, "/flow/peak_velocity_frame");
  if (!peak.empty())
    h.row("Peak velocity",
          number(at(m, "/flow/peak_velocity_cm_per_s"), 1) + " cm/s" +
              (peakFrame.is_number_unsigned() && peakFrame.get<std::size_t>() < times.size()
                   ? " at " + number(Json(times[peakFrame.get<std::size_t>()]), 0) + " ms"
                   : std::string()) +
              " (the largest speed that 4 neighbouring voxels of the vessel reach)");
  const Json rr = at(m, "/flow/rr_interval_ms");
  std::vector<PlotSeries> flow;
  for (const auto& p : at(m, "/flow/planes")) {
    const std::string name = io::textOr(p, "name", "?");
    const Json stroke = p.value("stroke_volume_ml", Json());
    std::string values =
        "stroke volume " + number(stroke, 1) + " ml (forward " +
        number(p.value("forward_volume_ml", Json()), 1) + " ml, backward " +
        number(p.value("backward_volume_ml", Json()), 1) + " ml), regurgitant fraction " +
        number(Json(100.0 * io::numberOr(p, "regurgitant_fraction", 0.0)), 1) + " %, peak flow " +
        number(p.value("peak_flow_rate_ml_per_s", Json()), 1) +
        " ml/s, peak through-plane velocity " +
        number(p.value("peak_through_plane_velocity_cm_per_s", Json()), 1) + " cm/s";
    if (stroke.is_number() && rr.is_number() && rr.get<double>() > 0.0)
      values += ", net flow per minute " +
                number(Json(stroke.get<double>() * 60.0 / rr.get<double>()), 2) + " l/min";
    h.row("Plane " + name, values);
    if (p.value("warning", Json()).is_string())
      h.row("Warning, plane " + name, p["warning"].get<std::string>());
    flow.push_back({name, times, numbers(p.value("flow_rate_ml_per_s", Json()))});
  }
  pulseWaveRow(h, m);
  if (!flow.empty()) {
    h.raw(svgLinePlot({"Flow rate through the planes", "trigger time (ms)", "flow (ml/s)"}, flow));
    if (fs::exists(caseDirectory / pipeline::case_files::kSegmentation)) {
      h.paragraph(
          "Where the planes lie: the vessel's shadow (blue), each plane's lumen outline (red; "
          "its disk when it has none) and an arrow along its forward direction, the way the net "
          "flow goes.");
      h.raw(
          "<div class=\"planes\">" +
          report::planesPictureSvg(io::readVti(caseDirectory / pipeline::case_files::kSegmentation),
                                   at(m, "/flow/planes"), parameters) +
          "</div>");
    }
  }
  h.raw(svgLinePlot({"Peak velocity in the vessel", "trigger time (ms)", "speed (cm/s)"},
                    {{"peak velocity", times, peak}}));
  wallShearSection(h, m, times);
  pressureSection(h, m, times);
  h.heading("Vortex burden", "research");
  std::vector<PlotSeries> burden;
  const Json vortices = at(m, "/vortices");
  for (const auto& [criterion, v] : vortices.items()) {
    if (!v.is_object() || !v.contains("vortex_volume_ml_per_frame")) continue;
    const auto volume = numbers(v["vortex_volume_ml_per_frame"]);
    double longest = 0.0;
    for (const auto& t : v.value("tracks", Json::array()))
      longest = std::max(longest, io::numberOr(t, "persistence_fraction", 0.0));
    h.row(criterion,
          "noise level " + number(v.value("noise_level", Json()), 1) + " " +
              text(v.value("unit", Json())) + " (regions: " + text(v.value("level_rule", Json())) +
              "); " + std::to_string(v.value("tracks", Json::array()).size()) +
              " tracked vortices; largest volume " +
              number(Json(volume.empty() ? 0.0 : *std::max_element(volume.begin(), volume.end())),
                     2) +
              " ml; longest lasts " + number(Json(100.0 * longest), 0) + " % of the cycle");
    burden.push_back({criterion, times, volume});
  }
  h.raw(svgLinePlot({"Vortex volume over the cycle", "trigger time (ms)", "volume (ml)"}, burden));
  h.heading("Kinetic energy", "research");
  h.raw(svgLinePlot(
      {"Kinetic energy in the vessel", "trigger time (ms)", "energy (mJ)"},
      {{"kinetic energy", times, numbers(at(m, "/flow/kinetic_energy_mJ_per_frame"))}}));
}

}  // namespace

std::string caseReportHtml(const fs::path& caseDirectory, const std::vector<ReportImage>& images,
                           const ReportOptions& options) {
  const Json study = io::readJsonFile(caseDirectory / pipeline::case_files::kStudy);
  const Json metrics = io::readJsonFile(caseDirectory / pipeline::case_files::kMetrics);
  const Json parameters = io::readJsonFile(caseDirectory / pipeline::case_files::kParameters);
  Html h;
  studySection(h, study, metrics, parameters, options.anonymise);
  correctionSection(h, metrics);
  qualitySection(h, metrics, study);
  resultSections(h, metrics, study, parameters, caseDirectory);
  if (!images.empty()) {
    h.heading("Renders");
    for (const auto& image : images)
      if (image.png.empty())
        h.raw("<p><b>" + htmlEscaped(image.title) + ".</b> " + htmlEscaped(image.caption) + "</p>");
      else
        h.raw("<figure><img alt=\"" + htmlEscaped(image.title) + "\" src=\"data:image/png;base64," +
              base64(image.png) + "\"><figcaption><b>" + htmlEscaped(image.title) + ".</b> " +
              htmlEscaped(image.caption) + "</figcaption></figure>");
  }
  h.heading("Parameters and software");
  h.row("Software", std::string("FlowLens ") + FLOWLENS_VERSION);
  h.row("Reproduce", "flowlens-cli process INPUT --params parameters.json (this case's file)");
  for (const auto& [key, value] : io::flattenedJson(parameters)) h.row(key, value.dump());
  const std::string name = review::personName(textOrEmpty(at(study, "/patient/name")));
  const std::string title =
      std::string("FlowLens case report") + (options.anonymise || name.empty() ? "" : ": " + name);
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
         htmlEscaped(title) +
         "</title><style>body{font-family:sans-serif;max-width:60em;margin:2em auto;color:#222}"
         "table{border-collapse:collapse;margin:0.5em 0}th,td{text-align:left;padding:2px 10px;"
         "border-bottom:1px solid #ddd;vertical-align:top}th{font-weight:normal;color:#555}"
         "h2{border-bottom:2px solid #246;margin-top:1.5em}.research{font-size:60%;color:#a40;"
         "border:1px solid #a40;padding:0 4px;vertical-align:middle}"
         "figure{display:inline-block;margin:0.5em;break-inside:avoid}svg,table{break-inside:avoid}"
         "img{max-width:27em;border:1px solid #ccc}h2{break-after:avoid}"
         ".plot text{font-size:11px}.plot-title{font-weight:bold}</style></head>\n<body>\n<h1>" +
         htmlEscaped(title) + "</h1>\n<p>Made " + todayUtc() +
         " from a processed case. Values marked research are not for clinical decisions. "
         "Positions in LPS mm, velocities in cm/s, times in ms.</p>\n" +
         h.done() + "</body></html>\n";
}

}  // namespace flowlens::report
