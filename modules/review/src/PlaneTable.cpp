#include "flowlens/review/PlaneTable.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "flowlens/core/Error.h"
#include "flowlens/io/CsvTable.h"
#include "flowlens/pipeline/PlaneFlow.h"

namespace flowlens::review {
namespace {

void checkMatched(const std::vector<pipeline::MeasurementPlaneParameters>& planes,
                  const std::vector<analysis::FlowThroughPlane>& flows) {
  if (planes.size() != flows.size())
    throw std::logic_error("plane table: one flow per plane is needed");
}

}  // namespace

void writePlaneTable(const std::vector<pipeline::MeasurementPlaneParameters>& planes,
                     const std::vector<analysis::FlowThroughPlane>& flows,
                     const std::filesystem::path& file) {
  checkMatched(planes, flows);
  io::CsvTable table({"plane", "centre_l_mm", "centre_p_mm", "centre_s_mm", "forward_direction_l",
                      "forward_direction_p", "forward_direction_s", "radius_mm", "lumen",
                      "lumen_area_mm2", "stroke_volume_ml", "forward_volume_ml",
                      "backward_volume_ml", "regurgitant_fraction_percent",
                      "peak_flow_rate_ml_per_s", "peak_through_plane_velocity_cm_per_s",
                      "net_flow_share"});
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const auto& plane = planes[i];
    const auto& flow = flows[i];
    table.newRow();
    table.add(plane.name);
    for (int a = 0; a < 3; ++a) table.add(plane.centreLpsMm[a]);
    for (int a = 0; a < 3; ++a) table.add(flow.forwardDirectionLps[a]);
    table.add(plane.radiusMm);
    table.add(std::string(plane.lumenContourMm.empty() ? "vessel mask" : "contour"));
    table.add(flow.lumenAreaMm2);
    table.add(flow.strokeVolumeMl);
    table.add(flow.forwardVolumeMl);
    table.add(flow.backwardVolumeMl);
    table.add(100.0 * flow.regurgitantFraction);
    table.add(flow.peakFlowRateMlS);
    table.add(flow.peakThroughPlaneVelocityCmS);
    table.add(flow.netFlowShare);
  }
  table.write(file);
}

void writePlaneCurves(const std::vector<pipeline::MeasurementPlaneParameters>& planes,
                      const std::vector<analysis::FlowThroughPlane>& flows,
                      const std::vector<double>& triggerTimesMs,
                      const std::filesystem::path& file) {
  checkMatched(planes, flows);
  std::vector<std::string> header = {"frame", "trigger_time_ms"};
  for (const auto& plane : planes) {
    header.push_back(plane.name + "_flow_rate_ml_per_s");
    header.push_back(plane.name + "_peak_through_plane_velocity_cm_per_s");
  }
  io::CsvTable curves(header);
  for (std::size_t f = 0; f < triggerTimesMs.size(); ++f) {
    curves.newRow();
    curves.add(static_cast<long long>(f));
    curves.add(triggerTimesMs[f]);
    for (const auto& flow : flows) {
      curves.add(flow.flowRateMlS.at(f));
      curves.add(flow.peakThroughPlaneVelocityCmSPerFrame.at(f));
    }
  }
  curves.write(file);
}

std::filesystem::path curvesFileBeside(const std::filesystem::path& tableFile) {
  std::filesystem::path curves = tableFile;
  curves.replace_filename(tableFile.stem().string() + "_curves" + tableFile.extension().string());
  return curves;
}

std::string planeConsistencyText(const pipeline::CaseParameters& parameters,
                                 const std::vector<pipeline::MeasurementPlaneParameters>& planes,
                                 const std::vector<analysis::FlowThroughPlane>& flows) {
  pipeline::CaseParameters p = parameters;
  p.quantification.planes = planes;
  const double limit = p.quantification.consistencyWarningFraction;
  std::string text;
  try {
    for (const auto& c : pipeline::planeConsistency(p, flows)) {
      char line[512];
      std::snprintf(line, sizeof line, "%s: %.1f ml out against %.1f ml in, %+.1f %% (%s %.0f %%)",
                    c.check.name.c_str(), c.outletsMl, c.inletMl, 100.0 * c.relativeBias,
                    c.flagged ? "beyond" : "within", 100.0 * limit);
      if (!text.empty()) text += '\n';
      text += line;
    }
  } catch (const InputError& e) {
    return e.what();
  }
  if (const auto qpQs = pipeline::planeQpQs(p, flows)) {
    char line[64];
    std::snprintf(line, sizeof line, "Qp/Qs %.2f", *qpQs);
    if (!text.empty()) text += '\n';
    text += line;
  }
  return text;
}

std::string pulseWaveText(const pipeline::PulseWave& wave) {
  if (wave.planes.size() < 2) return "";
  if (!wave.notMeasured.empty()) return "pulse wave velocity not measured: " + wave.notMeasured;
  const auto methods = analysis::arrivalMethods();
  const auto velocityBy = [&](analysis::ArrivalMethod method) {
    for (std::size_t m = 0; m < methods.size(); ++m)
      if (methods[m] == method) return wave.velocityMS[m];
    return std::nan("");
  };
  const auto speed = [&](analysis::ArrivalMethod method) {
    const double v = velocityBy(method);
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", v);
    return std::isfinite(v) ? std::string(text) : std::string("none");
  };
  char distance[32];
  std::snprintf(distance, sizeof distance, "%.0f", wave.distancesMm.back());
  return "pulse wave velocity " + speed(analysis::ArrivalMethod::CrossCorrelation) +
         " m/s (cross-correlation; time to foot " + speed(analysis::ArrivalMethod::TimeToFoot) +
         ", to upstroke " + speed(analysis::ArrivalMethod::TimeToUpstroke) + ") over " + distance +
         " mm of centreline from " + wave.planes.front() + " to " + wave.planes.back();
}

std::string pressureDropText(const std::vector<pipeline::PressureDrop>& drops,
                             const std::vector<double>& triggerTimesMs) {
  std::string text;
  for (const auto& drop : drops) {
    if (!text.empty()) text += '\n';
    const std::string between = "pressure drop " + drop.from + " to " + drop.to;
    if (!drop.notMeasured.empty()) {
      text += between + " not measured: " + drop.notMeasured;
      continue;
    }
    if (!std::isfinite(drop.peakMmHg)) {
      text += between + " not measured: too little flow in every frame";
      continue;
    }
    char line[64];
    std::snprintf(line, sizeof line, " %.1f mmHg at %.0f ms (work-energy)", drop.peakMmHg,
                  drop.peakFrame < triggerTimesMs.size() ? triggerTimesMs[drop.peakFrame] : 0.0);
    text += between + line;
  }
  return text;
}

}  // namespace flowlens::review
