#include "flowlens/analysis/FlowQuantification.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "flowlens/core/Error.h"

namespace flowlens::analysis {
namespace {

constexpr double kMlSPerCmSMm2 = 0.01;  // (cm/s) * mm^2 = (cm/s) * 0.01 cm^2 = 0.01 cm^3/s
constexpr int kSamplesPerVoxel = 4;     // the disk's grid step is min(spacing) / 4
constexpr int kPeakPatchPoints = 3;     // of the 5 points of a plus-shaped patch

// The peak of the through-plane velocities `vn` at the disk's points (grid index (a, b) each;
// each point's nearest voxel's value, so that one voxel sets at most the points nearest to it)
// by the plus-patch rule of FlowThroughPlane::peakThroughPlaneVelocityCmS. NaN: off the grid.
double patchPeak(const std::vector<std::array<int, 2>>& at, const std::vector<double>& vn) {
  std::map<std::array<int, 2>, double> byIndex;
  for (std::size_t p = 0; p < at.size(); ++p) byIndex[at[p]] = vn[p];
  double peak = 0.0;
  for (std::size_t p = 0; p < at.size(); ++p) {
    if (std::isnan(vn[p])) continue;
    std::array<double, 5> patch{};
    int n = 0;
    patch[n++] = vn[p];
    for (const auto& d : {std::array<int, 2>{kSamplesPerVoxel, 0},
                          {-kSamplesPerVoxel, 0},
                          {0, kSamplesPerVoxel},
                          {0, -kSamplesPerVoxel}}) {
      const auto it = byIndex.find({at[p][0] + d[0], at[p][1] + d[1]});
      if (it != byIndex.end() && !std::isnan(it->second)) patch[n++] = it->second;
    }
    if (n < kPeakPatchPoints) continue;
    std::nth_element(patch.begin(), patch.begin() + (kPeakPatchPoints - 1), patch.begin() + n,
                     std::greater<double>());
    peak = std::max(peak, patch[kPeakPatchPoints - 1]);
  }
  return peak;
}

}  // namespace

PlaneAxes planeAxes(const Eigen::Vector3d& n) {
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = n.cross(helper).normalized();
  return {u, n.cross(u)};
}

bool insideContour(const std::vector<Eigen::Vector2d>& contour, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = contour.size() - 1; i < contour.size(); j = i++) {
    const Eigen::Vector2d& a = contour[i];
    const Eigen::Vector2d& b = contour[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

PlaneSamples planeSamples(const VolumeGeometry& g, const MeasurementPlane& plane) {
  if (!(plane.radiusMm > 0.0) || plane.normalLps.norm() < 1e-9) {
    throw InputError("measurement plane needs a positive radius and a non-zero normal");
  }
  const Eigen::Vector3d n = plane.normalLps.normalized();
  const auto [e1, e2] = planeAxes(n);
  const bool byContour = plane.lumenContourMm && plane.lumenContourMm->size() >= 3;
  const double step = g.spacingMm.minCoeff() / kSamplesPerVoxel;
  PlaneSamples out;
  out.areaPerPointMm2 = step * step;
  const int half = static_cast<int>(std::ceil(plane.radiusMm / step));
  for (int a = -half; a <= half; ++a) {
    for (int b = -half; b <= half; ++b) {
      if (std::hypot(a * step, b * step) > plane.radiusMm) continue;
      const Eigen::Vector3d ijk = g.ijkFromLps(plane.centreLps + a * step * e1 + b * step * e2);
      const long i = std::lround(ijk[0]), j = std::lround(ijk[1]), k = std::lround(ijk[2]);
      const bool onGrid =
          i >= 0 && j >= 0 && k >= 0 && i < g.size[0] && j < g.size[1] && k < g.size[2];
      const std::size_t voxel =
          onGrid ? g.linearIndex(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k)) : 0;
      if (byContour ? !insideContour(*plane.lumenContourMm, Eigen::Vector2d(a * step, b * step))
                    : plane.mask && (!onGrid || !(*plane.mask)[voxel]))
        continue;
      out.ijk.push_back(ijk);
      out.gridIndex.push_back({a, b});
      out.nearestVoxel.push_back(onGrid ? voxel : std::numeric_limits<std::size_t>::max());
    }
  }
  return out;
}

FlowThroughPlane flowThroughPlane(const FlowSeries& s, const MeasurementPlane& plane,
                                  double rrIntervalMs) {
  const PlaneSamples samples = planeSamples(s.geometry, plane);
  if (s.frameCount() == 0 || !(rrIntervalMs > s.triggerTimesMs.back())) {
    throw InputError("RR interval must be longer than the last trigger time");
  }
  const auto& g = s.geometry;
  const Eigen::Vector3d n = plane.normalLps.normalized();
  const double area = samples.areaPerPointMm2;
  const auto& points = samples.ijk;
  const auto& gridIndex = samples.gridIndex;
  const auto& nearestVoxel = samples.nearestVoxel;  // the peak reads voxels, not blends
  // Along the given normal first; turned to the net flow's sense below.
  FlowThroughPlane out;
  out.lumenAreaMm2 = static_cast<double>(points.size()) * area;
  std::vector<std::vector<double>> through(s.frameCount(), std::vector<double>(points.size()));
  // The nearest voxel's through-plane velocity (NaN off the grid), for the peak.
  std::vector<std::vector<double>> throughVoxel = through;
  std::vector<double> speedFluxMlS(s.frameCount(), 0.0);  // integral of |v| over the disk
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    double flux = 0.0;
    for (std::size_t p = 0; p < points.size(); ++p) {
      Eigen::Vector3d v;
      for (int c = 0; c < 3; ++c) v[c] = sampleTrilinear(g, s.velocityCmS[f][c].data(), points[p]);
      through[f][p] = n.dot(v);
      const std::size_t voxel = nearestVoxel[p];
      throughVoxel[f][p] =
          voxel < g.voxelCount()
              ? n.dot(Eigen::Vector3d(s.velocityCmS[f][0][voxel], s.velocityCmS[f][1][voxel],
                                      s.velocityCmS[f][2][voxel]))
              : std::nan("");
      flux += through[f][p] * area;
      speedFluxMlS[f] += v.norm() * area * kMlSPerCmSMm2;
    }
    out.flowRateMlS.push_back(flux * kMlSPerCmSMm2);
  }
  // Each frame stands for the time until the next trigger (the last until the end of the RR).
  std::vector<double> durationS(s.frameCount());
  double net = 0.0, gross = 0.0;
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    const double next =
        f + 1 < s.frameCount() ? s.triggerTimesMs[f + 1] : rrIntervalMs + s.triggerTimesMs[0];
    durationS[f] = (next - s.triggerTimesMs[f]) / 1000.0;
    net += out.flowRateMlS[f] * durationS[f];
    gross += speedFluxMlS[f] * durationS[f];
  }
  out.netFlowShare = gross > 0.0 ? std::abs(net) / gross : 0.0;
  out.forwardAlongGivenNormal = net >= 0.0;
  const double sense = out.forwardAlongGivenNormal ? 1.0 : -1.0;
  out.forwardDirectionLps = sense * n;
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    double& rate = out.flowRateMlS[f];
    rate *= sense;
    for (double& vn : throughVoxel[f]) vn *= sense;
    const double volume = rate * durationS[f];
    out.strokeVolumeMl += volume;
    (volume >= 0.0 ? out.forwardVolumeMl : out.backwardVolumeMl) += std::abs(volume);
    out.peakFlowRateMlS = std::max(out.peakFlowRateMlS, rate);
    out.peakThroughPlaneVelocityCmSPerFrame.push_back(patchPeak(gridIndex, throughVoxel[f]));
    out.peakThroughPlaneVelocityCmS =
        std::max(out.peakThroughPlaneVelocityCmS, out.peakThroughPlaneVelocityCmSPerFrame.back());
  }
  out.regurgitantFraction =
      out.forwardVolumeMl > 0.0 ? out.backwardVolumeMl / out.forwardVolumeMl : 0.0;
  return out;
}

}  // namespace flowlens::analysis
