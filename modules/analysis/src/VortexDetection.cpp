#include "flowlens/analysis/VortexDetection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>

#include "flowlens/analysis/CriterionNoise.h"
#include "flowlens/analysis/VesselBox.h"
#include "flowlens/analysis/VortexCoreLines.h"
#include "flowlens/analysis/VortexCriteria.h"

namespace flowlens::analysis {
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

// Where another criterion is strong, per frame: the voxels of its regions past its seed level
// (a region's core, where it has to reach to count). A region must hold one of them to count.
struct Confirmation {
  std::string name;
  std::vector<std::vector<std::uint8_t>> core;  // per frame, per voxel
};

Confirmation coresOf(const CriterionResult& c) {
  Confirmation out{c.name(), {}};
  for (std::size_t f = 0; f < c.regions.size(); ++f) {
    const FloatVolume values = c.field.dense(f);
    std::vector<std::uint8_t> core(values.size(), 0);
    const auto& labels = c.regions[f].labels;
    for (std::size_t k = 0; k < labels.voxels().size(); ++k) {
      const std::size_t v = labels.voxels()[k];
      const double seed = c.regionLevels[f][static_cast<std::size_t>(labels.labels()[k] - 1)].seed;
      core[v] = c.side() == analysis::VortexSide::Below ? values[v] < seed : values[v] > seed;
    }
    out.core.push_back(std::move(core));
  }
  return out;
}

// The regions of `frame` (at `level`, within `mask`) that `keep` accepts (all without it).
analysis::FrameVortexRegions keptRegions(const VolumeGeometry& g, const FloatVolume& values,
                                         const std::vector<std::uint8_t>& mask, double level,
                                         analysis::VortexSide side, std::size_t minVoxels,
                                         std::size_t f, const KeepRegion& keep) {
  auto frame = analysis::vortexRegions(g, values, mask, level, side, minVoxels);
  std::vector<bool> kept(frame.regions.size(), true);
  for (std::size_t r = 0; keep && r < kept.size(); ++r) kept[r] = keep(f, frame, r);
  if (std::find(kept.begin(), kept.end(), false) == kept.end()) return frame;
  // Again inside the kept regions only, so that labels and volumes stay consistent.
  std::vector<std::uint8_t> inKept(mask.size(), 0);
  for (std::size_t k = 0; k < frame.labels.voxels().size(); ++k)
    inKept[frame.labels.voxels()[k]] = kept[static_cast<std::size_t>(frame.labels.labels()[k] - 1)];
  return analysis::vortexRegions(g, values, inKept, level, side, minVoxels);
}

// For each voxel of `regions`, the label of the core (a region of `cores`, inside them) it is
// nearest to, in 26-connected steps through the regions' voxels; 0 elsewhere.
std::vector<int> nearestCore(const VolumeGeometry& g, const analysis::FrameVortexRegions& regions,
                             const analysis::FrameVortexRegions& cores) {
  std::vector<int> out(g.voxelCount(), 0);
  std::vector<std::uint8_t> inRegion(g.voxelCount(), 0);
  for (const std::size_t v : regions.labels.voxels()) inRegion[v] = 1;
  std::vector<std::size_t> front;
  for (std::size_t k = 0; k < cores.labels.voxels().size(); ++k) {
    out[cores.labels.voxels()[k]] = cores.labels.labels()[k];
    front.push_back(cores.labels.voxels()[k]);
  }
  while (!front.empty()) {  // breadth first: each ring of voxels one step further out
    std::vector<std::size_t> next;
    for (const std::size_t v : front) {
      const auto [i, j, k] = g.ijkOf(v);
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int a = i + di, b = j + dj, c = k + dk;
            if (a < 0 || b < 0 || c < 0 || a >= g.size[0] || b >= g.size[1] || c >= g.size[2])
              continue;
            const std::size_t w = g.linearIndex(a, b, c);
            if (!inRegion[w] || out[w] != 0) continue;
            out[w] = out[v];
            next.push_back(w);
          }
    }
    front = std::move(next);
  }
  return out;
}

// Whether a value is on the vortex side of a level, and a fraction of an extreme as a level
// (on lambda2's scale; residual vorticity, linear in the gradient: its square root), never
// below the noise level.
struct LevelRule {
  analysis::VortexSide side;
  double noiseLevel;
  bool beyond(double value, double limit) const {
    return side == analysis::VortexSide::Below ? value < limit : value > limit;
  }
  double ofStrongest(double fraction, double strongest) const {
    const double scaled =
        (side == analysis::VortexSide::Below ? fraction : std::sqrt(fraction)) * strongest;
    return std::abs(scaled) > std::abs(noiseLevel) ? scaled : noiseLevel;
  }
};

// c.regions (at the noise level, tracked) cut down to the fractions of each core track's
// strongest extreme (VortexParameters: seed, extent, weakest track), their levels in
// c.regionLevels: each region's cores are its voxels past the extent fraction of its own
// extreme (two vortices that the noise level joins into one region are two cores), the cores
// are tracked over the cycle, and every voxel of a region belongs to its nearest core's track.
void keepByTrackLevels(CriterionResult& c, const VolumeGeometry& g, const LevelRule& rule,
                       const VortexParameters& v, std::size_t minVoxels,
                       const KeepRegion& confirmed) {
  const auto voxelCount = g.voxelCount();
  std::vector<analysis::FrameVortexRegions> cores;
  for (std::size_t f = 0; f < c.regions.size(); ++f) {
    const FloatVolume values = c.field.dense(f);
    const auto& frame = c.regions[f];
    std::vector<std::uint8_t> inCore(voxelCount, 0);
    for (std::size_t k = 0; k < frame.labels.voxels().size(); ++k) {
      const auto& r = frame.regions[static_cast<std::size_t>(frame.labels.labels()[k] - 1)];
      inCore[frame.labels.voxels()[k]] = rule.beyond(
          values[frame.labels.voxels()[k]], rule.ofStrongest(v.extentFraction, r.extremeValue));
    }
    cores.push_back(analysis::vortexRegions(g, values, inCore, rule.noiseLevel, c.side(), 1));
  }
  analysis::trackVortexRegions(cores, true);
  std::map<int, double> strongestOfTrack;
  for (const auto& frame : cores)
    for (const auto& r : frame.regions) {
      auto& strongest = strongestOfTrack[r.track];
      if (rule.beyond(r.extremeValue, strongest)) strongest = r.extremeValue;
    }
  const auto levelsOfTrack = [&](int track) {
    const double strongest = strongestOfTrack.at(track);
    return RegionLevels{rule.ofStrongest(v.extentFraction, strongest),
                        rule.ofStrongest(v.seedFraction, strongest)};
  };
  c.levelRule = "fractions of its track's strongest";
  std::vector<analysis::FrameVortexRegions> kept;
  std::vector<std::vector<RegionLevels>> keptLevels;
  for (std::size_t f = 0; f < c.regions.size(); ++f) {
    const FloatVolume values = c.field.dense(f);
    // A voxel is kept past its core track's extent level, when the core's extreme passes the
    // track's seed level and the track reaches the weakest track's fraction of the cycle's.
    const std::vector<int> coreAt = nearestCore(g, c.regions[f], cores[f]);
    std::vector<std::uint8_t> inside(voxelCount, 0);
    std::vector<int> trackAt(voxelCount, 0);
    for (const std::size_t voxel : c.regions[f].labels.voxels()) {
      if (coreAt[voxel] == 0) continue;
      const auto& core = cores[f].regions[static_cast<std::size_t>(coreAt[voxel] - 1)];
      const RegionLevels levels = levelsOfTrack(core.track);
      trackAt[voxel] = core.track;
      inside[voxel] = rule.beyond(strongestOfTrack.at(core.track),
                                  rule.ofStrongest(v.weakestTrackFraction, c.strongest)) &&
                      rule.beyond(core.extremeValue, levels.seed) &&
                      rule.beyond(values[voxel], levels.extent);
    }
    // Pieces the extent level splits off must reach the seed level and be confirmed too. A
    // piece of two tracks' voxels takes the track of its strongest voxel.
    const auto trackOf = [&](const analysis::FrameVortexRegions& pieces, std::size_t r) {
      int track = 0;
      double strongest = 0.0;
      for (std::size_t k = 0; k < pieces.labels.voxels().size(); ++k) {
        const std::size_t voxel = pieces.labels.voxels()[k];
        if (pieces.labels.labels()[k] == static_cast<std::int32_t>(r + 1) &&
            (track == 0 || rule.beyond(values[voxel], strongest))) {
          track = trackAt[voxel];
          strongest = values[voxel];
        }
      }
      return track;
    };
    auto pieces = keptRegions(
        g, values, inside, rule.noiseLevel, c.side(), minVoxels, f,
        [&](std::size_t frameIndex, const analysis::FrameVortexRegions& p, std::size_t r) {
          return rule.beyond(p.regions[r].extremeValue, levelsOfTrack(trackOf(p, r)).seed) &&
                 confirmed(frameIndex, p, r);
        });
    std::vector<RegionLevels> levels;
    for (std::size_t r = 0; r < pieces.regions.size(); ++r)
      levels.push_back(levelsOfTrack(trackOf(pieces, r)));
    kept.push_back(std::move(pieces));
    keptLevels.push_back(std::move(levels));
  }
  c.regions = std::move(kept);
  c.regionLevels = std::move(keptLevels);
  c.tracks = analysis::trackVortexRegions(c.regions, true);
}

// The level: an absolute one when given. Else the noise level, raised where that is higher to
// fractions of the strongest extreme of the region's own track (keepByTrackLevels). With a
// confirmation, only the regions it confirms count. Each kept region's levels are in
// c.regionLevels.
void findRegions(CriterionResult& c, const VolumeGeometry& g,
                 const std::vector<std::uint8_t>& vessel, std::optional<double> absolute,
                 double noiseLevel, const VortexParameters& v,
                 const std::optional<Confirmation>& confirmation) {
  const auto minVoxels = static_cast<std::size_t>(std::max(1, v.minRegionVoxels));
  const LevelRule rule{c.side(), noiseLevel};
  const KeepRegion confirmed = [&](std::size_t f, const analysis::FrameVortexRegions& frame,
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
  const double level = absolute.value_or(noiseLevel);
  c.levelRule = absolute ? "absolute" : "noise";
  c.level = c.seedLevel = level;
  c.regions.clear();
  c.regionLevels.clear();
  for (std::size_t f = 0; f < c.field.frameCount(); ++f) {
    c.regions.push_back(
        keptRegions(g, c.field.dense(f), vessel, level, c.side(), minVoxels, f, confirmed));
    c.regionLevels.emplace_back(c.regions.back().regions.size(), RegionLevels{level, level});
  }
  c.tracks = analysis::trackVortexRegions(c.regions, true);
  if (absolute) return;
  for (const auto& frame : c.regions)
    for (const auto& r : frame.regions)
      if (rule.beyond(r.extremeValue, c.strongest)) c.strongest = r.extremeValue;
  if (v.seedFraction > 0.0 || v.extentFraction > 0.0)
    keepByTrackLevels(c, g, rule, v, minVoxels, confirmed);
}

}  // namespace

double threeFrameSpanMs(const std::vector<double>& t, double rrIntervalMs) {
  const std::size_t n = t.size();
  // An RR interval that does not close the cycle after the last trigger cannot time the wrap.
  if (n == 0 || !(rrIntervalMs > t.back() - t.front()))
    return std::numeric_limits<double>::infinity();
  double widest = 0.0;
  for (std::size_t f = 0; f < n; ++f) {
    const double before = f > 0 ? t[f - 1] : t[n - 1] - rrIntervalMs;
    const double after = f + 1 < n ? t[f + 1] : t[0] + rrIntervalMs;
    widest = std::max(widest, after - before);
  }
  return widest;
}

VortexDetection detectVortices(const FlowSeries& s, const std::vector<std::uint8_t>& vessel,
                               const VelocityNoise& noise, const VortexParameters& v,
                               const GradientOptions& derivatives, double rrIntervalMs,
                               const Progress& progress) {
  VortexDetection result;
  auto& out = result.criteria;
  out.resize(v.residualVorticity ? 2 : 1);
  out[0].criterion = Criterion::Lambda2;
  out[0].gradient = "each frame's";
  if (v.residualVorticity) {
    out[1].criterion = Criterion::ResidualVorticity;
  }
  for (auto& c : out) c.field = MaskedField(vessel);
  result.q = MaskedField(vessel);
  result.vorticityMagnitude = MaskedField(vessel);
  const double sigma = noise.inDataCmS();
  const auto null = analysis::criterionNullLevels(
      analysis::gradientNoisePerCmS(s.geometry.spacingMm, derivatives, noise.smoothingSigmaVoxels),
      v.falseAlarmRate,
      // At least 20 draws beyond the level.
      std::max<std::size_t>(40000, static_cast<std::size_t>(std::ceil(20.0 / v.falseAlarmRate))));
  const double spanMs = s.frameCount() >= kTimeWeights.size()
                            ? threeFrameSpanMs(s.triggerTimesMs, rrIntervalMs)
                            : 0.0;
  const bool averageInTime = v.residualVorticity && s.frameCount() >= kTimeWeights.size() &&
                             spanMs <= v.residualVorticityTimeWindowMs;
  const double rvNoiseFraction = averageInTime ? timeAverageNoiseFraction(noise) : 1.0;
  const double rvNoiseLevel = null.residualVorticityPer1CmS * sigma * rvNoiseFraction;
  // The lowest level residual vorticity's regions can use (an absolute one may be lower).
  const double rvLowestLevel =
      std::min(rvNoiseLevel, v.residualVorticityLevel1PerS.value_or(rvNoiseLevel));
  const VesselBox box(s.geometry, vessel, derivatives);
  const auto* inBox = &box.vessel();
  const std::size_t frames = s.frameCount();
  const auto gradientOf = [&](std::size_t f) {
    return box.gradient(s.velocityCmS[f % frames], derivatives);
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
    const std::string span = std::to_string(static_cast<long>(std::lround(spanMs)));
    const std::string window =
        std::to_string(static_cast<long>(std::lround(v.residualVorticityTimeWindowMs)));
    out[1].gradient =
        averageInTime ? "averaged over frames f - 1, f, f + 1 (1/4, 1/2, 1/4), spanning at most " +
                            span + " ms"
        : s.frameCount() < kTimeWeights.size()
            ? std::string("each frame's (fewer than three frames)")
            : "each frame's (three frames span up to " + span + " ms, more than the " + window +
                  " ms window)";
    out[1].borderLayersLeftOut =
        analysis::noisyBorderLayers(derivatives, noise.smoothingSigmaVoxels);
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
    auto lines = analysis::vortexCoreLines(box.grid(), velocity,
                                           box.gradient(s.velocityCmS[f], derivatives), &inVortex);
    result.coreLines.push_back(std::move(lines));
  }
  return result;
}

}  // namespace flowlens::analysis

namespace flowlens::analysis {

const CriterionResult* VortexDetection::find(Criterion criterion) const {
  for (const auto& c : criteria)
    if (c.criterion == criterion) return &c;
  return nullptr;
}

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
  return {{"unit", unit()},
          {"vortex_side", side() == VortexSide::Below ? "below level" : "above level"},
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

}  // namespace flowlens::analysis
