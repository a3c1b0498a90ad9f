#include "flowlens/analysis/FlowQuantification.h"

#include <algorithm>
#include <cmath>

#include "flowlens/core/Error.h"

namespace flowlens::analysis {
namespace {

constexpr double kMlSPerCmSMm2 = 0.01;  // (cm/s) * mm^2 = (cm/s) * 0.01 cm^2 = 0.01 cm^3/s

}  // namespace

FlowThroughPlane flowThroughPlane(const FlowSeries& s, const MeasurementPlane& plane,
                                  double rrIntervalMs) {
  if (!(plane.radiusMm > 0.0) || plane.normalLps.norm() < 1e-9) {
    throw InputError("measurement plane needs a positive radius and a non-zero normal");
  }
  if (s.frameCount() == 0 || !(rrIntervalMs > s.triggerTimesMs.back())) {
    throw InputError("RR interval must be longer than the last trigger time");
  }
  const auto& g = s.geometry;
  const Eigen::Vector3d n = plane.normalLps.normalized();
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = n.cross(helper).normalized(), e2 = n.cross(e1);
  const double step = g.spacingMm.minCoeff() / 4.0;
  const double area = step * step;
  // The sample points of the disk (and, with a mask, those whose nearest voxel is in it).
  std::vector<Eigen::Vector3d> points;
  const int half = static_cast<int>(std::ceil(plane.radiusMm / step));
  for (int a = -half; a <= half; ++a) {
    for (int b = -half; b <= half; ++b) {
      if (std::hypot(a * step, b * step) > plane.radiusMm) continue;
      const Eigen::Vector3d ijk = g.ijkFromLps(plane.centreLps + a * step * e1 + b * step * e2);
      if (plane.mask) {
        const long i = std::lround(ijk[0]), j = std::lround(ijk[1]), k = std::lround(ijk[2]);
        if (i < 0 || j < 0 || k < 0 || i >= g.size[0] || j >= g.size[1] || k >= g.size[2]) continue;
        if (!(*plane.mask)[g.linearIndex(static_cast<int>(i), static_cast<int>(j),
                                         static_cast<int>(k))])
          continue;
      }
      points.push_back(ijk);
    }
  }
  FlowThroughPlane out;
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    double flux = 0.0;
    for (const auto& ijk : points) {
      double vn = 0.0;
      for (int c = 0; c < 3; ++c) vn += n[c] * sampleTrilinear(g, s.velocityCmS[f][c].data(), ijk);
      flux += vn * area;
    }
    out.flowRateMlS.push_back(flux * kMlSPerCmSMm2);
    out.peakFlowRateMlS = std::max(out.peakFlowRateMlS, std::abs(out.flowRateMlS.back()));
  }
  // Each frame stands for the time until the next trigger (the last until the end of the RR).
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    const double next =
        f + 1 < s.frameCount() ? s.triggerTimesMs[f + 1] : rrIntervalMs + s.triggerTimesMs[0];
    const double volume = out.flowRateMlS[f] * (next - s.triggerTimesMs[f]) / 1000.0;
    out.strokeVolumeMl += volume;
    (volume >= 0.0 ? out.forwardVolumeMl : out.backwardVolumeMl) += std::abs(volume);
  }
  out.regurgitantFraction =
      out.forwardVolumeMl > 0.0 ? out.backwardVolumeMl / out.forwardVolumeMl : 0.0;
  return out;
}

}  // namespace flowlens::analysis
