#pragma once
// A case's relative pressure: the field in its vessel (analysis/RelativePressure.h), referred to
// its first measurement plane, and the pressure drop from each plane to the next by the
// work-energy balance of the blood between them (analysis/WorkEnergyPressure.h). Measured on the
// results, like the planes. docs/methods/relative-pressure.md.

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "flowlens/analysis/RelativePressure.h"
#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/StageResults.h"

namespace flowlens::pipeline {

// The relative pressure field in the segmentation's vessel from the analysis' velocity (the
// filtered one) with p.quantification.blood; none while a result is missing. Cancellable.
std::optional<analysis::RelativePressure> caseRelativePressure(
    const CaseParameters& p, const SegmentationResult* segmentation, const AnalysisResult* analysis,
    const Progress& progress = {});

// Where the field is referred to: the centre of the first plane's lumen, as a catheter would read
// it (the centroid of the lumen voxels within half a voxel of the plane and within its radius, in
// the piece of the lumen nearest the plane's centre). None without planes or when the first
// plane cuts no vessel: each piece of the lumen then has mean 0.
struct PressureReference {
  std::string plane;
  Eigen::Vector3d pointLpsMm;
  std::int32_t piece;
};
std::optional<PressureReference> pressureReference(const CaseParameters& p,
                                                   const VolumeGeometry& grid,
                                                   const analysis::RelativePressure& field);

// The field of one frame for relative_pressure.pvd, mmHg: relative to the reference in the piece
// of the lumen it lies in, to the piece's mean elsewhere; NaN outside the vessel.
FloatVolume relativePressureMmHg(const VolumeGeometry& grid,
                                 const analysis::RelativePressure& field,
                                 const std::optional<PressureReference>& reference,
                                 std::size_t frame);

// From one plane to the next in p.quantification.planes: p(from) - p(to), positive where the
// pressure falls downstream.
struct PressureDrop {
  std::string from, to;
  std::vector<double> mmHgPerFrame;  // NaN where the flow is too small to measure it
  std::size_t peakFrame = 0;         // of the largest |drop|
  double peakMmHg;                   // the drop there, with its sign; NaN when none was measured
  double regionVolumeMl = 0.0;       // of the vessel between the two planes
  std::string notMeasured;           // why there is none (the vessel does not join the planes)
};
// In the segmentation's vessel from the analysis' filtered velocity; empty while a result is
// missing or with fewer than two planes.
std::vector<PressureDrop> pressureDrops(const CaseParameters& p,
                                        const SegmentationResult* segmentation,
                                        const AnalysisResult* analysis);

// metrics.json's "relative_pressure": blood's properties, the field's reference and each drop
// with the trigger time of its peak frame.
nlohmann::json pressureJson(const CaseParameters& p,
                            const std::optional<PressureReference>& reference,
                            const std::vector<PressureDrop>& drops,
                            const std::vector<double>& triggerTimesMs);

}  // namespace flowlens::pipeline
