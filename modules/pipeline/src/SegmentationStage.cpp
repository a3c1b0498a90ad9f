#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "Stages.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/StudyJson.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/io/VtpFile.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/segment/VesselSurface.h"

namespace fs = std::filesystem;

namespace flowlens::pipeline::detail {
namespace {

nlohmann::json vesselsJson(const std::vector<segment::Vessel>& vessels) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : vessels)
    out.push_back({{"label", v.label},
                   {"voxels", v.voxels},
                   {"volume_ml", v.volumeMl},
                   {"centroid_lps_mm", {v.centroidLps[0], v.centroidLps[1], v.centroidLps[2]}}});
  return out;
}

}  // namespace

const std::vector<std::string> kSegmentationFiles = {
    case_files::kSegmentation, case_files::kVesselSurface, case_files::kSegmentationReport};

SegmentationResult computeSegmentation(const FlowSeries& corrected, const CaseParameters& p,
                                       const Progress& progress) {
  SegmentationResult result;
  progress.report("segmentation", 0.0);
  auto& seg = result.segmentation;
  seg = segment::segmentVessels(corrected, p.segmentation);
  progress.throwIfCancelled();
  progress.report("vessel surface", 0.5);
  result.surface = segment::vesselSurface(corrected.geometry, seg.mask, p.surface);
  const double voxelMl = corrected.geometry.spacingMm.prod() / 1000.0;
  result.reportJson = {
      {"format", "FlowLens segmentation report"},
      {"parameters", sectionJson(p, "segmentation")},
      {"threshold_used",
       seg.methodUsed == p.segmentation.method ? "as asked" : "otsu (noise could not be measured)"},
      {"noise_sigma_magnitude_units", seg.noiseSigma},
      {"noise_source", seg.noiseSource},
      {"threshold_pcmra", seg.threshold},
      {"vessel_voxels", seg.voxels},
      {"vessel_volume_ml", static_cast<double>(seg.voxels) * voxelMl},
      {"coherent_flow_only_voxels", seg.coherentFlowOnlyVoxels},
      {"removed_voxels",
       {{"air_level_magnitude", seg.cleanUp.airLevelVoxels},
        {"field_of_view_edge", seg.cleanUp.edgeVoxels},
        {"specks", seg.cleanUp.speckVoxels}}},
      {"vessels", vesselsJson(seg.vessels)},
      {"surface_triangles", result.surface.triangles.size()},
      {"surface_frame", "LPS mm"}};
  progress.report("vessel surface", 1.0);
  return result;
}

// A vessel fills a few per cent of a 4D flow acquisition, a tight crop perhaps a third; more than
// half means the threshold found no background (a field with flow everywhere, a magnitude
// without air or static tissue), and the mask has no wall to draw.
constexpr double kMostVesselFraction = 0.5;

std::string segmentationCoverageWarning(const SegmentationResult& result) {
  const auto& s = result.segmentation;
  if (s.mask.empty()) return {};
  const double fraction = double(s.voxels) / double(s.mask.size());
  if (fraction <= kMostVesselFraction) return {};
  std::ostringstream w;
  w << "segmentation: the vessel mask covers " << std::lround(100.0 * fraction)
    << " % of the volume (" << s.voxels << " of " << s.mask.size()
    << " voxels), more than a vessel can: the threshold found no background, so the vessel "
       "surface ("
    << result.surface.triangles.size()
    << " triangles), the vortex regions and the flows are not to be trusted; check the "
       "magnitude series and --threshold";
  return w.str();
}

void writeSegmentationFiles(const SegmentationResult& result, const VolumeGeometry& grid,
                            const fs::path& dir) {
  const auto& seg = result.segmentation;
  FloatVolume labels(seg.labels.size());
  std::transform(seg.labels.begin(), seg.labels.end(), labels.begin(),
                 [](std::int32_t l) { return static_cast<float>(l); });
  io::writeVti(dir / case_files::kSegmentation, grid,
               {{"pcmra", {seg.pcmra}, {}, {}},
                {"vessel_mask", {}, seg.mask, {}},
                {"vessel_label", {labels}, {}, {}}});
  io::writeVtp(dir / case_files::kVesselSurface, result.surface);
  writeTextFileAtomically(dir / case_files::kSegmentationReport,
                          io::jsonText(result.reportJson) + "\n");
}

SegmentationResult loadSegmentation(const fs::path& entry, const VolumeGeometry& grid) {
  const auto vti = io::readVti(entry / case_files::kSegmentation);
  if (vti.geometry.size != grid.size)
    throw InputError("cached segmentation does not match the study grid: " +
                     (entry / case_files::kSegmentation).string());
  SegmentationResult result;
  auto& seg = result.segmentation;
  const auto& pcmra = vti.array("pcmra").at(0);
  seg.pcmra.assign(pcmra.begin(), pcmra.end());
  const auto& mask = vti.array("vessel_mask").at(0);
  const auto& labels = vti.array("vessel_label").at(0);
  seg.mask.resize(mask.size());
  seg.labels.resize(labels.size());
  for (std::size_t v = 0; v < mask.size(); ++v) {
    seg.mask[v] = mask[v] != 0.0f;
    seg.labels[v] = static_cast<std::int32_t>(labels[v]);
  }
  seg.voxels = static_cast<std::size_t>(std::count(seg.mask.begin(), seg.mask.end(), 1));
  result.surface = io::readVtp(entry / case_files::kVesselSurface).mesh;
  std::ifstream report(entry / case_files::kSegmentationReport);
  result.reportJson = nlohmann::json::parse(report);
  // The rest of the Segmentation as the report holds it.
  const auto& r = result.reportJson;
  seg.threshold = r.value("threshold_pcmra", 0.0);
  seg.noiseSigma = r.value("noise_sigma_magnitude_units", 0.0);
  seg.noiseSource = r.value("noise_source", std::string());
  seg.coherentFlowOnlyVoxels = r.value("coherent_flow_only_voxels", std::size_t{0});
  const auto removed = r.value("removed_voxels", nlohmann::json::object());
  seg.cleanUp.airLevelVoxels = removed.value("air_level_magnitude", std::size_t{0});
  seg.cleanUp.edgeVoxels = removed.value("field_of_view_edge", std::size_t{0});
  seg.cleanUp.speckVoxels = removed.value("specks", std::size_t{0});
  for (const auto& v : r.value("vessels", nlohmann::json::array())) {
    segment::Vessel vessel;
    vessel.label = v.value("label", 0);
    vessel.voxels = v.value("voxels", std::size_t{0});
    vessel.volumeMl = v.value("volume_ml", 0.0);
    const auto c = v.value("centroid_lps_mm", std::vector<double>{0, 0, 0});
    if (c.size() == 3) vessel.centroidLps = Eigen::Vector3d(c[0], c[1], c[2]);
    seg.vessels.push_back(vessel);
  }
  return result;
}

}  // namespace flowlens::pipeline::detail
