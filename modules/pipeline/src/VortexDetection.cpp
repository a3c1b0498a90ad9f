#include "VortexDetection.h"

#include <algorithm>
#include <cmath>

#include "flowlens/analysis/VortexCoreLines.h"
#include "flowlens/analysis/VortexCriteria.h"

namespace flowlens::pipeline::detail {
namespace {

void findRegions(CriterionResult& c, const VolumeGeometry& g,
                 const std::vector<std::uint8_t>& interior, std::optional<double> absolute,
                 double relative, double minVolumeMl) {
  const auto minVoxels =
      static_cast<std::size_t>(std::max(1.0, std::ceil(minVolumeMl * 1000.0 / g.spacingMm.prod())));
  // The scale over the field's own voxels (the vessel), of those in `interior`.
  std::vector<const FloatVolume*> frames;
  for (std::size_t f = 0; f < c.field.frameCount(); ++f) frames.push_back(&c.field.values(f));
  c.robustScale = analysis::robustScale(frames, c.field.atVoxels(interior), c.side);
  const double sign = c.side == analysis::VortexSide::Below ? -1.0 : 1.0;
  c.levelRule = absolute ? "absolute" : "relative";
  c.level = absolute ? *absolute : sign * relative * c.robustScale;
  c.regions.clear();
  for (std::size_t f = 0; f < c.field.frameCount(); ++f) {
    if (!absolute && c.robustScale <= 0.0) {
      // Nothing on the vortex side of 0 anywhere: no level, no region.
      c.regions.push_back({});
      continue;
    }
    c.regions.push_back(
        analysis::vortexRegions(g, c.field.dense(f), interior, c.level, c.side, minVoxels));
  }
  c.tracks = analysis::trackVortexRegions(c.regions, true);
}

// The vessel without its outermost voxel layer (6-neighbour erosion): vortex regions stay at
// least half a voxel inside the wall, where the smoothed vessel surface lies, and the one-sided
// wall derivatives do not seed them.
std::vector<std::uint8_t> interiorOf(const VolumeGeometry& g, const std::vector<std::uint8_t>& m) {
  std::vector<std::uint8_t> out(m.size(), 0);
  for (int k = 0; k < g.size[2]; ++k) {
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const auto v = g.linearIndex(i, j, k);
        if (!m[v]) continue;
        const auto inside = [&](int a, int b, int c) {
          return a >= 0 && b >= 0 && c >= 0 && a < g.size[0] && b < g.size[1] && c < g.size[2] &&
                 m[g.linearIndex(a, b, c)];
        };
        out[v] = inside(i - 1, j, k) && inside(i + 1, j, k) && inside(i, j - 1, k) &&
                 inside(i, j + 1, k) && inside(i, j, k - 1) && inside(i, j, k + 1);
      }
    }
  }
  return out;
}

}  // namespace

nlohmann::json CriterionResult::summary() const {
  nlohmann::json tracksJson = nlohmann::json::array();
  for (const auto& t : tracks) {
    tracksJson.push_back({{"track", t.track},
                          {"frames", t.frames},
                          {"persistence_fraction", static_cast<double>(t.frames.size()) /
                                                       static_cast<double>(field.frameCount())},
                          {"max_volume_ml", t.maxVolumeMl}});
  }
  std::vector<double> volume;
  std::vector<std::size_t> count;
  for (const auto& r : regions) {
    volume.push_back(r.vortexVolumeMl);
    count.push_back(r.regions.size());
  }
  return {{"unit", unit},
          {"vortex_side", side == analysis::VortexSide::Below ? "below level" : "above level"},
          {"robust_scale", robustScale},
          {"level", level},
          {"level_rule", levelRule},
          {"vortex_volume_ml_per_frame", volume},
          {"regions_per_frame", count},
          {"tracks", tracksJson}};
}

VortexDetection detectVortices(const FlowSeries& s, const std::vector<std::uint8_t>& vessel,
                               const CaseParameters& p, const Progress& progress) {
  const auto& v = p.vortices;
  VortexDetection result;
  auto& out = result.criteria;
  out.resize(v.residualVorticity ? 2 : 1);
  out[0].name = "lambda2";
  out[0].unit = "1/s^2";
  out[0].side = analysis::VortexSide::Below;
  if (v.residualVorticity) {
    out[1].name = "residual_vorticity";
    out[1].unit = "1/s";
    out[1].side = analysis::VortexSide::Above;
  }
  const auto interior = interiorOf(s.geometry, vessel);
  for (auto& c : out) c.field = MaskedField(vessel);
  result.q = MaskedField(vessel);
  result.vorticityMagnitude = MaskedField(vessel);
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    progress.throwIfCancelled();
    progress.report("vortex criteria",
                    static_cast<double>(f) / static_cast<double>(s.frameCount()));
    const auto gradient =
        analysis::velocityGradient(s.geometry, s.velocityCmS[f], p.derivatives, &vessel);
    out[0].field.addFrame(analysis::lambda2Field(gradient, &vessel));
    result.q.addFrame(analysis::qField(gradient, &vessel));
    result.vorticityMagnitude.addFrame(analysis::vorticityMagnitudeField(gradient, &vessel));
    if (v.residualVorticity)
      out[1].field.addFrame(analysis::residualVorticityField(gradient, &vessel));
  }
  progress.report("vortex criteria", 1.0);
  findRegions(out[0], s.geometry, interior, v.lambda2Level1PerS2, v.lambda2RelativeLevel,
              v.minRegionVolumeMl);
  if (v.residualVorticity)
    findRegions(out[1], s.geometry, interior, v.residualVorticityLevel1PerS,
                v.residualVorticityRelativeLevel, v.minRegionVolumeMl);
  // Core lines inside the lambda2 vortex regions only: in slow diastolic flow the swirl test
  // alone passes on noise almost everywhere. The gradient is recomputed (keeping all frames'
  // gradients would cost 36 bytes per voxel and frame).
  for (std::size_t f = 0; v.coreLines && f < s.frameCount(); ++f) {
    progress.throwIfCancelled();
    progress.report("vortex core lines",
                    static_cast<double>(f) / static_cast<double>(s.frameCount()));
    const std::vector<std::uint8_t> inVortex = out[0].regions[f].labels.mask(vessel.size());
    const auto gradient =
        analysis::velocityGradient(s.geometry, s.velocityCmS[f], p.derivatives, &vessel);
    result.coreLines.push_back(
        analysis::vortexCoreLines(s.geometry, s.velocityCmS[f], gradient, &inVortex));
  }
  return result;
}

}  // namespace flowlens::pipeline::detail
