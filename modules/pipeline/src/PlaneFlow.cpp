#include "flowlens/pipeline/PlaneFlow.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "flowlens/core/Error.h"

namespace flowlens::pipeline {
namespace {

Eigen::Vector3d sliceNormal(const PatientSlice& slice) {
  return slice.columnStepLps.cross(slice.rowStepLps).normalized();
}

}  // namespace

analysis::FlowThroughPlane planeFlow(const FlowSeries& corrected,
                                     const std::vector<std::uint8_t>& vessel,
                                     const MeasurementPlaneParameters& plane, double rrIntervalMs) {
  return analysis::flowThroughPlane(corrected, measurementPlane(plane, vessel), rrIntervalMs);
}

analysis::MeasurementPlane measurementPlane(const MeasurementPlaneParameters& plane,
                                            const std::vector<std::uint8_t>& vessel) {
  return {plane.centreLpsMm, plane.normalLps, plane.radiusMm, &vessel, &plane.lumenContourMm};
}

std::vector<analysis::FlowThroughPlane> planeFlows(
    const std::vector<MeasurementPlaneParameters>& planes, const CorrectionResult* correction,
    const SegmentationResult* segmentation, const AnalysisResult* analysis) {
  std::vector<analysis::FlowThroughPlane> flows;
  if (!correction || !segmentation || !analysis) return flows;
  for (const auto& plane : planes)
    flows.push_back(planeFlow(*correction->series, segmentation->segmentation.mask, plane,
                              analysis->rrIntervalMs));
  return flows;
}

namespace {

// Each plane's pathline seeds, in the order of p.quantification.planes (an empty list for a plane
// with none in the vessel), on the analysis' filtered velocity.
std::vector<std::vector<analysis::PathlineSeed>> seedsPerPlane(
    const CaseParameters& p, const analysis::VelocityField& field, const FlowSeries& filtered,
    const std::vector<std::uint8_t>& vessel) {
  std::vector<std::vector<analysis::PathlineSeed>> seeds;
  for (const auto& plane : p.quantification.planes) {
    seeds.push_back(analysis::planeSeeds(measurementPlane(plane, vessel),
                                         p.quantification.pathlines,
                                         filtered.triggerTimesMs.front(), field));
  }
  return seeds;
}

bool tracesPathlines(const CaseParameters& p, const SegmentationResult* segmentation,
                     const AnalysisResult* analysis) {
  return segmentation && analysis && p.quantification.pathlines.seedSpacingMm > 0.0;
}

}  // namespace

std::vector<analysis::ParticleTrace> planePathlines(const CaseParameters& p,
                                                    const SegmentationResult* segmentation,
                                                    const AnalysisResult* analysis,
                                                    const Progress& progress) {
  if (!tracesPathlines(p, segmentation, analysis)) return {};
  const FlowSeries& filtered = *analysis->filtered;
  const auto& vessel = segmentation->segmentation.mask;
  const analysis::VelocityField field(filtered, analysis->rrIntervalMs, &vessel);
  std::vector<analysis::PathlineSeed> seeds;
  for (const auto& these : seedsPerPlane(p, field, filtered, vessel))
    seeds.insert(seeds.end(), these.begin(), these.end());
  return analysis::pathlines(field, seeds, p.quantification.pathlines.tracing, progress);
}

namespace {

// Pathlines released at `timeMs` from `voxels` (empty: the whole vessel) on a lattice `spacingMm`
// apart, through the analysis' filtered velocity within the vessel.
std::vector<analysis::ParticleTrace> voxelPathlines(
    const CaseParameters& p, const SegmentationResult& segmentation, const AnalysisResult& analysis,
    std::vector<std::uint32_t> voxels, double spacingMm, double timeMs, const Progress& progress) {
  const FlowSeries& filtered = *analysis.filtered;
  const auto& vessel = segmentation.segmentation.mask;
  if (voxels.empty())
    for (std::size_t v = 0; v < vessel.size(); ++v)
      if (vessel[v]) voxels.push_back(static_cast<std::uint32_t>(v));
  const analysis::VelocityField field(filtered, analysis.rrIntervalMs, &vessel);
  return analysis::pathlines(field, analysis::regionSeeds(voxels, spacingMm, timeMs, field),
                             p.quantification.pathlines.tracing, progress);
}

}  // namespace

std::vector<analysis::ParticleTrace> regionPathlines(const CaseParameters& p,
                                                     const SegmentationResult* segmentation,
                                                     const AnalysisResult* analysis,
                                                     std::vector<std::uint32_t> voxels,
                                                     std::size_t frame, const Progress& progress) {
  if (!tracesPathlines(p, segmentation, analysis)) return {};
  const FlowSeries& filtered = *analysis->filtered;
  if (frame >= filtered.frameCount()) return {};
  return voxelPathlines(p, *segmentation, *analysis, std::move(voxels),
                        p.quantification.pathlines.seedSpacingMm, filtered.triggerTimesMs[frame],
                        progress);
}

std::optional<double> lumenReleaseMs(const CaseParameters& p, const AnalysisResult* analysis) {
  if (!analysis || !(p.quantification.lumenSeedSpacingMm > 0.0)) return std::nullopt;
  if (const auto& given = p.quantification.lumenReleaseMs) {
    if (*given >= analysis->rrIntervalMs)
      throw InputError("quantification.pathlines.lumen_release_ms: " + std::to_string(*given) +
                       " ms is not within the RR interval of " +
                       std::to_string(analysis->rrIntervalMs) + " ms");
    return *given;
  }
  const auto fastest = std::max_element(
      analysis->flow.begin(), analysis->flow.end(),
      [](const auto& a, const auto& b) { return a.meanSpeedCmS < b.meanSpeedCmS; });
  if (fastest == analysis->flow.end()) return std::nullopt;
  return analysis->filtered
      ->triggerTimesMs[static_cast<std::size_t>(fastest - analysis->flow.begin())];
}

std::vector<analysis::ParticleTrace> lumenPathlines(const CaseParameters& p,
                                                    const SegmentationResult* segmentation,
                                                    const AnalysisResult* analysis,
                                                    const Progress& progress) {
  const auto release = lumenReleaseMs(p, analysis);
  if (!segmentation || !release) return {};
  return voxelPathlines(p, *segmentation, *analysis, {}, p.quantification.lumenSeedSpacingMm,
                        *release, progress);
}

std::vector<std::vector<analysis::ParticleTrace>> planeStreamlines(
    const CaseParameters& p, const SegmentationResult* segmentation, const AnalysisResult* analysis,
    const Progress& progress) {
  if (!tracesPathlines(p, segmentation, analysis)) return {};
  const FlowSeries& filtered = *analysis->filtered;
  const auto& vessel = segmentation->segmentation.mask;
  const analysis::VelocityField field(filtered, analysis->rrIntervalMs, &vessel);
  std::vector<Eigen::Vector3d> seeds;  // the lattice once (each release repeats it)
  for (const auto& these : seedsPerPlane(p, field, filtered, vessel))
    for (const auto& seed : these)
      if (seed.timeMs == these.front().timeMs) seeds.push_back(seed.lps);
  std::vector<std::vector<analysis::ParticleTrace>> out;
  const std::size_t frames = filtered.frameCount();
  for (std::size_t f = 0; f < frames; ++f)
    out.push_back(analysis::streamlines(
        field, f, seeds, {},
        progress.part(double(f) / double(frames), double(f + 1) / double(frames))));
  return out;
}

std::vector<std::string> planesWithoutPathlineSeeds(const CaseParameters& p,
                                                    const SegmentationResult* segmentation,
                                                    const AnalysisResult* analysis) {
  if (!tracesPathlines(p, segmentation, analysis)) return {};
  const FlowSeries& filtered = *analysis->filtered;
  const auto& vessel = segmentation->segmentation.mask;
  const analysis::VelocityField field(filtered, analysis->rrIntervalMs, &vessel);
  const auto seeds = seedsPerPlane(p, field, filtered, vessel);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < seeds.size(); ++i)
    if (seeds[i].empty()) names.push_back(p.quantification.planes[i].name);
  return names;
}

namespace {

std::vector<analysis::PlaneVolume> planeVolumes(
    const CaseParameters& p, const std::vector<analysis::FlowThroughPlane>& flows) {
  std::vector<analysis::PlaneVolume> volumes;
  for (std::size_t i = 0; i < flows.size() && i < p.quantification.planes.size(); ++i)
    volumes.emplace_back(p.quantification.planes[i].name, flows[i].strokeVolumeMl);
  return volumes;
}

}  // namespace

std::vector<analysis::ConsistencyResult> planeConsistency(
    const CaseParameters& p, const std::vector<analysis::FlowThroughPlane>& flows) {
  try {
    return analysis::checkConsistency(planeVolumes(p, flows), p.quantification.consistencyChecks,
                                      p.quantification.consistencyWarningFraction);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("quantification.consistency.checks: ") + e.what());
  }
}

std::optional<double> planeQpQs(const CaseParameters& p,
                                const std::vector<analysis::FlowThroughPlane>& flows) {
  return analysis::qpQs(planeVolumes(p, flows));
}

std::string consistencyWarning(const analysis::ConsistencyResult& r, double warningFraction) {
  char text[512];
  std::snprintf(text, sizeof text,
                "flow consistency '%s': %.1f ml out against %.1f ml in, a bias of %+.1f %%, "
                "beyond the %.0f %% allowed (quantification.consistency.warning_fraction)",
                r.check.name.c_str(), r.outletsMl, r.inletMl, 100.0 * r.relativeBias,
                100.0 * warningFraction);
  return text;
}

std::string planeFlowWarning(const analysis::FlowThroughPlane& flow) {
  const int percent = static_cast<int>(std::lround(100.0 * flow.netFlowShare));
  return "the net flow through it is only " + std::to_string(percent) +
         " % of the blood's flow there: it may lie along the vessel or across vessels of "
         "opposite flow, so its forward direction and regurgitant fraction are uncertain";
}

MeasurementPlaneParameters planeAcrossLine(const PatientSlice& slice,
                                           const Eigen::Vector3d& fromLps,
                                           const Eigen::Vector3d& toLps) {
  const Eigen::Vector3d line = toLps - fromLps;
  if (line.norm() < slice.pixelMm)
    throw InputError("a measurement plane needs a line at least one pixel (" +
                     std::to_string(slice.pixelMm) + " mm) long across the vessel");
  MeasurementPlaneParameters plane;
  plane.centreLpsMm = 0.5 * (fromLps + toLps);
  plane.normalLps = sliceNormal(slice).cross(line).normalized();
  plane.radiusMm = 0.5 * line.norm();
  return plane;
}

MeasurementPlaneParameters alongNetFlow(MeasurementPlaneParameters plane,
                                        const FlowSeries& corrected,
                                        const std::vector<std::uint8_t>& vessel,
                                        double rrIntervalMs) {
  if (!planeFlow(corrected, vessel, plane, rrIntervalMs).forwardAlongGivenNormal) {
    plane.normalLps = -plane.normalLps;
    // The turned plane's u axis is the old one reversed (analysis::planeAxes), v stays.
    for (auto& point : plane.lumenContourMm) point.x() = -point.x();
  }
  return plane;
}

std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> diskTrace(
    const MeasurementPlaneParameters& plane, const PatientSlice& slice) {
  const Eigen::Vector3d n = plane.normalLps.normalized(), m = sliceNormal(slice);
  const Eigen::Vector3d along = n.cross(m);      // the line both planes hold
  if (along.norm() < 1e-6) return std::nullopt;  // parallel planes
  const Eigen::Vector3d u = along.normalized();
  const Eigen::Vector3d w = n.cross(u);  // in the disk, across the line
  // The line is where c + alpha w meets the slice's plane.
  const double alpha = m.dot(slice.topLeftLps - plane.centreLpsMm) / m.dot(w);
  if (std::abs(alpha) >= plane.radiusMm) return std::nullopt;
  const double halfChord = std::sqrt(plane.radiusMm * plane.radiusMm - alpha * alpha);
  const Eigen::Vector3d middle = plane.centreLpsMm + alpha * w;
  return std::make_pair(middle - halfChord * u, middle + halfChord * u);
}

}  // namespace flowlens::pipeline
