#pragma once
// The layout of a processed case's directory (docs/outputs.md), in one place, and reading a case
// back from it: what the CLI's `render`, the workstation and the tests open.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flowlens/analysis/WallShearStress.h"
#include "flowlens/core/TriangleMesh.h"
#include "flowlens/io/StudyExport.h"

namespace flowlens::pipeline {

namespace case_files {
inline constexpr const char* kParameters = "parameters.json";
inline constexpr const char* kMetrics = "metrics.json";
inline constexpr const char* kStudy = io::kStudyJsonFile;  // the study's metadata
inline constexpr const char* kStudySeries = io::kStudySeriesFile;
inline constexpr const char* kStudyFrames = io::kStudyFramesFolder;
inline constexpr const char* kCorrection = "correction.json";
inline constexpr const char* kStaticMask = "static_mask.vti";
inline constexpr const char* kSegmentationReport = "segmentation.json";
inline constexpr const char* kCurves = "curves.csv";
inline constexpr const char* kVortexRegions = "vortex_regions.csv";
inline constexpr const char* kPodSpectrum = "pod_spectrum.csv";
inline constexpr const char* kAnalysisSeries = "analysis.pvd";  // the criteria's fields per frame
inline constexpr const char* kAnalysisFrames = "analysis";
inline constexpr const char* kVesselSurface = "vessel_surface.vtp";
inline constexpr const char* kPathlines = "pathlines.vtp";  // from the measurement planes
inline constexpr const char* kLumenPathlines = "pathlines_lumen.vtp";  // from the whole vessel
// Each frame's streamlines through the same seeds: the series, and
// "streamlines/streamlines_NNN.vtp".
inline constexpr const char* kStreamlineSeries = "streamlines.pvd";
std::string streamlineFrameFile(std::size_t frame);
// The vessel wall's shear stress per frame: the series, and "wall_shear_stress/frame_NNN.vtp".
inline constexpr const char* kWallShearSeries = "wall_shear_stress.pvd";
std::string wallShearFrameFile(std::size_t frame);
// The relative pressure in the vessel per frame (mmHg): the series, and
// "relative_pressure/frame_NNN.vti".
inline constexpr const char* kPressureSeries = "relative_pressure.pvd";
inline constexpr const char* kPressureFrames = "relative_pressure";
inline constexpr const char* kSegmentation =
    "segmentation.vti";  // pcmra, vessel_mask, vessel_label
// "vortices_<stem>.pvd": the series of a criterion's vortex surfaces (or "core_lines").
std::string vortexSeries(const std::string& stem);
// "vortices/<stem>_frame_NNN.vtp": one frame of it.
std::string vortexFrameFile(const std::string& stem, std::size_t frame);
}  // namespace case_files

// The frame with the largest vortex volume; the first of equals, 0 when there is none.
std::size_t frameOfLargestVortex(const std::vector<double>& volumePerFrameMl);

// A vortex surface split by track: the point array "track" decides each triangle's (by its
// first point); without it everything is track 1. The pieces share the points.
struct TrackSurface {
  int track = 1;
  TriangleMesh mesh;
};
std::vector<TrackSurface> surfacesByTrack(const TriangleMesh& mesh,
                                          const std::vector<float>* trackPerPoint);

// A case directory written by `process`.
class ProcessedCase {
 public:
  // Whether `dir` holds a processed case (its vessel surface).
  static bool isCase(const std::filesystem::path& dir);
  // Reads metrics.json; a case without it (or with a damaged one) has no metrics.
  explicit ProcessedCase(std::filesystem::path dir);
  const std::filesystem::path& directory() const { return dir_; }

  // metrics.json's vortices.primary_criterion, else analysis::kPrimaryCriterion's.
  std::string primaryCriterion() const;
  bool hasVortexSurfaces(const std::string& criterion) const;
  // The frame whose vortex volume of `criterion` is largest (metrics.json; 0 without it).
  std::size_t frameOfLargestVortex(const std::string& criterion) const;

  TriangleMesh vesselSurface() const;  // throws InputError
  // The frames' trigger times (analysis.pvd's) and the RR interval (metrics.json's), ms; throw
  // InputError for a case without them.
  std::vector<double> triggerTimesMs() const;
  double rrIntervalMs() const;
  // The wall shear stress `process` wrote on the vessel surface (wall_shear_stress.pvd, and TAWSS
  // and OSI on vessel_surface.vtp); no frames when the case has none (processed before it was
  // measured). Throws InputError for damaged files.
  analysis::WallShear wallShear() const;
  struct FrameSurfaces {
    std::size_t frames = 0;  // in the series
    double triggerTimeMs = 0.0;
    std::vector<TrackSurface> tracks;
  };
  // One frame's vortex surfaces of `criterion`; throws InputError naming the frame when the
  // series has no such frame.
  FrameSurfaces vortexSurfaces(const std::string& criterion, std::size_t frame) const;

 private:
  std::filesystem::path dir_;
  nlohmann::json metrics_;
};

}  // namespace flowlens::pipeline
