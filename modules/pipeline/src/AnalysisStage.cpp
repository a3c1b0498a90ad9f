#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include "Stages.h"
#include "flowlens/analysis/FlowFilter.h"
#include "flowlens/analysis/FlowMetrics.h"
#include "flowlens/analysis/FlowQuantification.h"
#include "flowlens/analysis/VortexDetection.h"
#include "flowlens/io/CsvTable.h"
#include "flowlens/io/FrameCollection.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/VtpFile.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/pipeline/PlaneFlow.h"
#include "flowlens/segment/Isosurface.h"

namespace fs = std::filesystem;

namespace flowlens::pipeline::detail {
namespace {

// The track of each surface point: the region label at the nearest voxel, or at the closest
// labelled voxel of its 3x3x3 neighbourhood (points lie between voxels in and out of a region).
std::vector<float> trackPerPoint(const VolumeGeometry& g, const TriangleMesh& mesh,
                                 const analysis::FrameVortexRegions& regions) {
  std::vector<float> out(mesh.pointsLps.size(), 0.0f);
  for (std::size_t p = 0; p < out.size(); ++p) {
    const Eigen::Vector3d x = g.ijkFromLps(mesh.pointsLps[p].cast<double>());
    double best = 1e9;
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const long i = std::lround(x[0]) + di, j = std::lround(x[1]) + dj,
                     k = std::lround(x[2]) + dk;
          if (i < 0 || j < 0 || k < 0 || i >= g.size[0] || j >= g.size[1] || k >= g.size[2])
            continue;
          const int label = regions.labels.at(
              g.linearIndex(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k)));
          const double d = (Eigen::Vector3d(double(i), double(j), double(k)) - x).squaredNorm();
          if (label > 0 && d < best) {
            best = d;
            out[p] = static_cast<float>(regions.regions[static_cast<std::size_t>(label - 1)].track);
          }
        }
  }
  return out;
}

void appendMesh(TriangleMesh& to, const TriangleMesh& from) {
  const auto offset = static_cast<std::uint32_t>(to.pointsLps.size());
  to.pointsLps.insert(to.pointsLps.end(), from.pointsLps.begin(), from.pointsLps.end());
  to.normals.insert(to.normals.end(), from.normals.begin(), from.normals.end());
  for (auto t : from.triangles)
    to.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

// Each frame's isosurface at the level around the kept regions only (not the ones below the
// size limit), with the track of each point.
std::vector<analysis::VortexSurface> vortexSurfaces(const FlowSeries& s,
                                                    const analysis::CriterionResult& c,
                                                    const Progress& progress) {
  std::vector<analysis::VortexSurface> out(s.frameCount());
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    progress.throwIfCancelled();
    progress.report("vortex surfaces",
                    static_cast<double>(f) / static_cast<double>(s.frameCount()));
    if (c.regions[f].regions.empty()) continue;
    // One isosurface per level that made regions (a track's regions share theirs), around
    // those regions only.
    const FloatVolume values = c.field.dense(f);
    const auto& frame = c.regions[f];
    std::map<double, std::vector<std::uint8_t>> regionsAtLevel;
    for (std::size_t k = 0; k < frame.labels.voxels().size(); ++k) {
      const auto region = static_cast<std::size_t>(frame.labels.labels()[k] - 1);
      auto& mask = regionsAtLevel[c.regionLevels[f][region].extent];
      if (mask.empty()) mask.assign(s.geometry.voxelCount(), 0);
      mask[frame.labels.voxels()[k]] = 1;
    }
    for (const auto& [level, mask] : regionsAtLevel)
      appendMesh(out[f].mesh, segment::isosurface(s.geometry, values, level,
                                                  c.side() == analysis::VortexSide::Below, &mask));
    out[f].trackPerPoint = trackPerPoint(s.geometry, out[f].mesh, c.regions[f]);
  }
  return out;
}

void writeVortexSurfaces(const FlowSeries& s, const analysis::CriterionResult& c,
                         const fs::path& out) {
  std::vector<io::PvdEntry> entries;
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    const std::string file = case_files::vortexFrameFile(c.name(), f);
    fs::create_directories((out / file).parent_path());
    io::writeVtp(out / file, c.surfaces[f].mesh, {{"track", c.surfaces[f].trackPerPoint}});
    entries.push_back({s.triggerTimesMs[f], file});
  }
  io::writePvd(out / case_files::vortexSeries(c.name()), entries);
}

// vortices/core_lines_frame_NNN.vtp and their .pvd.
void writeCoreLines(const FlowSeries& s, const std::vector<PolylineSet>& lines,
                    const fs::path& out) {
  std::vector<io::PvdEntry> entries;
  for (std::size_t f = 0; f < lines.size(); ++f) {
    const std::string file = case_files::vortexFrameFile("core_lines", f);
    fs::create_directories((out / file).parent_path());
    io::writePolylinesVtp(out / file, lines[f]);
    entries.push_back({s.triggerTimesMs[f], file});
  }
  io::writePvd(out / case_files::vortexSeries("core_lines"), entries);
}

// The line count and length per frame.
nlohmann::json coreLinesSummary(const std::vector<PolylineSet>& lines) {
  std::vector<std::size_t> count;
  std::vector<double> length;
  for (const auto& frame : lines) {
    double mm = 0.0;
    for (const auto& line : frame.lines)
      for (std::size_t k = 1; k < line.size(); ++k)
        mm += (frame.pointsLps[line[k]] - frame.pointsLps[line[k - 1]]).norm();
    count.push_back(frame.lines.size());
    length.push_back(mm);
  }
  return {{"method", "parallel vectors, v parallel to J v where J has complex eigenvalues"},
          {"lines_per_frame", count},
          {"length_mm_per_frame", length}};
}

void writeSpectrum(const analysis::Pod& pod, std::size_t kept, const fs::path& file) {
  io::CsvTable t(
      {"mode", "singular_value_cm_per_s", "energy_fraction", "cumulative_energy_fraction", "kept"});
  double cumulative = 0.0;
  for (std::size_t m = 0; m < pod.singularValues.size(); ++m) {
    cumulative += pod.energyFraction[m];
    t.newRow();
    t.add(static_cast<long long>(m + 1));
    t.add(pod.singularValues[m]);
    t.add(pod.energyFraction[m]);
    t.add(cumulative);
    t.add(static_cast<long long>(m < kept));
  }
  t.write(file);
}

void writeRegionTable(const FlowSeries& s, const std::vector<analysis::CriterionResult>& criteria,
                      const fs::path& file) {
  io::CsvTable t({"criterion", "level_rule", "level", "frame", "trigger_time_ms", "region", "track",
                  "voxels", "volume_ml", "mean_value", "extreme_value", "extreme_over_noise_level",
                  "centroid_L_mm", "centroid_P_mm", "centroid_S_mm"});
  for (const auto& c : criteria) {
    for (std::size_t f = 0; f < c.regions.size(); ++f) {
      for (std::size_t i = 0; i < c.regions[f].regions.size(); ++i) {
        const auto& r = c.regions[f].regions[i];
        t.newRow();
        t.add(c.name());
        t.add(c.levelRule);
        t.add(c.regionLevels[f][i].extent);
        t.add(static_cast<long long>(f));
        t.add(s.triggerTimesMs[f]);
        t.add(static_cast<long long>(r.label));
        t.add(static_cast<long long>(r.track));
        t.add(static_cast<long long>(r.voxels));
        t.add(r.volumeMl);
        t.add(r.meanValue);
        t.add(r.extremeValue);
        // The region's confidence: how far past the noise level its strongest voxel goes (1:
        // just at it), whichever level made the region.
        t.add(c.noiseLevel != 0.0 ? r.extremeValue / c.noiseLevel : 0.0);
        for (int a = 0; a < 3; ++a) t.add(r.centroidLps[a]);
      }
    }
  }
  t.write(file);
}

double rrIntervalMs(const FlowSeries& s, const QuantificationParameters& q) {
  if (q.rrIntervalMs) return *q.rrIntervalMs;
  const auto& t = s.triggerTimesMs;
  const double step =
      t.size() > 1 ? (t.back() - t.front()) / static_cast<double>(t.size() - 1) : 1000.0;
  return t.back() + step;
}

}  // namespace

AnalysisResult computeAnalysis(const std::shared_ptr<const FlowSeries>& corrected,
                               const std::vector<std::uint8_t>& vessel, const CaseParameters& p,
                               const Progress& progress) {
  AnalysisResult r;
  const FlowSeries& series = *corrected;
  r.flow = analysis::flowMetricsPerFrame(series, &vessel);
  r.rrIntervalMs = rrIntervalMs(series, p.quantification);
  r.noise = analysis::measureVelocityNoise(
      series, vessel,
      p.correction.eddy ? p.correction.eddy->mask : preprocess::StaticMaskOptions{});
  if (p.filter.method == analysis::FilterMethod::None) {
    r.filtered = corrected;  // no copy of the study
    r.filter = analysis::noFilter(series.frameCount());
  } else {
    auto filtered = std::make_shared<FlowSeries>(series);
    r.filter = analysis::filterFlow(*filtered, vessel, r.noise.measuredCmS, p.filter, progress);
    r.filtered = std::move(filtered);
  }
  r.noise.fraction = r.filter.noiseFraction;
  r.noise.smoothingSigmaVoxels = r.filter.smoothingSigmaVoxels;
  // POD's modes span all frames; the Gaussian filter (even when POD chose its sigma) smooths each
  // frame on its own.
  r.noise.independentFrames = p.filter.method != analysis::FilterMethod::Pod;
  r.vortices = analysis::detectVortices(*r.filtered, vessel, r.noise, p.vortices, p.derivatives,
                                        r.rrIntervalMs, progress);
  for (auto& c : r.vortices.criteria) c.surfaces = vortexSurfaces(*r.filtered, c, progress);
  return r;
}

nlohmann::json analysisMetrics(const AnalysisResult& r, const CaseParameters& p,
                               const std::vector<analysis::FlowThroughPlane>& planeFlows) {
  nlohmann::json metrics;
  metrics["filter"] = r.filter.report;
  metrics["velocity_noise"] = {{"measured_cm_per_s", r.noise.measuredCmS},
                               {"floor_cm_per_s", r.noise.floorCmS},
                               {"left_by_filter_fraction", r.noise.fraction},
                               {"in_filtered_data_cm_per_s", r.noise.inDataCmS()},
                               {"frame_to_frame_correlation",
                                {{"lag_1", r.noise.frameCorrelation.lag1},
                                 {"lag_2", r.noise.frameCorrelation.lag2},
                                 {"tissue_voxels", r.noise.frameCorrelation.voxels}}}};
  if (!r.vortices.coreLines.empty())
    metrics["vortices"]["core_lines"] = coreLinesSummary(r.vortices.coreLines);
  for (const auto& c : r.vortices.criteria) metrics["vortices"][c.name()] = c.summary();
  // The criterion the defaults are chosen for and that views show first: lambda2, its regions
  // confirmed by residual vorticity when that is computed (docs/methods/vortex-regions.md).
  metrics["vortices"]["primary_criterion"] = analysis::criterionName(analysis::kPrimaryCriterion);
  nlohmann::json planesJson = nlohmann::json::array();
  for (std::size_t i = 0; i < planeFlows.size(); ++i) {
    const auto& flow = planeFlows[i];
    const auto& d = flow.forwardDirectionLps;
    planesJson.push_back(
        {{"name", p.quantification.planes[i].name},
         {"forward_direction_lps", {d[0], d[1], d[2]}},
         {"forward_along_given_normal", flow.forwardAlongGivenNormal},
         {"net_flow_share", flow.netFlowShare},
         {"lumen_area_mm2", flow.lumenAreaMm2},
         {"warning",
          flow.netFlowNearZero() ? nlohmann::json(planeFlowWarning(flow)) : nlohmann::json()},
         {"stroke_volume_ml", flow.strokeVolumeMl},
         {"forward_volume_ml", flow.forwardVolumeMl},
         {"backward_volume_ml", flow.backwardVolumeMl},
         {"regurgitant_fraction", flow.regurgitantFraction},
         {"peak_flow_rate_ml_per_s", flow.peakFlowRateMlS},
         {"peak_through_plane_velocity_cm_per_s", flow.peakThroughPlaneVelocityCmS},
         {"peak_through_plane_velocity_cm_per_s_per_frame",
          flow.peakThroughPlaneVelocityCmSPerFrame},
         {"flow_rate_ml_per_s", flow.flowRateMlS}});
  }
  std::vector<double> energy, peak, maxVoxel;
  for (const auto& f : r.flow) {
    energy.push_back(f.kineticEnergyMilliJ);
    peak.push_back(f.peakVelocityCmS);
    maxVoxel.push_back(f.maxVoxelSpeedCmS);
  }
  const auto peakFrame = static_cast<std::size_t>(
      std::distance(peak.begin(), std::max_element(peak.begin(), peak.end())));
  metrics["flow"] = {{"kinetic_energy_mJ_per_frame", energy},
                     {"peak_velocity_cm_per_s", peak.empty() ? 0.0 : peak[peakFrame]},
                     {"peak_velocity_frame", peakFrame},
                     {"peak_velocity_rule", analysis::kPeakVelocityRule},
                     {"peak_velocity_cm_per_s_per_frame", peak},
                     {"max_voxel_speed_cm_per_s_per_frame", maxVoxel},
                     {"rr_interval_ms", r.rrIntervalMs},
                     {"planes", planesJson}};
  nlohmann::json consistency = nlohmann::json::array();
  const double limit = p.quantification.consistencyWarningFraction;
  for (const auto& c : planeConsistency(p, planeFlows))
    consistency.push_back(
        {{"name", c.check.name},
         {"inlets", c.check.inlets},
         {"outlets", c.check.outlets},
         {"inlet_ml", c.inletMl},
         {"outlets_ml", c.outletsMl},
         {"relative_bias", c.relativeBias},
         {"flagged", c.flagged},
         {"warning", c.flagged ? nlohmann::json(consistencyWarning(c, limit)) : nlohmann::json()}});
  metrics["flow"]["consistency"] = consistency;
  metrics["flow"]["consistency_warning_fraction"] = limit;
  const auto qpQs = planeQpQs(p, planeFlows);
  metrics["flow"]["qp_qs"] = qpQs ? nlohmann::json(*qpQs) : nlohmann::json();
  return metrics;
}

void writeAnalysisFiles(const AnalysisResult& r, const CaseParameters& p,
                        const std::vector<analysis::FlowThroughPlane>& planeFlows,
                        const fs::path& out, const Progress& progress) {
  const FlowSeries& filtered = *r.filtered;
  const auto& criteria = r.vortices.criteria;
  if (r.filter.pod)
    writeSpectrum(*r.filter.pod, r.filter.modesKept, out / case_files::kPodSpectrum);
  if (!r.vortices.coreLines.empty()) writeCoreLines(filtered, r.vortices.coreLines, out);
  for (const auto& c : criteria) writeVortexSurfaces(filtered, c, out);
  writeRegionTable(filtered, criteria, out / case_files::kVortexRegions);

  io::writeFrameCollection(
      out, case_files::kAnalysisSeries, case_files::kAnalysisFrames, filtered.geometry,
      filtered.triggerTimesMs,
      [&](std::size_t f) {
        const auto& v = filtered.velocityCmS[f];
        std::vector<io::VolumeArray> arrays = {{"velocity_filtered", {v[0], v[1], v[2]}, {}, {}}};
        for (const auto& c : criteria) {
          auto dense = std::make_shared<const FloatVolume>(c.field.dense(f));
          arrays.push_back({c.name(), {*dense}, {}, {}, dense});
          // 1 in the frame's vortex regions (those kept: past the level, large enough).
          auto regions = std::make_shared<const std::vector<std::uint8_t>>(
              c.regions[f].labels.mask(filtered.geometry.voxelCount()));
          arrays.push_back({c.name() + "_vortex", {}, *regions, {}, regions});
        }
        const std::pair<const char*, const analysis::MaskedField*> others[] = {
            {"q", &r.vortices.q}, {"vorticity_magnitude", &r.vortices.vorticityMagnitude}};
        for (const auto& [name, field] : others) {
          auto dense = std::make_shared<const FloatVolume>(field->dense(f));
          arrays.push_back({name, {*dense}, {}, {}, dense});
        }
        return arrays;
      },
      progress, "writing analysis frames");

  std::vector<std::string> header = {"frame",
                                     "trigger_time_ms",
                                     "kinetic_energy_mJ",
                                     "peak_velocity_cm_per_s",
                                     "max_voxel_speed_cm_per_s",
                                     "speed_p99_cm_per_s",
                                     "mean_speed_cm_per_s",
                                     "filter_change_cm_per_s"};
  for (const auto& c : criteria) {
    header.push_back(c.name() + "_vortex_volume_ml");
    header.push_back(c.name() + "_regions");
  }
  for (const auto& plane : p.quantification.planes)
    header.push_back(plane.name + "_flow_rate_ml_per_s");
  io::CsvTable curves(header);
  for (std::size_t f = 0; f < filtered.frameCount(); ++f) {
    curves.newRow();
    curves.add(static_cast<long long>(f));
    curves.add(filtered.triggerTimesMs[f]);
    curves.add(r.flow[f].kineticEnergyMilliJ);
    curves.add(r.flow[f].peakVelocityCmS);
    curves.add(r.flow[f].maxVoxelSpeedCmS);
    curves.add(r.flow[f].speedPercentile99CmS);
    curves.add(r.flow[f].meanSpeedCmS);
    curves.add(r.filter.changePerFrameCmS[f]);
    for (const auto& c : criteria) {
      curves.add(c.regions[f].vortexVolumeMl);
      curves.add(static_cast<long long>(c.regions[f].regions.size()));
    }
    for (const auto& plane : planeFlows) curves.add(plane.flowRateMlS[f]);
  }
  curves.write(out / case_files::kCurves);
}

}  // namespace flowlens::pipeline::detail
