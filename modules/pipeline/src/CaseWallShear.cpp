#include "flowlens/pipeline/CaseWallShear.h"

#include <cmath>
#include <limits>

#include "flowlens/analysis/Statistics.h"
#include "flowlens/io/StudyJson.h"

namespace flowlens::pipeline {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

WallShearRegion regionOf(std::string name, const std::vector<std::size_t>& vertices,
                         const analysis::WallShear& shear) {
  WallShearRegion r;
  r.name = std::move(name);
  r.vertices = vertices.size();
  std::vector<double> values;
  for (const auto& frame : shear.perFramePa) {
    values.clear();
    for (const std::size_t v : vertices) values.push_back(frame[v].norm());
    r.medianPaPerFrame.push_back(analysis::summarise(values).median);
  }
  r.peakMedianPa = kNaN;
  for (std::size_t f = 0; f < r.medianPaPerFrame.size(); ++f)
    if (std::isfinite(r.medianPaPerFrame[f]) &&
        !(r.medianPaPerFrame[f] <= r.peakMedianPa)) {  // also replaces the initial NaN
      r.peakFrame = f;
      r.peakMedianPa = r.medianPaPerFrame[f];
    }
  const auto medianOf = [&](const std::vector<float>& perVertex) {
    values.clear();
    for (const std::size_t v : vertices) values.push_back(perVertex[v]);
    return analysis::summarise(values).median;
  };
  r.timeAveragedMedianPa = medianOf(shear.timeAveragedPa);
  r.oscillatoryIndexMedian = medianOf(shear.oscillatoryShearIndex);
  return r;
}

}  // namespace

analysis::WallShear caseWallShear(const CaseParameters& p, const SegmentationResult* segmentation,
                                  const AnalysisResult* analysis, const Progress& progress) {
  if (!segmentation || !analysis) return {};
  return analysis::wallShear(*analysis->filtered, segmentation->surface,
                             segmentation->segmentation.mask, p.quantification.wallShear,
                             p.quantification.blood, progress);
}

std::vector<WallShearRegion> wallShearRegions(const CaseParameters& p, const TriangleMesh& wall,
                                              const analysis::WallShear& shear) {
  std::vector<std::size_t> all(wall.pointsLps.size());
  for (std::size_t v = 0; v < all.size(); ++v) all[v] = v;
  std::vector<WallShearRegion> out{regionOf(kWholeWall, all, shear)};
  for (const auto& plane : p.quantification.planes) {
    const Eigen::Vector3d n = plane.normalLps.normalized();
    std::vector<std::size_t> band;
    for (const std::size_t v : all) {
      const Eigen::Vector3d d = wall.pointsLps[v].cast<double>() - plane.centreLpsMm;
      const double along = d.dot(n);
      if (std::abs(along) <= p.quantification.wallShearBandMm &&
          (d - along * n).norm() <= plane.radiusMm)
        band.push_back(v);
    }
    out.push_back(regionOf(plane.name, band, shear));
  }
  return out;
}

nlohmann::json wallShearJson(const CaseParameters& p, const std::vector<WallShearRegion>& regions,
                             const std::vector<double>& triggerTimesMs) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : regions) {
    nlohmann::json perFrame = nlohmann::json::array();
    for (const double v : r.medianPaPerFrame) perFrame.push_back(io::numberOrNull(v));
    const bool hasPeak = std::isfinite(r.peakMedianPa) && r.peakFrame < triggerTimesMs.size();
    list.push_back(
        {{"name", r.name},
         {"vertices", r.vertices},
         {"median_pa_per_frame", perFrame},
         {"peak_frame", hasPeak ? nlohmann::json(r.peakFrame) : nlohmann::json()},
         {"peak_trigger_time_ms",
          hasPeak ? nlohmann::json(triggerTimesMs[r.peakFrame]) : nlohmann::json()},
         {"peak_median_pa", io::numberOrNull(r.peakMedianPa)},
         {"time_averaged_median_pa", io::numberOrNull(r.timeAveragedMedianPa)},
         {"oscillatory_shear_index_median", io::numberOrNull(r.oscillatoryIndexMedian)}});
  }
  return {{"viscosity_mPa_s", p.quantification.blood.viscosityMPaS},
          {"profile_depth_voxels", p.quantification.wallShear.profileDepthVoxels},
          {"plane_band_mm", p.quantification.wallShearBandMm},
          {"regions", list}};
}

}  // namespace flowlens::pipeline
