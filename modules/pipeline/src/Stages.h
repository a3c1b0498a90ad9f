#pragma once
// Internal: the stages of a case, each computed in memory (StageResults.h), written as the case
// files into a directory (the export, and a stage cache entry), and read back from a cache
// entry.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/StageResults.h"

namespace flowlens::pipeline::detail {

// Import (a DICOM directory or an exported study) and correction.
FlowSeries importInput(const std::filesystem::path& input, const dicom::ImportOptions& options,
                       const Progress& progress);
CorrectionResult computeCorrection(const std::filesystem::path& input, const CaseParameters& p,
                                   const Progress& progress);
// The correction of a study already imported with p.import.
CorrectionResult computeCorrection(FlowSeries imported, const CaseParameters& p,
                                   const Progress& progress);
// study.pvd, study.json, frames/ (velocity, magnitude, wrap_count), correction.json,
// static_mask.vti (with an eddy fit). Needs `report` (a computed result).
void writeCorrectionFiles(const CorrectionResult& result, const std::filesystem::path& dir,
                          const Progress& progress);
CorrectionResult loadCorrection(const std::filesystem::path& entry);
extern const std::vector<std::string> kCorrectionFiles;
// The warning for a study whose eddy-current fit was asked for but refused (correction.json's
// eddy.applied false with its reason); empty otherwise.
std::string eddyNotAppliedWarning(const nlohmann::json& correctionReport);

// PCMRA segmentation, the vessels and the vessel surface.
SegmentationResult computeSegmentation(const FlowSeries& corrected, const CaseParameters& p,
                                       const Progress& progress);
// segmentation.vti (pcmra, vessel_mask, vessel_label), vessel_surface.vtp, segmentation.json.
void writeSegmentationFiles(const SegmentationResult& result, const VolumeGeometry& grid,
                            const std::filesystem::path& dir);
SegmentationResult loadSegmentation(const std::filesystem::path& entry, const VolumeGeometry& grid);
extern const std::vector<std::string> kSegmentationFiles;
// The warning for a vessel mask that covers more of the volume than a vessel can
// (kMostVesselFraction), naming the share and what to check; empty otherwise.
std::string segmentationCoverageWarning(const SegmentationResult& result);

// Filter, derivatives, vortex regions, flow in the vessel. Not cached: it is the stage whose
// parameters change most. `corrected` is shared with the result when no filter runs.
AnalysisResult computeAnalysis(const std::shared_ptr<const FlowSeries>& corrected,
                               const std::vector<std::uint8_t>& vessel, const CaseParameters& p,
                               const Progress& progress);
// analysis.pvd + analysis/, vortices_*.pvd + vortices/, pod_spectrum.csv, curves.csv,
// vortex_regions.csv. `planeFlows`: Case::planeFlows, one per p.quantification.planes.
void writeAnalysisFiles(const AnalysisResult& result, const CaseParameters& p,
                        const std::vector<analysis::FlowThroughPlane>& planeFlows,
                        const std::filesystem::path& dir, const Progress& progress);
// The analysis' part of metrics.json (the planes' flow included).
nlohmann::json analysisMetrics(const AnalysisResult& result, const CaseParameters& p,
                               const std::vector<analysis::FlowThroughPlane>& planeFlows);

}  // namespace flowlens::pipeline::detail
