#pragma once
// Measurement planes as the workstation places them, and the flow through them as the analysis
// stage measures it (on the corrected velocity, within the vessel, over the case's RR interval),
// so that a plane drawn in a slice view and the same plane given to `process --plane` give the
// same numbers.

#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flowlens/analysis/FlowConsistency.h"
#include "flowlens/analysis/FlowQuantification.h"
#include "flowlens/analysis/ParticleTraces.h"
#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/PatientSlice.h"
#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/StageResults.h"

namespace flowlens::pipeline {

// The plane as the analysis measures on it: its lumen the contour when it has one, else `vessel`
// (per voxel), which must outlive it.
analysis::MeasurementPlane measurementPlane(const MeasurementPlaneParameters& plane,
                                            const std::vector<std::uint8_t>& vessel);

// The flow through `plane` on `corrected` within `vessel` (per voxel), as metrics.json reports it.
analysis::FlowThroughPlane planeFlow(const FlowSeries& corrected,
                                     const std::vector<std::uint8_t>& vessel,
                                     const MeasurementPlaneParameters& plane, double rrIntervalMs);

// The flow through each plane on a case's results (empty while any of them is missing).
std::vector<analysis::FlowThroughPlane> planeFlows(
    const std::vector<MeasurementPlaneParameters>& planes, const CorrectionResult* correction,
    const SegmentationResult* segmentation, const AnalysisResult* analysis);

// Pathlines released from each of `p`'s planes (quantification.pathlines) through the analysis'
// filtered velocity within the vessel, for one RR interval each: empty while a result is missing,
// without planes or with a seed spacing of 0. Cancellable.
std::vector<analysis::ParticleTrace> planePathlines(const CaseParameters& p,
                                                    const SegmentationResult* segmentation,
                                                    const AnalysisResult* analysis,
                                                    const Progress& progress = {});

// Pathlines released at `frame`'s trigger time from the voxels of a region (`voxels`, linear
// indices: brushed voxels, a vortex's; empty: the whole vessel) on the planes' seed spacing
// (quantification.pathlines; analysis::regionSeeds), for one RR interval each, through the
// analysis' filtered velocity within the vessel: empty while a result is missing or with a seed
// spacing of 0. Cancellable.
std::vector<analysis::ParticleTrace> regionPathlines(
    const CaseParameters& p, const SegmentationResult* segmentation, const AnalysisResult* analysis,
    std::vector<std::uint32_t> voxels, std::size_t frame, const Progress& progress = {});

// When the vessel's pathlines are released (quantification.pathlines.lumen_release_ms, unset:
// the trigger time of the frame of the vessel's highest mean speed); none without the analysis or
// with lumen_seed_spacing_mm 0. InputError for a time beyond the RR interval.
std::optional<double> lumenReleaseMs(const CaseParameters& p, const AnalysisResult* analysis);
// Pathlines released then from the whole vessel, seeds lumen_seed_spacing_mm apart
// (analysis::regionSeeds), for one RR interval each, through the analysis' filtered velocity
// within the vessel: empty while a result is missing or with that spacing 0. Cancellable.
std::vector<analysis::ParticleTrace> lumenPathlines(const CaseParameters& p,
                                                    const SegmentationResult* segmentation,
                                                    const AnalysisResult* analysis,
                                                    const Progress& progress = {});

// Streamlines of each frame through the pathlines' seeds on the planes (their lattice, once:
// quantification.pathlines.seed_spacing_mm), both ways, in the analysis' filtered velocity
// within the vessel: [frame][trace]; empty where planePathlines is. Cancellable.
std::vector<std::vector<analysis::ParticleTrace>> planeStreamlines(
    const CaseParameters& p, const SegmentationResult* segmentation, const AnalysisResult* analysis,
    const Progress& progress = {});

// The planes of `p` on which no pathline seed lies in the vessel (named), so that none is traced
// from them; empty without results or with pathlines off.
std::vector<std::string> planesWithoutPathlineSeeds(const CaseParameters& p,
                                                    const SegmentationResult* segmentation,
                                                    const AnalysisResult* analysis);

// The consistency checks of `p` (quantification.consistency) on the planes' stroke volumes,
// `flows` one per p.quantification.planes; InputError when a check names no plane.
std::vector<analysis::ConsistencyResult> planeConsistency(
    const CaseParameters& p, const std::vector<analysis::FlowThroughPlane>& flows);
// Qp/Qs from planes named for it (analysis::qpQs), when there are.
std::optional<double> planeQpQs(const CaseParameters& p,
                                const std::vector<analysis::FlowThroughPlane>& flows);
// What a reader is told about a check flagged at `warningFraction`.
std::string consistencyWarning(const analysis::ConsistencyResult& result, double warningFraction);

// What a reader is told when the plane's net flow is near zero (flow.netFlowNearZero()): its
// forward direction and regurgitant fraction are not to be trusted.
std::string planeFlowWarning(const analysis::FlowThroughPlane& flow);

// The plane a line drawn across a vessel in `slice` stands for: it holds the line and the
// slice's normal (it stands upright on the slice), its centre is the line's midpoint and its
// radius half the line's length. The normal's sign is not yet chosen (see alongNetFlow). Throws
// InputError for a line shorter than a pixel.
MeasurementPlaneParameters planeAcrossLine(const PatientSlice& slice,
                                           const Eigen::Vector3d& fromLps,
                                           const Eigen::Vector3d& toLps);

// `plane` with its normal turned, when needed, so that it points the way the net flow over the
// cycle goes (the flow itself is measured in that sense whatever the normal: FlowQuantification.h);
// the workstation draws the plane's normal that way.
MeasurementPlaneParameters alongNetFlow(MeasurementPlaneParameters plane,
                                        const FlowSeries& corrected,
                                        const std::vector<std::uint8_t>& vessel,
                                        double rrIntervalMs);

// Where the plane's disk crosses `slice`'s plane: a segment (LPS mm), or nothing when the disk
// misses it or lies in it.
std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> diskTrace(
    const MeasurementPlaneParameters& plane, const PatientSlice& slice);

}  // namespace flowlens::pipeline
