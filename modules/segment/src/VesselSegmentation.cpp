#include "flowlens/segment/VesselSegmentation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flowlens/core/Error.h"
#include "flowlens/preprocess/NoiseEstimate.h"

namespace flowlens::segment {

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
  for (std::size_t v = 0; v < out.mask.size(); ++v) {
    out.mask[v] = m.mean[v] > signalFloor && out.pcmra[v] > out.threshold;
  }
  if (std::count(out.mask.begin(), out.mask.end(), 1) == 0) {
    throw InputError("the PCMRA threshold " + std::to_string(out.threshold) + " selects no voxel");
  }
  if (o.closingRadiusVoxels > 0)
    out.mask = detail::close(s.geometry, out.mask, o.closingRadiusVoxels);
  if (o.keepComponents > 0)
    out.mask = detail::keepLargestComponents(s.geometry, out.mask, o.keepComponents);
  if (o.fillHoles) out.mask = detail::fillHoles(s.geometry, out.mask);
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
