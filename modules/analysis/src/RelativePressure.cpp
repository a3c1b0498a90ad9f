#include "flowlens/analysis/RelativePressure.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "LumenPotential.h"
#include "PeriodicFrames.h"
#include "SiUnits.h"
#include "flowlens/analysis/VelocityGradient.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/Geometry.h"

namespace flowlens::analysis {
namespace {

using namespace detail;  // SiUnits.h

// d^2 u / dx_axis^2 of one velocity component at a lumen voxel, (cm/s) / mm^2: central where
// both neighbours are in the lumen, one-sided (three voxels into the lumen) at its wall, 0 where
// the lumen is one or two voxels across.
double secondDifference(const VolumeGeometry& g, const std::vector<std::uint8_t>& lumen,
                        const FloatVolume& u, std::size_t v, int axis) {
  const auto inLumen = [&](std::ptrdiff_t n) { return n >= 0 && lumen[std::size_t(n)]; };
  const std::ptrdiff_t minus = detail::neighbour(g, v, axis, -1),
                       plus = detail::neighbour(g, v, axis, 1);
  const double h2 = g.spacingMm[axis] * g.spacingMm[axis];
  if (inLumen(minus) && inLumen(plus)) return (u[minus] - 2.0 * u[v] + u[plus]) / h2;
  for (const int sense : {1, -1}) {
    const std::ptrdiff_t one = detail::neighbour(g, v, axis, sense);
    if (!inLumen(one)) continue;
    const std::ptrdiff_t two = detail::neighbour(g, std::size_t(one), axis, sense);
    if (inLumen(two)) return (u[v] - 2.0 * u[one] + u[two]) / h2;
  }
  return 0.0;
}

// The momentum balance's pressure gradient at each lumen voxel of frame f, Pa/m, LPS.
std::vector<Eigen::Vector3d> pressureGradient(const FlowSeries& series,
                                              const std::vector<std::uint8_t>& lumen,
                                              const detail::LumenNumbering& numbering,
                                              std::size_t f, double rrIntervalMs,
                                              const BloodProperties& blood) {
  const VolumeGeometry& g = series.geometry;
  const auto around = detail::frameNeighbours(series.triggerTimesMs, rrIntervalMs, f);
  const double dtMs = around.spanMs;
  const auto& u = series.velocityCmS[f];
  const auto& uBefore = series.velocityCmS[around.before];
  const auto& uAfter = series.velocityCmS[around.after];
  const GradientField jacobian = velocityGradient(g, u, {}, &lumen);  // 1/s
  const double viscosityPaS = blood.viscosityMPaS * kPaSPerMPaS;
  // (cm/s) / mm^2 = 1e4 1/(m s).
  const double laplacianToSi = kMPerSPerCmS / (kMPerMm * kMPerMm);
  std::vector<Eigen::Vector3d> out(numbering.voxelOf.size());
  for (std::size_t n = 0; n < out.size(); ++n) {
    const std::size_t v = numbering.voxelOf[n];
    Eigen::Vector3d velocity, dudt, laplacian;
    for (int c = 0; c < 3; ++c) {
      velocity[c] = u[c][v] * kMPerSPerCmS;
      dudt[c] = (uAfter[c][v] - uBefore[c][v]) * kMPerSPerCmS / (dtMs * kSPerMs);
      double sum = 0.0;
      for (int axis = 0; axis < 3; ++axis) sum += secondDifference(g, lumen, u[c], v, axis);
      laplacian[c] = sum * laplacianToSi;
    }
    const Eigen::Vector3d convective = jacobian.at(v) * velocity;  // m/s^2
    out[n] = -blood.densityKgM3 * (dudt + convective) + viscosityPaS * laplacian;
  }
  return out;
}

}  // namespace

RelativePressure relativePressure(const FlowSeries& series, const std::vector<std::uint8_t>& lumen,
                                  double rrIntervalMs, const BloodProperties& blood,
                                  const Progress& progress) {
  const VolumeGeometry& g = series.geometry;
  if (lumen.size() != g.voxelCount())
    throw InputError("relative pressure: the lumen mask has " + std::to_string(lumen.size()) +
                     " voxels, the grid " + std::to_string(g.voxelCount()));
  const std::size_t frames = series.frameCount();
  if (frames < 3)
    throw InputError("relative pressure needs at least 3 frames over the cycle, the study has " +
                     std::to_string(frames));
  if (!(rrIntervalMs > series.triggerTimesMs.back()))
    throw InputError("relative pressure: the RR interval " + std::to_string(rrIntervalMs) +
                     " ms is not past the last trigger time " +
                     std::to_string(series.triggerTimesMs.back()) + " ms");
  if (!(blood.densityKgM3 > 0.0) || !(blood.viscosityMPaS >= 0.0))
    throw InputError(
        "relative pressure: blood's density must be positive, its viscosity not negative");
  const detail::LumenNumbering numbering = detail::numberLumen(g, lumen);
  RelativePressure out{MaskedField(lumen), numbering.pieceOf};
  if (numbering.voxelOf.empty()) {
    for (std::size_t f = 0; f < frames; ++f) out.pressurePa.addFrame(FloatVolume(lumen.size()));
    return out;
  }
  detail::LumenPotential potential(g, numbering);
  Eigen::VectorXd pressure;
  FloatVolume dense(lumen.size(), 0.0f);
  for (std::size_t f = 0; f < frames; ++f) {
    progress.throwIfCancelled();
    progress.report("relative pressure", double(f) / double(frames));
    // Pa/mm, so that the potential is in Pa; the previous frame's is a close guess.
    std::vector<Eigen::Vector3d> gradient =
        pressureGradient(series, lumen, numbering, f, rrIntervalMs, blood);
    for (auto& perMm : gradient) perMm *= kMPerMm;
    pressure = potential.solve(gradient, pressure);
    for (std::size_t i = 0; i < numbering.voxelOf.size(); ++i)
      dense[numbering.voxelOf[i]] = float(pressure[Eigen::Index(i)]);
    out.pressurePa.addFrame(dense);
  }
  progress.report("relative pressure", 1.0);
  return out;
}

std::int32_t lumenPieceAt(const VolumeGeometry& grid, const RelativePressure& pressure,
                          const Eigen::Vector3d& lps) {
  const Eigen::Vector3d ijk = grid.ijkFromLps(lps);
  std::array<int, 3> nearest{};
  for (int a = 0; a < 3; ++a) {
    nearest[a] = int(std::lround(ijk[a]));
    if (nearest[a] < 0 || nearest[a] >= grid.size[a]) return -1;
  }
  return pressure.pieceOf[grid.linearIndex(nearest[0], nearest[1], nearest[2])];
}

double pressureAtPa(const VolumeGeometry& grid, const RelativePressure& pressure, std::size_t frame,
                    std::int32_t piece, const Eigen::Vector3d& lps) {
  const TrilinearCorners cell = trilinearCorners(grid, grid.ijkFromLps(lps));
  double sum = 0.0, weights = 0.0;
  for (int c = 0; c < cell.count; ++c) {
    const auto [v, w] = cell.corners[std::size_t(c)];
    if (pressure.pieceOf[v] != piece) continue;
    sum += w * pressure.pressurePa.at(frame, v);
    weights += w;
  }
  return weights > 0.0 ? sum / weights : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace flowlens::analysis
