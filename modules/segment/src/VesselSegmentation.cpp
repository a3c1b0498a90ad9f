#include "flowlens/segment/VesselSegmentation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"
#include "flowlens/preprocess/EddyCurrentCorrection.h"
#include "flowlens/preprocess/NoiseEstimate.h"

namespace flowlens::segment {
namespace {

// The time-averaged velocity of each voxel and its length in units of its own noise (sigma_v /
// sqrt(frames), at least the phase quantisation's); 0 where the length is below twice the
// acceptable background offset or the voxel has no signal.
struct MeanFlow {
  std::vector<Eigen::Vector3f> meanCmS;
  std::vector<float> sigmas;
};

MeanFlow meanFlow(const FlowSeries& s, const preprocess::MagnitudeStatistics& m) {
  MeanFlow out{std::vector<Eigen::Vector3f>(s.geometry.voxelCount(), Eigen::Vector3f::Zero()),
               std::vector<float>(s.geometry.voxelCount(), 0.0f)};
  const double frames = static_cast<double>(s.frameCount());
  const double floorCmS = s.phaseQuantisationStepCmS() / std::sqrt(12.0);
  const double offsetFloorCmS = 2.0 * preprocess::kAcceptableBackgroundOffsetCmS;
  parallelFor(0, out.sigmas.size(), [&](std::size_t v) {
    if (m.mean[v] <= 0.0f) return;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t t = 0; t < s.frameCount(); ++t)
      for (int c = 0; c < 3; ++c) mean[c] += s.velocityCmS[t][c][v];
    mean /= frames;
    out.meanCmS[v] = mean.cast<float>();
    const double sigma =
        std::max(preprocess::velocityNoiseCmS(s, m.noiseSigma, m.mean[v]), floorCmS) /
        std::sqrt(frames);
    if (mean.norm() > offsetFloorCmS) out.sigmas[v] = static_cast<float>(mean.norm() / sigma);
  });
  return out;
}

// Grows `mask` by up to three voxel layers into neighbouring voxels with signal whose mean flow
// passes `factor` sigmas and points within 60 degrees of the mean flow of their neighbours already
// in the mask: a sac's slow flow is smooth, noise points anywhere.
void growAlongCoherentFlow(const VolumeGeometry& g, const MeanFlow& flow,
                           const std::vector<std::uint8_t>& signal, double factor,
                           std::vector<std::uint8_t>& mask) {
  // At most kGrowthLayers layers: a sac's slow rim or core is a few voxels thick, while chains of
  // noise voxels that happen to agree could otherwise creep into tissue.
  constexpr int kGrowthLayers = 3;
  for (int layer = 0; layer < kGrowthLayers; ++layer) {
    std::vector<std::size_t> added;
    for (int k = 0; k < g.size[2]; ++k)
      for (int j = 0; j < g.size[1]; ++j)
        for (int i = 0; i < g.size[0]; ++i) {
          const auto v = g.linearIndex(i, j, k);
          if (mask[v] || !signal[v] || flow.sigmas[v] <= factor) continue;
          Eigen::Vector3f around = Eigen::Vector3f::Zero();
          for (int dk = -1; dk <= 1; ++dk)
            for (int dj = -1; dj <= 1; ++dj)
              for (int di = -1; di <= 1; ++di) {
                const int a = i + di, b = j + dj, c = k + dk;
                if (a < 0 || b < 0 || c < 0 || a >= g.size[0] || b >= g.size[1] || c >= g.size[2])
                  continue;
                const auto w = g.linearIndex(a, b, c);
                if (mask[w]) around += flow.meanCmS[w];
              }
          const Eigen::Vector3f& own = flow.meanCmS[v];
          if (around.dot(own) > 0.5f * around.norm() * own.norm()) added.push_back(v);
        }
    for (const auto v : added) mask[v] = 1;
    if (added.empty()) break;
  }
}

void fillLabels(const VolumeGeometry& g, const std::vector<std::uint8_t>& filled,
                std::vector<std::int32_t>& labels) {
  // Holes are enclosed, so sweeping until no voxel changes reaches all of them.
  for (bool changed = true; changed;) {
    changed = false;
    for (int k = 0; k < g.size[2]; ++k)
      for (int j = 0; j < g.size[1]; ++j)
        for (int i = 0; i < g.size[0]; ++i) {
          const auto v = g.linearIndex(i, j, k);
          if (!filled[v] || labels[v] > 0) continue;
          for (int a = 0; a < 3 && labels[v] == 0; ++a)
            for (int d : {-1, 1}) {
              std::array<int, 3> n = {i, j, k};
              n[a] += d;
              if (n[a] < 0 || n[a] >= g.size[a]) continue;
              const auto w = labels[g.linearIndex(n[0], n[1], n[2])];
              if (w > 0) {
                labels[v] = w;
                changed = true;
                break;
              }
            }
        }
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
  const MeanFlow flow = meanFlow(s, m);
  std::vector<std::uint8_t> signal(out.mask.size()), bright(out.mask.size());
  for (std::size_t v = 0; v < out.mask.size(); ++v) {
    signal[v] = m.mean[v] > signalFloor;
    bright[v] = out.pcmra[v] > out.threshold;
    out.mask[v] = signal[v] && bright[v];
  }
  if (o.coherentFlowFactor > 0.0)
    growAlongCoherentFlow(s.geometry, flow, signal, o.coherentFlowFactor, out.mask);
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
  out.labels = detail::labelComponents(
      s.geometry, out.mask,
      static_cast<std::size_t>(std::max(1.0, std::ceil(o.minVesselVolumeMl / voxelMl))));
  for (std::size_t v = 0; v < out.mask.size(); ++v) out.mask[v] = out.labels[v] > 0;
  if (o.fillHoles) {
    // A hole is filled with the label of the vessel around it (any labelled neighbour: the
    // vessels do not touch).
    const auto filled = detail::fillHoles(s.geometry, out.mask);
    fillLabels(s.geometry, filled, out.labels);
    out.mask = filled;
  }
  if (std::count(out.mask.begin(), out.mask.end(), 1) == 0)
    throw InputError("no vessel reaches the minimum volume of " +
                     std::to_string(o.minVesselVolumeMl) + " ml");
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
