#include "VortexDetection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>

#include "VesselBox.h"
#include "flowlens/analysis/CriterionNoise.h"
#include "flowlens/analysis/VortexCoreLines.h"
#include "flowlens/analysis/VortexCriteria.h"

namespace flowlens::pipeline::detail {
namespace {

// Residual vorticity's gradient is averaged over frames f - 1, f, f + 1 with these weights: a
// vortex that lasts a few frames keeps most of its strength while the noise falls.
constexpr std::array<float, 3> kTimeWeights = {0.25f, 0.5f, 0.25f};

// What the average leaves of the frames' noise: sqrt(sum w^2) = 0.61 for independent frames,
// more where neighbouring frames' noise is alike (lags 1 and 2, negative ones counted as 0), at
// most all of it (a weighted mean with weights summing to 1 is at most as noisy as its noisiest
// frame; after POD the frames' noise is not independent, and that bound is used).
double timeAverageNoiseFraction(const VelocityNoise& noise) {
  if (!noise.independentFrames) return 1.0;
  const auto& w = kTimeWeights;
  const double lag1 = std::max(0.0, noise.frameCorrelation.lag1);
  const double lag2 = std::max(0.0, noise.frameCorrelation.lag2);
  double variance =
      2.0 * lag1 * (double(w[0]) * w[1] + double(w[1]) * w[2]) + 2.0 * lag2 * double(w[0]) * w[2];
  for (float x : w) variance += double(x) * x;
  return std::sqrt(std::min(1.0, variance));
}

analysis::GradientField timeAverage(const analysis::GradientField& before,
                                    const analysis::GradientField& now,
                                    const analysis::GradientField& after) {
  analysis::GradientField out;
  for (std::size_t c = 0; c < out.components.size(); ++c) {
    out.components[c].resize(now.components[c].size());
    for (std::size_t i = 0; i < out.components[c].size(); ++i)
      out.components[c][i] = kTimeWeights[0] * before.components[c][i] +
                             kTimeWeights[1] * now.components[c][i] +
                             kTimeWeights[2] * after.components[c][i];
  }
  return out;
}

// The vessel less the grid's border layers where the derivative's noise is raised above the
// level's assumption (analysis::noisyBorderLayers): a vessel leaving the field of view there
// gave residual vorticity false regions that confirmed lambda2's. Only along axes of more than
// kBorderAxisFactor times the layers, so that a thin slab keeps its middle.
constexpr int kBorderAxisFactor = 4;

std::vector<std::uint8_t> awayFromGridBorder(const VolumeGeometry& g,
                                             const std::vector<std::uint8_t>& vessel, int layers) {
  std::array<int, 3> along{};
  for (int a = 0; a < 3; ++a) along[a] = g.size[a] > kBorderAxisFactor * layers ? layers : 0;
  std::vector<std::uint8_t> out = vessel;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const int idx[3] = {i, j, k};
        for (int a = 0; a < 3; ++a)
          if (std::min(idx[a], g.size[a] - 1 - idx[a]) < along[a]) out[g.linearIndex(i, j, k)] = 0;
      }
  return out;
}

// Which regions of a frame to keep (frame index, the frame's regions, region index).
using KeepRegion =
    std::function<bool(std::size_t, const analysis::FrameVortexRegions&, std::size_t)>;

// The regions past `level` in every frame, those that `keep` accepts (all without it), and
// their tracks.
void regionsAt(CriterionResult& c, const VolumeGeometry& g, const std::vector<std::uint8_t>& vessel,
               double level, std::size_t minVoxels, const KeepRegion& keep) {
  c.level = level;
  c.regions.clear();
  for (std::size_t f = 0; f < c.field.frameCount(); ++f) {
    const FloatVolume values = c.field.dense(f);
    auto frame = analysis::vortexRegions(g, values, vessel, level, c.side, minVoxels);
    std::vector<bool> kept(frame.regions.size(), true);
    for (std::size_t r = 0; keep && r < kept.size(); ++r) kept[r] = keep(f, frame, r);
    if (std::find(kept.begin(), kept.end(), false) != kept.end()) {
      // Again inside the kept regions only, so that labels and volumes stay consistent.
      std::vector<std::uint8_t> inKept(vessel.size(), 0);
      for (std::size_t k = 0; k < frame.labels.voxels().size(); ++k)
        inKept[frame.labels.voxels()[k]] =
            kept[static_cast<std::size_t>(frame.labels.labels()[k] - 1)];
      frame = analysis::vortexRegions(g, values, inKept, level, c.side, minVoxels);
    }
    c.regions.push_back(std::move(frame));
  }
  c.tracks = analysis::trackVortexRegions(c.regions, true);
}

// Where another criterion is strong, per frame: the voxels of its regions past its seed level
// (a region's core, where it has to reach to count). A region must hold one of them to count.
struct Confirmation {
  std::string name;
  std::vector<std::vector<std::uint8_t>> core;  // per frame, per voxel
};

Confirmation coresOf(const CriterionResult& c) {
  Confirmation out{c.name, {}};
  for (std::size_t f = 0; f < c.regions.size(); ++f) {
    const FloatVolume values = c.field.dense(f);
    std::vector<std::uint8_t> core(values.size(), 0);
    for (std::size_t v : c.regions[f].labels.voxels())
      core[v] =
          c.side == analysis::VortexSide::Below ? values[v] < c.seedLevel : values[v] > c.seedLevel;
    out.core.push_back(std::move(core));
  }
  return out;
}

// The level: an absolute one when given. Else the noise level, raised where that is higher to
// fractions of the strongest region's extreme over the cycle (on lambda2's scale, 1/s^2; for
// residual vorticity, linear in the gradient, their square roots): a region must reach
// `seedFraction` of it somewhere and extends down to `extentFraction` of it. With a
// confirmation, only the regions it confirms count, the strongest among them.
void findRegions(CriterionResult& c, const VolumeGeometry& g,
                 const std::vector<std::uint8_t>& vessel, std::optional<double> absolute,
                 double noiseLevel, const VortexParameters& v,
                 const std::optional<Confirmation>& confirmation) {
  const auto minVoxels = static_cast<std::size_t>(
      std::max(1.0, std::ceil(v.minRegionVolumeMl * 1000.0 / g.spacingMm.prod())));
  const auto beyond = [&](double value, double limit) {
    return c.side == analysis::VortexSide::Below ? value < limit : value > limit;
  };
  const auto confirmed = [&](std::size_t f, const analysis::FrameVortexRegions& frame,
                             std::size_t r) {
    if (!confirmation) return true;
    const auto label = static_cast<std::int32_t>(r + 1);
    const auto& core = confirmation->core[f];
    for (std::size_t k = 0; k < frame.labels.voxels().size(); ++k)
      if (frame.labels.labels()[k] == label && core[frame.labels.voxels()[k]]) return true;
    return false;
  };
  c.noiseLevel = noiseLevel;
  c.confirmedBy = confirmation
                      ? "holds a voxel of a " + confirmation->name + " region past its seed level"
                      : "";
  if (absolute) {
    c.levelRule = "absolute";
    c.seedLevel = *absolute;
    regionsAt(c, g, vessel, *absolute, minVoxels, confirmed);
    return;
  }
  c.levelRule = "noise";
  c.seedLevel = noiseLevel;
  regionsAt(c, g, vessel, noiseLevel, minVoxels, confirmed);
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
    c.seedLevel = seed;
    regionsAt(c, g, vessel, extent, minVoxels,
              [&](std::size_t f, const analysis::FrameVortexRegions& frame, std::size_t r) {
                return beyond(frame.regions[r].extremeValue, seed) && confirmed(f, frame, r);
              });
  }
}

}  // namespace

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
  out[0].gradient = "each frame's";
  if (v.residualVorticity) {
    out[1].name = "residual_vorticity";
    out[1].unit = "1/s";
    out[1].side = analysis::VortexSide::Above;
  }
  for (auto& c : out) c.field = MaskedField(vessel);
  result.q = MaskedField(vessel);
  result.vorticityMagnitude = MaskedField(vessel);
  const double sigma = noise.inDataCmS();
  const auto null = analysis::criterionNullLevels(
      analysis::gradientNoisePerCmS(s.geometry.spacingMm, p.derivatives,
                                    noise.smoothingSigmaVoxels),
      v.falseAlarmRate,
      // At least 20 draws beyond the level.
      std::max<std::size_t>(40000, static_cast<std::size_t>(std::ceil(20.0 / v.falseAlarmRate))));
  const bool averageInTime = v.residualVorticity && v.residualVorticityTimeAverage &&
                             s.frameCount() >= kTimeWeights.size();
  const double rvNoiseFraction = averageInTime ? timeAverageNoiseFraction(noise) : 1.0;
  const double rvNoiseLevel = null.residualVorticityPer1CmS * sigma * rvNoiseFraction;
  // The lowest level residual vorticity's regions can use (an absolute one may be lower).
  const double rvLowestLevel =
      std::min(rvNoiseLevel, v.residualVorticityLevel1PerS.value_or(rvNoiseLevel));
  const VesselBox box(s.geometry, vessel, p.derivatives);
  const auto* inBox = &box.vessel();
  const std::size_t frames = s.frameCount();
  const auto gradientOf = [&](std::size_t f) {
    return box.gradient(s.velocityCmS[f % frames], p.derivatives);
  };
  // Frames f - 1, f and f + 1 (the cycle periodic) while the time average needs them.
  analysis::GradientField previous, current = frames ? gradientOf(0) : analysis::GradientField{},
                                    next;
  if (averageInTime) previous = gradientOf(frames - 1);
  for (std::size_t f = 0; f < frames; ++f) {
    progress.throwIfCancelled();
    progress.report("vortex criteria", static_cast<double>(f) / static_cast<double>(frames));
    if (averageInTime) next = gradientOf(f + 1);
    out[0].field.addFrame(box.uncrop(analysis::lambda2Field(current, inBox)));
    result.q.addFrame(box.uncrop(analysis::qField(current, inBox)));
    const FloatVolume vorticity = analysis::vorticityMagnitudeField(current, inBox);
    if (v.residualVorticity) {
      const analysis::GradientField averaged =
          averageInTime ? timeAverage(previous, current, next) : analysis::GradientField{};
      const auto& forRv = averageInTime ? averaged : current;
      // Residual vorticity never exceeds |vorticity| (it is the largest |n . curl v| less a
      // non-negative strain term), so where |vorticity| stays below RV's noise level it cannot
      // reach the level: left at 0 there, which saves most of its cost in diastole.
      const FloatVolume averagedVorticity =
          averageInTime ? analysis::vorticityMagnitudeField(forRv, inBox) : FloatVolume{};
      const auto& rvVorticity = averageInTime ? averagedVorticity : vorticity;
      std::vector<std::uint8_t> canPass(inBox->size());
      for (std::size_t i = 0; i < canPass.size(); ++i)
        canPass[i] = (*inBox)[i] && rvVorticity[i] > rvLowestLevel;
      out[1].field.addFrame(box.uncrop(analysis::residualVorticityField(forRv, &canPass)));
    }
    result.vorticityMagnitude.addFrame(box.uncrop(vorticity));
    if (averageInTime) {
      previous = std::move(current);
      current = std::move(next);
    } else if (f + 1 < frames) {
      current = gradientOf(f + 1);
    }
  }
  progress.report("vortex criteria", 1.0);
  // lambda2's regions have the shape of the truth's own criterion, but lambda2 is not robust to
  // shear (noise on a shear layer gives it false regions): where residual vorticity is computed,
  // a lambda2 region counts only if it holds a residual-vorticity region's core (past its seed
  // level: the three-frame average spreads a region's edge into neighbouring frames and past
  // the vortex, its core much less).
  std::optional<Confirmation> byResidualVorticity;
  if (v.residualVorticity) {
    out[1].gradient =
        averageInTime ? "averaged over frames f - 1, f, f + 1 (1/4, 1/2, 1/4)" : "each frame's";
    out[1].borderLayersLeftOut =
        analysis::noisyBorderLayers(p.derivatives, noise.smoothingSigmaVoxels);
    findRegions(out[1], s.geometry,
                awayFromGridBorder(s.geometry, vessel, out[1].borderLayersLeftOut),
                v.residualVorticityLevel1PerS, rvNoiseLevel, v, std::nullopt);
    byResidualVorticity = coresOf(out[1]);
  }
  findRegions(out[0], s.geometry, vessel, v.lambda2Level1PerS2,
              null.lambda2Per1CmS2 * sigma * sigma, v, byResidualVorticity);
  // Core lines inside the lambda2 vortex regions only: in slow diastolic flow the swirl test
  // alone passes on noise almost everywhere. The gradient is recomputed (keeping all frames'
  // gradients would cost 36 bytes per voxel and frame).
  for (std::size_t f = 0; v.coreLines && f < s.frameCount(); ++f) {
    progress.throwIfCancelled();
    progress.report("vortex core lines",
                    static_cast<double>(f) / static_cast<double>(s.frameCount()));
    const auto inVortex = box.crop(out[0].regions[f].labels.mask(vessel.size()));
    std::array<FloatVolume, 3> velocity;
    for (int c = 0; c < 3; ++c) velocity[c] = box.crop(s.velocityCmS[f][c]);
    auto lines = analysis::vortexCoreLines(
        box.grid(), velocity, box.gradient(s.velocityCmS[f], p.derivatives), &inVortex);
    result.coreLines.push_back(std::move(lines));
  }
  return result;
}

}  // namespace flowlens::pipeline::detail

namespace flowlens::pipeline {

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
          {"confirmed_by", confirmedBy.empty() ? nlohmann::json() : nlohmann::json(confirmedBy)},
          {"gradient", gradient},
          {"grid_border_layers_left_out", borderLayersLeftOut},
          {"level_rule", levelRule},
          {"vortex_volume_ml_per_frame", volume},
          {"regions_per_frame", count},
          {"tracks", tracksJson}};
}

}  // namespace flowlens::pipeline
