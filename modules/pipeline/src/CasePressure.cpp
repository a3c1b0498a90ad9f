#include "flowlens/pipeline/CasePressure.h"

#include <cmath>
#include <limits>

#include "flowlens/analysis/WorkEnergyPressure.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/StudyJson.h"
#include "flowlens/pipeline/PlaneFlow.h"

namespace flowlens::pipeline {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

std::optional<analysis::RelativePressure> caseRelativePressure(
    const CaseParameters& p, const SegmentationResult* segmentation, const AnalysisResult* analysis,
    const Progress& progress) {
  if (!segmentation || !analysis) return std::nullopt;
  return analysis::relativePressure(*analysis->filtered, segmentation->segmentation.mask,
                                    analysis->rrIntervalMs, p.quantification.blood, progress);
}

std::optional<PressureReference> pressureReference(const CaseParameters& p, const VolumeGeometry& g,
                                                   const analysis::RelativePressure& field) {
  if (p.quantification.planes.empty()) return std::nullopt;
  const MeasurementPlaneParameters& plane = p.quantification.planes.front();
  const Eigen::Vector3d n = plane.normalLps.normalized();
  const double halfVoxel = 0.5 * g.spacingMm.maxCoeff();
  // The lumen voxels of the plane's slab and disk, and the piece of the one nearest its centre.
  std::vector<std::size_t> voxels;
  std::int32_t piece = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < field.pieceOf.size(); ++v) {
    if (field.pieceOf[v] < 0) continue;
    const Eigen::Vector3d d = g.lpsOfVoxel(v) - plane.centreLpsMm;
    const double along = d.dot(n);
    if (std::abs(along) > halfVoxel || (d - along * n).norm() > plane.radiusMm) continue;
    voxels.push_back(v);
    if (d.norm() < nearest) {
      nearest = d.norm();
      piece = field.pieceOf[v];
    }
  }
  if (voxels.empty()) return std::nullopt;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (const std::size_t v : voxels)
    if (field.pieceOf[v] == piece) {
      sum += g.lpsOfVoxel(v);
      ++count;
    }
  Eigen::Vector3d point = sum / double(count);
  if (analysis::lumenPieceAt(g, field, point) != piece) {
    // A lumen that curves round its centroid (a plane across a bend): its voxel nearest it.
    double best = std::numeric_limits<double>::infinity();
    const Eigen::Vector3d centroid = point;
    for (const std::size_t v : voxels)
      if (field.pieceOf[v] == piece && (g.lpsOfVoxel(v) - centroid).norm() < best) {
        best = (g.lpsOfVoxel(v) - centroid).norm();
        point = g.lpsOfVoxel(v);
      }
  }
  return PressureReference{plane.name, point, piece};
}

FloatVolume relativePressureMmHg(const VolumeGeometry& grid,
                                 const analysis::RelativePressure& field,
                                 const std::optional<PressureReference>& reference,
                                 std::size_t frame) {
  FloatVolume out = field.pressurePa.dense(frame);
  const double referencePa =
      reference
          ? analysis::pressureAtPa(grid, field, frame, reference->piece, reference->pointLpsMm)
          : 0.0;
  for (std::size_t v = 0; v < out.size(); ++v) {
    if (field.pieceOf[v] < 0) {
      out[v] = std::numeric_limits<float>::quiet_NaN();
      continue;
    }
    const double offset = reference && field.pieceOf[v] == reference->piece ? referencePa : 0.0;
    out[v] = float((out[v] - offset) / analysis::kPaPerMmHg);
  }
  return out;
}

std::vector<PressureDrop> pressureDrops(const CaseParameters& p,
                                        const SegmentationResult* segmentation,
                                        const AnalysisResult* analysis) {
  std::vector<PressureDrop> out;
  if (!segmentation || !analysis) return out;
  const auto& planes = p.quantification.planes;
  const auto& vessel = segmentation->segmentation.mask;
  for (std::size_t i = 0; i + 1 < planes.size(); ++i) {
    PressureDrop drop;
    drop.from = planes[i].name;
    drop.to = planes[i + 1].name;
    drop.peakMmHg = kNaN;
    try {
      const analysis::WorkEnergyDrop balance = analysis::workEnergyDrop(
          *analysis->filtered, vessel, measurementPlane(planes[i], vessel),
          measurementPlane(planes[i + 1], vessel), analysis->rrIntervalMs, p.quantification.blood);
      drop.regionVolumeMl = balance.regionVolumeMl;
      for (std::size_t f = 0; f < balance.dropPaPerFrame.size(); ++f) {
        const double mmHg = balance.dropPaPerFrame[f] / analysis::kPaPerMmHg;
        drop.mmHgPerFrame.push_back(mmHg);
        if (std::isfinite(mmHg) && !(std::abs(mmHg) <= std::abs(drop.peakMmHg))) {
          drop.peakFrame = f;  // also replaces the initial NaN
          drop.peakMmHg = mmHg;
        }
      }
    } catch (const InputError& e) {
      drop.notMeasured = e.what();
    }
    out.push_back(std::move(drop));
  }
  return out;
}

nlohmann::json pressureJson(const CaseParameters& p,
                            const std::optional<PressureReference>& reference,
                            const std::vector<PressureDrop>& drops,
                            const std::vector<double>& triggerTimesMs) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& drop : drops) {
    nlohmann::json perFrame = nlohmann::json::array();
    for (const double v : drop.mmHgPerFrame) perFrame.push_back(io::numberOrNull(v));
    const bool measured = std::isfinite(drop.peakMmHg);
    list.push_back({{"from", drop.from},
                    {"to", drop.to},
                    {"drop_mmHg_per_frame", perFrame},
                    {"peak_drop_mmHg", io::numberOrNull(drop.peakMmHg)},
                    {"peak_frame", measured ? nlohmann::json(drop.peakFrame) : nlohmann::json()},
                    {"peak_time_ms", measured && drop.peakFrame < triggerTimesMs.size()
                                         ? nlohmann::json(triggerTimesMs[drop.peakFrame])
                                         : nlohmann::json()},
                    {"region_volume_ml", drop.regionVolumeMl},
                    {"not_measured", drop.notMeasured.empty() ? nlohmann::json()
                                                              : nlohmann::json(drop.notMeasured)}});
  }
  nlohmann::json ref;
  if (reference)
    ref = {{"plane", reference->plane},
           {"point_lps_mm",
            {reference->pointLpsMm.x(), reference->pointLpsMm.y(), reference->pointLpsMm.z()}}};
  return {{"method", "work-energy balance between planes; field by the pressure Poisson equation"},
          {"viscosity_mPa_s", p.quantification.blood.viscosityMPaS},
          {"density_kg_per_m3", p.quantification.blood.densityKgM3},
          {"field_reference", ref},
          {"drops", list}};
}

}  // namespace flowlens::pipeline
