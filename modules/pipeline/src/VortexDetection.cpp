#include "VortexDetection.h"

#include <algorithm>
#include <cmath>

#include "flowlens/analysis/CriterionNoise.h"
#include "flowlens/analysis/VortexCoreLines.h"
#include "flowlens/analysis/VortexCriteria.h"

namespace flowlens::pipeline::detail {
namespace {

// The regions past `level` in every frame; with a `seed` level, only those whose extreme
// passes it too (hysteresis). Then their tracks.
void regionsAt(CriterionResult& c, const VolumeGeometry& g, const std::vector<std::uint8_t>& vessel,
               double level, std::optional<double> seed, std::size_t minVoxels) {
  const auto beyond = [&](double value, double limit) {
    return c.side == analysis::VortexSide::Below ? value < limit : value > limit;
  };
  c.level = level;
  c.seedLevel = seed.value_or(level);
  c.regions.clear();
  for (std::size_t f = 0; f < c.field.frameCount(); ++f) {
    const FloatVolume values = c.field.dense(f);
    auto frame = analysis::vortexRegions(g, values, vessel, level, c.side, minVoxels);
    if (seed && std::any_of(frame.regions.begin(), frame.regions.end(),
                            [&](const auto& r) { return !beyond(r.extremeValue, *seed); })) {
      // Again inside the seeded regions only, so that labels and volumes stay consistent.
      std::vector<std::uint8_t> seeded(vessel.size(), 0);
      for (std::size_t k = 0; k < frame.labels.voxels().size(); ++k) {
        const auto& r = frame.regions[static_cast<std::size_t>(frame.labels.labels()[k] - 1)];
        seeded[frame.labels.voxels()[k]] = beyond(r.extremeValue, *seed);
      }
      frame = analysis::vortexRegions(g, values, seeded, level, c.side, minVoxels);
    }
    c.regions.push_back(std::move(frame));
  }
  c.tracks = analysis::trackVortexRegions(c.regions, true);
}

// The level: an absolute one when given. Else the noise level, raised where that is higher to
// fractions of the strongest region's extreme over the cycle (on lambda2's scale, 1/s^2; for
// residual vorticity, linear in the gradient, their square roots): a region must reach
// `seedFraction` of it somewhere and extends down to `extentFraction` of it.
void findRegions(CriterionResult& c, const VolumeGeometry& g,
                 const std::vector<std::uint8_t>& vessel, std::optional<double> absolute,
                 double noiseLevel, const VortexParameters& v) {
  const auto minVoxels = static_cast<std::size_t>(
      std::max(1.0, std::ceil(v.minRegionVolumeMl * 1000.0 / g.spacingMm.prod())));
  c.noiseLevel = noiseLevel;
  if (absolute) {
    c.levelRule = "absolute";
    regionsAt(c, g, vessel, *absolute, std::nullopt, minVoxels);
    return;
  }
  c.levelRule = "noise";
  regionsAt(c, g, vessel, noiseLevel, std::nullopt, minVoxels);
  for (const auto& frame : c.regions)
    for (const auto& r : frame.regions)
      c.strongest = c.side == analysis::VortexSide::Below ? std::min(c.strongest, r.extremeValue)
                                                          : std::max(c.strongest, r.extremeValue);
  const auto ofStrongest = [&](double fraction) {
    const double scaled =
        (c.side == analysis::VortexSide::Below ? fraction : std::sqrt(fraction)) * c.strongest;
    return std::abs(scaled) > std::abs(noiseLevel) ? scaled : noiseLevel;
  };
  const double extent = ofStrongest(v.extentFraction), seed = ofStrongest(v.seedFraction);
  if (extent != noiseLevel || seed != noiseLevel) {
    c.levelRule = "fractions of the strongest";
    regionsAt(c, g, vessel, extent, seed, minVoxels);
  }
}

// The velocity gradient of one frame with the velocity outside the vessel taken as 0, the
// no-slip wall: the Gaussian derivative reaches a few voxels past the mask, and there air's
// random phase (up to a VENC) or any other junk would enter the criteria.
analysis::GradientField vesselGradient(const FlowSeries& s, std::size_t frame,
                                       const std::vector<std::uint8_t>& vessel,
                                       const analysis::GradientOptions& options) {
  std::array<FloatVolume, 3> inside = s.velocityCmS[frame];
  for (auto& component : inside)
    for (std::size_t v = 0; v < vessel.size(); ++v)
      if (!vessel[v]) component[v] = 0.0f;
  return analysis::velocityGradient(s.geometry, inside, options, &vessel);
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
          {"noise_level", noiseLevel},
          {"strongest_past_noise", strongest},
          {"level", level},
          {"seed_level", seedLevel},
          {"level_rule", levelRule},
          {"vortex_volume_ml_per_frame", volume},
          {"regions_per_frame", count},
          {"tracks", tracksJson}};
}

VortexDetection detectVortices(const FlowSeries& s, const std::vector<std::uint8_t>& vessel,
                               const VelocityNoise& noise, const CaseParameters& p,
                               const Progress& progress) {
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
  for (auto& c : out) c.field = MaskedField(vessel);
  result.q = MaskedField(vessel);
  result.vorticityMagnitude = MaskedField(vessel);
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    progress.throwIfCancelled();
    progress.report("vortex criteria",
                    static_cast<double>(f) / static_cast<double>(s.frameCount()));
    const auto gradient = vesselGradient(s, f, vessel, p.derivatives);
    out[0].field.addFrame(analysis::lambda2Field(gradient, &vessel));
    result.q.addFrame(analysis::qField(gradient, &vessel));
    result.vorticityMagnitude.addFrame(analysis::vorticityMagnitudeField(gradient, &vessel));
    if (v.residualVorticity)
      out[1].field.addFrame(analysis::residualVorticityField(gradient, &vessel));
  }
  progress.report("vortex criteria", 1.0);
  const double sigma = noise.inDataCmS();
  const auto null = analysis::criterionNullLevels(
      analysis::gradientNoisePerCmS(s.geometry.spacingMm, p.derivatives,
                                    noise.smoothingSigmaVoxels),
      v.falseAlarmRate,
      // At least 20 draws beyond the level.
      std::max<std::size_t>(40000, static_cast<std::size_t>(std::ceil(20.0 / v.falseAlarmRate))));
  findRegions(out[0], s.geometry, vessel, v.lambda2Level1PerS2,
              null.lambda2Per1CmS2 * sigma * sigma, v);
  if (v.residualVorticity)
    findRegions(out[1], s.geometry, vessel, v.residualVorticityLevel1PerS,
                null.residualVorticityPer1CmS * sigma, v);
  // Core lines inside the lambda2 vortex regions only: in slow diastolic flow the swirl test
  // alone passes on noise almost everywhere. The gradient is recomputed (keeping all frames'
  // gradients would cost 36 bytes per voxel and frame).
  for (std::size_t f = 0; v.coreLines && f < s.frameCount(); ++f) {
    progress.throwIfCancelled();
    progress.report("vortex core lines",
                    static_cast<double>(f) / static_cast<double>(s.frameCount()));
    const std::vector<std::uint8_t> inVortex = out[0].regions[f].labels.mask(vessel.size());
    const auto gradient = vesselGradient(s, f, vessel, p.derivatives);
    result.coreLines.push_back(
        analysis::vortexCoreLines(s.geometry, s.velocityCmS[f], gradient, &inVortex));
  }
  return result;
}

}  // namespace flowlens::pipeline::detail
