#include "flowlens/analysis/WorkEnergyPressure.h"

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "PeriodicFrames.h"
#include "SiUnits.h"
#include "flowlens/analysis/VelocityGradient.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/Geometry.h"

namespace flowlens::analysis {
namespace {

using namespace detail;  // SiUnits.h

// A plane's disk, with its normal turned so that the region between the planes lies on the
// side it points away from (the outlet) or towards (the inlet).
struct Disk {
  Eigen::Vector3d centre, normal;
  double radiusMm;
  double signedDistance(const Eigen::Vector3d& x) const { return (x - centre).dot(normal); }
  // Whether the step from a to b crosses the disk.
  bool crossedBy(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    const double sa = signedDistance(a), sb = signedDistance(b);
    if ((sa > 0.0) == (sb > 0.0)) return false;
    const Eigen::Vector3d x = a + (b - a) * (sa / (sa - sb));
    return (x - centre).norm() <= radiusMm;
  }
};

Disk diskOf(const MeasurementPlane& plane) {
  return {plane.centreLps, plane.normalLps.normalized(), plane.radiusMm};
}

struct Region {
  std::vector<std::size_t> voxels;
  // The signed distance to the outlet's disk of a region voxel next to it (its side of it).
  double outletSide = 0.0;
  // Why the region is no closed segment of vessel between the two disks: it reaches the grid's
  // faces (a vessel leaving the field of view), or passes round a disk (one smaller than the
  // lumen) and meets it from both sides. Empty when it is one.
  std::string open;
};

bool onGridFace(const VolumeGeometry& g, std::size_t v) {
  const auto ijk = g.ijkOf(v);
  for (int a = 0; a < 3; ++a)
    if (ijk[a] == 0 || ijk[a] == g.size[a] - 1) return true;
  return false;
}

// The lumen voxels reached from the inlet disk's `side` (+1 or -1 along its normal) by
// 6-neighbour steps within the lumen that cross neither disk; none when the fill never meets
// the outlet's disk.
std::optional<Region> regionFrom(const VolumeGeometry& g, const std::vector<std::uint8_t>& lumen,
                                 const Disk& inlet, const Disk& outlet, double side) {
  const double slabMm = g.spacingMm.maxCoeff();
  std::vector<std::uint8_t> seen(lumen.size(), 0);
  std::vector<std::size_t> stack;
  for (std::size_t v = 0; v < lumen.size(); ++v) {
    if (!lumen[v]) continue;
    const Eigen::Vector3d x = g.lpsOfVoxel(v);
    const double s = side * inlet.signedDistance(x);
    if (s > 0.0 && s <= slabMm && (x - inlet.centre).norm() <= inlet.radiusMm + slabMm) {
      seen[v] = 1;
      stack.push_back(v);
    }
  }
  Region region;
  bool metOutlet = false;
  bool outletFrom[2] = {false, false};  // met from its negative, positive side
  const std::array<std::ptrdiff_t, 3> stride = {1, g.size[0],
                                                std::ptrdiff_t(g.size[0]) * g.size[1]};
  while (!stack.empty()) {
    const std::size_t v = stack.back();
    stack.pop_back();
    region.voxels.push_back(v);
    if (onGridFace(g, v)) region.open = "the vessel between them leaves the field of view";
    const auto ijk = g.ijkOf(v);
    const Eigen::Vector3d x = g.lpsOfVoxel(v);
    for (int axis = 0; axis < 3; ++axis)
      for (const int sense : {-1, 1}) {
        const int to = ijk[axis] + sense;
        if (to < 0 || to >= g.size[axis]) continue;
        const auto n = std::size_t(std::ptrdiff_t(v) + sense * stride[axis]);
        if (!lumen[n]) continue;
        // Crossings first, also towards voxels already reached: a fill that passed round a disk
        // meets it from the wrong side there.
        const Eigen::Vector3d y = g.lpsOfVoxel(n);
        if (inlet.crossedBy(x, y)) {
          if (side * inlet.signedDistance(x) <= 0.0)
            region.open =
                "the vessel passes round the first plane's disk: make it as wide as "
                "the lumen";
          continue;
        }
        if (outlet.crossedBy(x, y)) {
          metOutlet = true;
          region.outletSide = outlet.signedDistance(x);
          outletFrom[region.outletSide > 0.0] = true;
          continue;
        }
        if (seen[n]) continue;
        seen[n] = 1;
        stack.push_back(n);
      }
  }
  if (!metOutlet) return std::nullopt;
  if (outletFrom[0] && outletFrom[1])
    region.open = "the vessel passes round the second plane's disk: make it as wide as the lumen";
  return region;
}

// The flow rate (m^3/s) through a disk's lumen points along its normal, in frame f. Each point's
// velocity is interpolated from the lumen's voxels only, as the region's energy is summed over
// them: the still voxels beyond the wall would otherwise take a share of a flow that reaches the
// wall (plug-like).
double flowThrough(const FlowSeries& series, const std::vector<std::uint8_t>& lumen,
                   const PlaneSamples& samples, const Eigen::Vector3d& normal, std::size_t f) {
  const VolumeGeometry& g = series.geometry;
  double flow = 0.0;
  const double area = samples.areaPerPointMm2 * kM2PerMm2;
  for (const Eigen::Vector3d& ijk : samples.ijk) {
    const TrilinearCorners cell = trilinearCorners(g, ijk);
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    double weights = 0.0;
    for (int c = 0; c < cell.count; ++c) {
      const auto [v, w] = cell.corners[std::size_t(c)];
      if (!lumen[v]) continue;
      for (int axis = 0; axis < 3; ++axis) u[axis] += w * series.velocityCmS[f][axis][v];
      weights += w;
    }
    if (weights <= 0.0) continue;
    flow += u.dot(normal) * kMPerSPerCmS / weights * area;
  }
  return flow;
}

}  // namespace

WorkEnergyDrop workEnergyDrop(const FlowSeries& series, const std::vector<std::uint8_t>& lumen,
                              const MeasurementPlane& inletPlane,
                              const MeasurementPlane& outletPlane, double rrIntervalMs,
                              const BloodProperties& blood) {
  const VolumeGeometry& g = series.geometry;
  const std::size_t frames = series.frameCount();
  if (lumen.size() != g.voxelCount())
    throw InputError("work-energy pressure drop: the lumen mask does not match the grid");
  if (frames < 3)
    throw InputError(
        "work-energy pressure drop: needs at least 3 frames over the cycle, the "
        "study has " +
        std::to_string(frames));
  if (!(rrIntervalMs > series.triggerTimesMs.back()))
    throw InputError(
        "work-energy pressure drop: the RR interval is not past the last trigger "
        "time");
  Disk inlet = diskOf(inletPlane), outlet = diskOf(outletPlane);
  // The region on whichever side of the inlet meets the outlet: a closed one before an open
  // one, the smaller should both be.
  std::optional<Region> region;
  double regionSide = 1.0;
  const auto better = [](const Region& a, const Region& b) {
    if (a.open.empty() != b.open.empty()) return a.open.empty();
    return a.voxels.size() < b.voxels.size();
  };
  for (const double side : {1.0, -1.0}) {
    auto candidate = regionFrom(g, lumen, inlet, outlet, side);
    if (candidate && (!region || better(*candidate, *region))) {
      region = std::move(candidate);
      regionSide = side;
    }
  }
  if (!region)
    throw InputError("work-energy pressure drop: the vessel does not join the two planes' disks");
  // The balance holds for blood that enters and leaves through the two disks only.
  if (!region->open.empty()) throw InputError("work-energy pressure drop: " + region->open);
  // Normals: the inlet's into the region, the outlet's out of it.
  inlet.normal *= regionSide;
  if (region->outletSide > 0.0) outlet.normal = -outlet.normal;

  MeasurementPlane in = inletPlane, out = outletPlane;
  in.normalLps = inlet.normal;
  out.normalLps = outlet.normal;
  const PlaneSamples inSamples = planeSamples(g, in), outSamples = planeSamples(g, out);

  const double voxelM3 = g.spacingMm.prod() * kM3PerMm3;
  const double viscosityPaS = blood.viscosityMPaS * kPaSPerMPaS;
  WorkEnergyDrop drop;
  drop.regionVolumeMl = double(region->voxels.size()) * g.spacingMm.prod() * kMlPerMm3;
  std::vector<double> kinetic(frames, 0.0);  // J
  for (std::size_t f = 0; f < frames; ++f) {
    const auto& u = series.velocityCmS[f];
    const GradientField jacobian = velocityGradient(g, u, {}, &lumen);  // 1/s
    double energy = 0.0, advected = 0.0, dissipated = 0.0;
    for (const std::size_t v : region->voxels) {
      const Eigen::Vector3d velocity =
          Eigen::Vector3d(u[0][v], u[1][v], u[2][v]) * kMPerSPerCmS;  // m/s
      const Eigen::Matrix3d j = jacobian.at(v);
      energy += 0.5 * velocity.squaredNorm() * voxelM3;
      // The kinetic energy the flow carries out of the region more than in, as the volume
      // integral of div(|u|^2 u / 2) = u . (J u) for a divergence-free flow: voxel values only,
      // where the planes' surface integral of |u|^2 u.n would interpolate a cube of the
      // velocity across a jet a few voxels wide (-16 % against -7 % on the stenosis phantom's
      // throat at 1.7 x 1.7 x 2.2 mm).
      advected += velocity.dot(j * velocity) * voxelM3;
      const Eigen::Matrix3d strain = 0.5 * (j + j.transpose());
      dissipated += 2.0 * viscosityPaS * strain.squaredNorm() * voxelM3;
    }
    kinetic[f] = blood.densityKgM3 * energy;
    drop.advectedW.push_back(blood.densityKgM3 * advected);
    drop.dissipatedW.push_back(dissipated);
    drop.flowRateM3S.push_back(0.5 * (flowThrough(series, lumen, inSamples, inlet.normal, f) +
                                      flowThrough(series, lumen, outSamples, outlet.normal, f)));
  }
  double largestFlow = 0.0;
  for (const double q : drop.flowRateM3S) largestFlow = std::max(largestFlow, std::abs(q));
  for (std::size_t f = 0; f < frames; ++f) {
    const auto around = detail::frameNeighbours(series.triggerTimesMs, rrIntervalMs, f);
    drop.kineticRateW.push_back((kinetic[around.after] - kinetic[around.before]) /
                                (around.spanMs * 1e-3));
    const double q = drop.flowRateM3S[f];
    drop.dropPaPerFrame.push_back(
        std::abs(q) >= kWorkEnergyFewestFlowShare * largestFlow && largestFlow > 0.0
            ? (drop.kineticRateW[f] + drop.advectedW[f] + drop.dissipatedW[f]) / q
            : std::numeric_limits<double>::quiet_NaN());
  }
  return drop;
}

}  // namespace flowlens::analysis
