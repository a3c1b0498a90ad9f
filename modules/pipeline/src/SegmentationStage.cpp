#include <algorithm>
#include <fstream>

#include "Stages.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/io/VtpFile.h"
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

VesselResult segmentationStage(const FlowSeries& corrected, const std::string& correctionKey,
                               const CaseParameters& p, const StageCache& cache,
                               const fs::path& out, const Progress& progress) {
  const std::string key = stageKey("segmentation", correctionKey, sectionJson(p, "segmentation"));
  VesselResult result;
  bool computed = false;
  result.run = cachedStage(
      "segmentation", key, cache, out,
      {"segmentation.vti", "vessel_surface.vtp", "segmentation.json"}, [&] {
        computed = true;
        progress.report("segmentation", 0.0);
        const auto seg = segment::segmentVessels(corrected, p.segmentation);
        progress.throwIfCancelled();
        progress.report("vessel surface", 0.5);
        const auto surface = segment::vesselSurface(corrected.geometry, seg.mask, p.surface);
        FloatVolume labels(seg.labels.size());
        std::transform(seg.labels.begin(), seg.labels.end(), labels.begin(),
                       [](std::int32_t l) { return static_cast<float>(l); });
        io::writeVti(out / "segmentation.vti", corrected.geometry,
                     {{"pcmra", {seg.pcmra}, {}, {}},
                      {"vessel_mask", {}, seg.mask, {}},
                      {"vessel_label", {labels}, {}, {}}});
        io::writeVtp(out / "vessel_surface.vtp", surface);
        const double voxelMl = corrected.geometry.spacingMm.prod() / 1000.0;
        result.report = {{"format", "FlowLens segmentation report"},
                         {"parameters", sectionJson(p, "segmentation")},
                         {"threshold_used", seg.methodUsed == p.segmentation.method
                                                ? "as asked"
                                                : "otsu (noise could not be measured)"},
                         {"noise_sigma_magnitude_units", seg.noiseSigma},
                         {"noise_source", seg.noiseSource},
                         {"threshold_pcmra", seg.threshold},
                         {"vessel_voxels", seg.voxels},
                         {"vessel_volume_ml", static_cast<double>(seg.voxels) * voxelMl},
                         {"coherent_flow_only_voxels", seg.coherentFlowOnlyVoxels},
                         {"vessels", vesselsJson(seg.vessels)},
                         {"surface_triangles", surface.triangles.size()},
                         {"surface_frame", "LPS mm"}};
        writeTextFileAtomically(out / "segmentation.json", result.report.dump(2) + "\n");
        result.mask = seg.mask;
        progress.report("vessel surface", 1.0);
      });
  if (!computed) {
    const auto vti = io::readVti(out / "segmentation.vti");
    const auto& mask = vti.array("vessel_mask").at(0);
    if (vti.geometry.size != corrected.geometry.size)
      throw InputError("cached segmentation does not match the study grid: " +
                       (out / "segmentation.vti").string());
    result.mask.resize(mask.size());
    for (std::size_t v = 0; v < mask.size(); ++v) result.mask[v] = mask[v] != 0.0f;
    std::ifstream report(out / "segmentation.json");
    result.report = nlohmann::json::parse(report);
  }
  return result;
}

}  // namespace flowlens::pipeline::detail
