#include <algorithm>
#include <cmath>
#include <numbers>

#include "flowlens/core/ParallelFor.h"
#include "flowlens/segment/VesselSegmentation.h"

namespace flowlens::segment {

FloatVolume pcmra(const FlowSeries& s, PcmraVariant variant) {
  s.checkConsistent();
  const std::size_t n = s.geometry.voxelCount();
  const auto frames = static_cast<double>(s.frameCount());
  double venc = 1e300;
  for (const auto& axis : s.encoding) venc = std::min(venc, axis.vencCmS);
  FloatVolume out(n);
  parallelFor(0, n, [&](std::size_t v) {
    double sum = 0.0;
    for (std::size_t t = 0; t < s.frameCount(); ++t) {
      const double m = s.magnitude[t][v];
      double speed2 = 0.0;
      for (int c = 0; c < 3; ++c)
        speed2 += static_cast<double>(s.velocityCmS[t][c][v]) * s.velocityCmS[t][c][v];
      if (variant == PcmraVariant::MagnitudeWeighted) {
        sum += m * m * speed2;
      } else {
        sum += m * std::sin(std::numbers::pi * std::min(std::sqrt(speed2), venc) / (2.0 * venc));
      }
    }
    out[v] = static_cast<float>(variant == PcmraVariant::MagnitudeWeighted ? std::sqrt(sum / frames)
                                                                           : sum / frames);
  });
  return out;
}

}  // namespace flowlens::segment
