#include "VortexCaseScore.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "TestSupport.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/phantom/Phantoms.h"

namespace fs = std::filesystem;

namespace flowlens::test {
namespace {

std::string spacingText(double mm) {
  std::ostringstream text;
  text << mm;
  return text.str();
}

// 1 within one voxel (26-neighbourhood) of a voxel of `mask`.
std::vector<std::uint8_t> grownByOneVoxel(const VolumeGeometry& g,
                                          const std::vector<std::uint8_t>& mask) {
  std::vector<std::uint8_t> out(mask.size(), 0);
  for (std::size_t v = 0; v < mask.size(); ++v) {
    if (!mask[v]) continue;
    const auto [i, j, k] = g.ijkOf(v);
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj, c = k + dk;
          if (a >= 0 && b >= 0 && c >= 0 && a < g.size[0] && b < g.size[1] && c < g.size[2])
            out[g.linearIndex(a, b, c)] = 1;
        }
  }
  return out;
}

}  // namespace

std::string vortexCaseName(const VortexCase& c) {
  return c.shape + "_snr" + std::to_string(static_cast<int>(c.snr)) +
         (c.tiltDeg == "0,0,0" ? "" : "_tilt" + c.tiltDeg) +
         (c.seed == 1 ? "" : "_seed" + std::to_string(c.seed)) +
         (c.spacingMm == 2.0 ? "" : "_" + spacingText(c.spacingMm) + "mm");
}

int runVortexCase(const std::string& cli, const VortexCase& c, const fs::path& dir,
                  const std::string& options, std::string* log) {
  const std::string phantom = cli + " phantom --out " + (dir / "case").string() + " --shape " +
                              c.shape + " --size 64x80x24 --spacing " + spacingText(c.spacingMm) +
                              "x" + spacingText(c.spacingMm) + "x" + spacingText(c.spacingMm) +
                              " --frames 16 --venc 150"
                              " --peak-velocity 100 --snr " +
                              std::to_string(c.snr) + " --tilt-deg " + c.tiltDeg + " --seed " +
                              std::to_string(c.seed) + " --eddy-order 1 --quiet";
  if (const int rc = runCommand(phantom, log); rc != 0) return rc;
  return runCommand(cli + " process " + (dir / "case" / "dicom").string() + " --out " +
                        (dir / "out").string() + " --no-cache --eddy-order 1 --quiet " + options,
                    log);
}

CaseScore scoreVortexCase(const fs::path& dir, double truthFraction) {
  nlohmann::json description;
  std::ifstream(dir / "case" / "phantom.json") >> description;
  auto flow = phantom::makePhantom(description["shape"].get<std::string>(),
                                   description["peak_speed_cm_per_s"].get<double>());
  const auto centre = description["centre_lps_mm"];
  flow->setCentre(
      Eigen::Vector3d(centre[0].get<double>(), centre[1].get<double>(), centre[2].get<double>()));
  std::vector<io::VtiContents> frames;
  for (const auto& e : io::readPvd(dir / "out" / "analysis.pvd"))
    frames.push_back(io::readVti(dir / "out" / e.relativeFile));
  const auto& g = frames.front().geometry;
  const auto perVortex = phantom::trueVortexMasksPerVortex(*flow, g, frames.size(), truthFraction);
  std::vector<std::vector<std::uint8_t>> truth = perVortex.front();
  for (std::size_t n = 1; n < perVortex.size(); ++n)
    for (std::size_t f = 0; f < truth.size(); ++f)
      for (std::size_t v = 0; v < truth[f].size(); ++v) truth[f][v] |= perVortex[n][f][v];
  std::vector<io::VolumeArray> truthArrays;
  for (std::size_t f = 0; f < truth.size(); ++f)
    truthArrays.push_back({"true_vortex_frame_" + std::to_string(f), {}, truth[f]});
  io::writeVti(dir / "true_vortex.vti", g, truthArrays);

  CaseScore out;
  const auto segmentation = io::readVti(dir / "out" / "segmentation.vti");
  const auto& vessel = segmentation.array("vessel_mask")[0];
  std::size_t trueVoxels = 0, trueInVessel = 0;
  for (const auto& frame : truth)
    for (std::size_t v = 0; v < frame.size(); ++v) {
      trueVoxels += frame[v];
      trueInVessel += frame[v] && vessel[v] > 0.5f;
    }
  if (trueVoxels)
    out.trueInVesselFraction = static_cast<double>(trueInVessel) / static_cast<double>(trueVoxels);
  for (const std::string criterion : {"lambda2", "residual_vorticity"}) {
    const auto& names = frames.front().names;
    if (std::find(names.begin(), names.end(), criterion + "_vortex") == names.end())
      continue;  // not computed (--no-residual-vorticity)
    auto& c = out.criteria[criterion];
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const auto& values = frames[f].array(criterion + "_vortex")[0];
      std::vector<std::uint8_t> detected(values.size());
      for (std::size_t v = 0; v < values.size(); ++v) detected[v] = values[v] > 0.5f;
      const auto s = phantom::scoreVortexDetection(g, truth[f], detected);
      const auto near = grownByOneVoxel(g, detected);
      for (const auto& vortex : perVortex) {
        std::size_t core = 0, found = 0;
        for (std::size_t v = 0; v < near.size(); ++v) {
          core += vortex[f][v] != 0;
          found += vortex[f][v] && near[v];
        }
        if (core < kEventVoxels) continue;
        ++c.events;
        c.eventsFound += found > 0;
      }
      c.total.trueVoxels += s.trueVoxels;
      c.total.detectedVoxels += s.detectedVoxels;
      c.total.recalled += s.recalled;
      c.total.confirmed += s.confirmed;
      c.falseRegions += s.falseRegions;
      ++c.frames;
      if (s.trueVoxels == 0) {
        ++c.freeFrames;
        c.falseRegionsInFreeFrames += s.falseRegions;
      }
    }
  }
  return out;
}

}  // namespace flowlens::test
