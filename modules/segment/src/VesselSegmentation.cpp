#include "flowlens/segment/VesselSegmentation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "flowlens/core/Error.h"
#include "flowlens/core/NumberText.h"
#include "flowlens/core/ParallelFor.h"
#include "flowlens/preprocess/EddyCurrentCorrection.h"
#include "flowlens/preprocess/NoiseEstimate.h"

namespace flowlens::segment {
namespace {

// Each voxel's velocity noise per component and frame (cm/s): sigma_v from the magnitude noise
// and the voxel's time-averaged magnitude, at least the phase quantisation's; 0 without signal.
std::vector<float> velocityNoise(const FlowSeries& s, const preprocess::MagnitudeStatistics& m) {
  std::vector<float> out(s.geometry.voxelCount(), 0.0f);
  const double floorCmS = s.phaseQuantisationNoiseCmS();
  parallelFor(0, out.size(), [&](std::size_t v) {
    if (m.mean[v] > 0.0f)
      out[v] = static_cast<float>(
          std::max(preprocess::velocityNoiseCmS(s, m.noiseSigma, m.mean[v]), floorCmS));
  });
  return out;
}

// Whether voxel (i, j, k)'s velocity follows, frame by frame, the mean velocity T(t) of the
// vessel voxels in the 5 x 5 x 5 box around it: S = sum_t v(t) . T(t) against its noise. For a
// voxel of static tissue v(t) is noise independent of T, so z = S / (sigma_v |T|) is a standard
// normal whatever T is (|T| = sqrt(sum_t |T(t)|^2)); slow flow that moves with its neighbours
// over the cycle gives z ~ |v| sqrt(frames) / sigma_v even when it flows for a few frames only
// (a transient recirculation, whose mean over the cycle is near 0). The projection's RMS over
// the cycle, S / (|T| sqrt(frames)), must also pass twice the acceptable background offset: a
// residual offset would otherwise pass on noiseless data.
bool followsTheVessel(const FlowSeries& s, const std::vector<float>& noiseCmS,
                      const std::vector<std::uint8_t>& mask, int i, int j, int k, double factor) {
  constexpr int kReach = 2;
  const VolumeGeometry& g = s.geometry;
  const auto v = g.linearIndex(i, j, k);
  std::vector<std::size_t> box;
  for (int c = std::max(0, k - kReach); c <= std::min(g.size[2] - 1, k + kReach); ++c)
    for (int b = std::max(0, j - kReach); b <= std::min(g.size[1] - 1, j + kReach); ++b)
      for (int a = std::max(0, i - kReach); a <= std::min(g.size[0] - 1, i + kReach); ++a)
        if (const auto w = g.linearIndex(a, b, c); mask[w]) box.push_back(w);
  double along = 0.0, templateSquared = 0.0;
  for (std::size_t t = 0; t < s.frameCount(); ++t)
    for (int axis = 0; axis < 3; ++axis) {
      const auto& component = s.velocityCmS[t][axis];
      double mean = 0.0;
      for (const auto w : box) mean += component[w];
      mean /= static_cast<double>(box.size());
      along += component[v] * mean;
      templateSquared += mean * mean;
    }
  if (templateSquared <= 0.0) return false;
  const double projectionCmS = along / std::sqrt(templateSquared);
  const double frames = static_cast<double>(s.frameCount());
  return projectionCmS > factor * noiseCmS[v] &&
         projectionCmS > 2.0 * preprocess::kAcceptableBackgroundOffsetCmS * std::sqrt(frames);
}

// Grows `mask` by up to three voxel layers into neighbouring voxels with signal whose velocity
// follows that of the vessel beside them (followsTheVessel, z past `factor`): a sac's slow or
// transient flow, which the PCMRA threshold misses; noise does not follow its neighbours.
void growAlongCoherentFlow(const FlowSeries& s, const std::vector<float>& noiseCmS,
                           const std::vector<std::uint8_t>& signal, double factor,
                           std::vector<std::uint8_t>& mask) {
  // At most kGrowthLayers layers: a sac's slow rim or core is a few voxels thick, while chains of
  // noise voxels that happen to agree could otherwise creep into tissue.
  constexpr int kGrowthLayers = 3;
  const VolumeGeometry& g = s.geometry;
  for (int layer = 0; layer < kGrowthLayers; ++layer) {
    std::vector<std::uint8_t> added(mask.size(), 0);
    parallelFor(0, static_cast<std::size_t>(g.size[2]), [&](std::size_t kk) {
      const int k = static_cast<int>(kk);
      for (int j = 0; j < g.size[1]; ++j)
        for (int i = 0; i < g.size[0]; ++i) {
          const auto v = g.linearIndex(i, j, k);
          if (mask[v] || !signal[v]) continue;
          bool touches = false;
          for (int dk = -1; dk <= 1 && !touches; ++dk)
            for (int dj = -1; dj <= 1 && !touches; ++dj)
              for (int di = -1; di <= 1 && !touches; ++di) {
                const int a = i + di, b = j + dj, c = k + dk;
                touches = a >= 0 && b >= 0 && c >= 0 && a < g.size[0] && b < g.size[1] &&
                          c < g.size[2] && mask[g.linearIndex(a, b, c)];
              }
          if (touches && followsTheVessel(s, noiseCmS, mask, i, j, k, factor)) added[v] = 1;
        }
    });
    if (std::count(added.begin(), added.end(), 1) == 0) break;
    for (std::size_t v = 0; v < mask.size(); ++v) mask[v] |= added[v];
  }
}

std::vector<Vessel> describeVessels(const VolumeGeometry& g,
                                    const std::vector<std::int32_t>& labels) {
  std::vector<Vessel> out;
  for (std::size_t v = 0; v < labels.size(); ++v) {
    if (labels[v] <= 0) continue;
    if (static_cast<std::size_t>(labels[v]) > out.size())
      out.resize(static_cast<std::size_t>(labels[v]));
    auto& vessel = out[static_cast<std::size_t>(labels[v] - 1)];
    ++vessel.voxels;
    const auto ijk = g.ijkOf(v);
    vessel.centroidLps += g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2]));
  }
  for (std::size_t l = 0; l < out.size(); ++l) {
    out[l].label = static_cast<int>(l + 1);
    out[l].volumeMl = static_cast<double>(out[l].voxels) * g.spacingMm.prod() / 1000.0;
    if (out[l].voxels) out[l].centroidLps /= static_cast<double>(out[l].voxels);
  }
  return out;
}

// A border voxel is kept only where the vessel runs out of the field of view: its neighbour one
// step inward along each axis it borders is vessel too. A lone layer of voxels along the edge
// (partial volume, air or fold-over beside the border) is not.
std::size_t dropEdgeVoxels(const VolumeGeometry& g, std::vector<std::uint8_t>& mask) {
  std::vector<std::size_t> drop;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const auto v = g.linearIndex(i, j, k);
        if (!mask[v]) continue;
        const std::array<int, 3> at = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          if (g.size[a] < 3 || (at[a] != 0 && at[a] != g.size[a] - 1)) continue;
          std::array<int, 3> in = at;
          in[a] += at[a] == 0 ? 1 : -1;
          if (!mask[g.linearIndex(in[0], in[1], in[2])]) {
            drop.push_back(v);
            break;
          }
        }
      }
  for (const auto v : drop) mask[v] = 0;
  return drop.size();
}

// The clean-up after morphology and hole filling (MaskCleanUp), in its order: air, edge,
// specks. Closing and hole filling may take in voxels without signal; what is then left
// attached by an edge or a corner only, or cut off, is dropped as a speck.
MaskCleanUp cleanUpMask(const VolumeGeometry& g, const std::vector<std::uint8_t>& signal,
                        std::size_t minVesselVoxels, std::vector<std::uint8_t>& mask) {
  MaskCleanUp out;
  for (std::size_t v = 0; v < mask.size(); ++v)
    if (mask[v] && !signal[v]) {
      mask[v] = 0;
      ++out.airLevelVoxels;
    }
  out.edgeVoxels = dropEdgeVoxels(g, mask);
  const auto faceConnected = detail::labelComponents(g, mask, minVesselVoxels, false);
  for (std::size_t v = 0; v < mask.size(); ++v)
    if (mask[v] && faceConnected[v] == 0) {
      mask[v] = 0;
      ++out.speckVoxels;
    }
  return out;
}

}  // namespace

Segmentation segmentVessels(const FlowSeries& s, const SegmentationOptions& o) {
  Segmentation out;
  out.pcmra = pcmra(s, o.variant);
  // Air has a random phase, so its PCMRA can rival blood's: only voxels with signal (above three
  // times the noise floor) take part in the threshold and can be vessel.
  const preprocess::MagnitudeStatistics m = preprocess::magnitudeStatistics(s);
  out.noiseSigma = m.noiseSigma;
  out.noiseSource = preprocess::noiseSourceName(m.noiseSource);
  const double signalFloor = 3.0 * m.noiseSigma;
  FloatVolume candidates;
  for (std::size_t v = 0; v < out.pcmra.size(); ++v) {
    if (m.mean[v] > signalFloor) candidates.push_back(out.pcmra[v]);
  }
  if (candidates.empty()) throw InputError("no voxel has signal above the noise floor");
  out.methodUsed = o.method;
  if (o.method == ThresholdMethod::AboveNoise && m.noiseSigma > 0.0) {
    double venc = 1e300;
    for (const auto& axis : s.encoding) venc = std::min(venc, axis.vencCmS);
    const double noiseLevel = o.variant == PcmraVariant::MagnitudeWeighted
                                  ? std::sqrt(6.0) * venc * m.noiseSigma / std::numbers::pi
                                  : 1.128 * m.noiseSigma;
    out.threshold = o.parameter * noiseLevel;
  } else {
    if (o.method == ThresholdMethod::AboveNoise) out.methodUsed = ThresholdMethod::Otsu;
    out.threshold = threshold(candidates, out.methodUsed, o.parameter);
  }
  out.mask.resize(out.pcmra.size());
  std::vector<std::uint8_t> signal(out.mask.size()), bright(out.mask.size());
  for (std::size_t v = 0; v < out.mask.size(); ++v) {
    signal[v] = m.mean[v] > signalFloor;
    bright[v] = out.pcmra[v] > out.threshold;
    out.mask[v] = signal[v] && bright[v];
  }
  if (o.coherentFlowFactor > 0.0)
    growAlongCoherentFlow(s, velocityNoise(s, m), signal, o.coherentFlowFactor, out.mask);
  for (std::size_t v = 0; v < out.mask.size(); ++v)
    out.coherentFlowOnlyVoxels += out.mask[v] && !bright[v];
  if (std::count(out.mask.begin(), out.mask.end(), 1) == 0) {
    throw InputError("the PCMRA threshold " + std::to_string(out.threshold) + " selects no voxel");
  }
  if (o.closingRadiusVoxels > 0)
    out.mask = detail::close(s.geometry, out.mask, o.closingRadiusVoxels);
  if (o.sliceHoleMaxAreaMm2 > 0.0)
    out.mask = detail::fillSmallSliceHoles(s.geometry, out.mask, o.sliceHoleMaxAreaMm2);
  const double voxelMl = s.geometry.spacingMm.prod() / 1000.0;
  const auto minVesselVoxels =
      static_cast<std::size_t>(std::max(1.0, std::ceil(o.minVesselVolumeMl / voxelMl)));
  out.labels = detail::labelComponents(s.geometry, out.mask, minVesselVoxels);
  for (std::size_t v = 0; v < out.mask.size(); ++v) out.mask[v] = out.labels[v] > 0;
  if (o.fillHoles) out.mask = detail::fillHoles(s.geometry, out.mask);
  out.cleanUp = cleanUpMask(s.geometry, signal, minVesselVoxels, out.mask);
  // The vessels again: the clean-up may have cut one in two (each piece is at least the size
  // limit: smaller face-connected pieces went as specks).
  out.labels = detail::labelComponents(s.geometry, out.mask, minVesselVoxels);
  if (std::count(out.mask.begin(), out.mask.end(), 1) == 0)
    throw InputError("no vessel reaches the minimum volume of " +
                     shortestNumberText(o.minVesselVolumeMl) + " ml");
  out.vessels = describeVessels(s.geometry, out.labels);
  out.voxels = static_cast<std::size_t>(std::count(out.mask.begin(), out.mask.end(), 1));
  return out;
}

double dice(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t both = 0, sum = 0;
  for (std::size_t v = 0; v < a.size(); ++v) {
    both += a[v] && b[v];
    sum += (a[v] != 0) + (b[v] != 0);
  }
  return sum ? 2.0 * static_cast<double>(both) / static_cast<double>(sum) : 1.0;
}

}  // namespace flowlens::segment
