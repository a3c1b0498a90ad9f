#include "flowlens/analysis/RelativePressure.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "PeriodicFrames.h"
#include "flowlens/analysis/VelocityGradient.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/Geometry.h"

namespace flowlens::analysis {
namespace {

// Unit conversions to SI of the study's cm/s, mm and ms.
constexpr double kMPerSPerCmS = 1e-2;
constexpr double kMPerMm = 1e-3;
constexpr double kSPerMs = 1e-3;
constexpr double kPaSPerMPaS = 1e-3;
// The solver stops when the residual is this share of the right-hand side's norm: far below the
// measured field's noise (the pressure differences it finds move by less than 0.01 %).
constexpr double kSolverTolerance = 1e-7;

// The lumen's voxels numbered as unknowns, and each one's 6-connected piece.
struct LumenNumbering {
  std::vector<std::int64_t> unknownOf;  // per voxel, -1 outside the lumen
  std::vector<std::size_t> voxelOf;     // per unknown
  std::vector<std::int32_t> pieceOf;    // per voxel, -1 outside the lumen
  std::int32_t pieces = 0;
};

std::array<std::ptrdiff_t, 3> axisStrides(const VolumeGeometry& g) {
  return {1, g.size[0], std::ptrdiff_t(g.size[0]) * g.size[1]};
}

// The neighbour of `voxel` one step along `axis` in `sense` (+1 or -1), or -1 off the grid.
std::ptrdiff_t neighbour(const VolumeGeometry& g, std::size_t voxel, int axis, int sense) {
  const auto ijk = g.ijkOf(voxel);
  const int n = ijk[axis] + sense;
  if (n < 0 || n >= g.size[axis]) return -1;
  return std::ptrdiff_t(voxel) + sense * axisStrides(g)[axis];
}

LumenNumbering numberLumen(const VolumeGeometry& g, const std::vector<std::uint8_t>& lumen) {
  LumenNumbering out;
  out.unknownOf.assign(lumen.size(), -1);
  out.pieceOf.assign(lumen.size(), -1);
  for (std::size_t v = 0; v < lumen.size(); ++v)
    if (lumen[v]) {
      out.unknownOf[v] = std::int64_t(out.voxelOf.size());
      out.voxelOf.push_back(v);
    }
  std::vector<std::size_t> stack;
  for (const std::size_t seed : out.voxelOf) {
    if (out.pieceOf[seed] >= 0) continue;
    out.pieceOf[seed] = out.pieces;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      for (int axis = 0; axis < 3; ++axis)
        for (const int sense : {-1, 1}) {
          const std::ptrdiff_t n = neighbour(g, v, axis, sense);
          if (n < 0 || !lumen[std::size_t(n)] || out.pieceOf[std::size_t(n)] >= 0) continue;
          out.pieceOf[std::size_t(n)] = out.pieces;
          stack.push_back(std::size_t(n));
        }
    }
    ++out.pieces;
  }
  return out;
}

// d^2 u / dx_axis^2 of one velocity component at a lumen voxel, (cm/s) / mm^2: central where
// both neighbours are in the lumen, one-sided (three voxels into the lumen) at its wall, 0 where
// the lumen is one or two voxels across.
double secondDifference(const VolumeGeometry& g, const std::vector<std::uint8_t>& lumen,
                        const FloatVolume& u, std::size_t v, int axis) {
  const auto inLumen = [&](std::ptrdiff_t n) { return n >= 0 && lumen[std::size_t(n)]; };
  const std::ptrdiff_t minus = neighbour(g, v, axis, -1), plus = neighbour(g, v, axis, 1);
  const double h2 = g.spacingMm[axis] * g.spacingMm[axis];
  if (inLumen(minus) && inLumen(plus)) return (u[minus] - 2.0 * u[v] + u[plus]) / h2;
  for (const int sense : {1, -1}) {
    const std::ptrdiff_t one = neighbour(g, v, axis, sense);
    if (!inLumen(one)) continue;
    const std::ptrdiff_t two = neighbour(g, std::size_t(one), axis, sense);
    if (inLumen(two)) return (u[v] - 2.0 * u[one] + u[two]) / h2;
  }
  return 0.0;
}

// The momentum balance's pressure gradient at each lumen voxel of frame f, Pa/m, LPS.
std::vector<Eigen::Vector3d> pressureGradient(const FlowSeries& series,
                                              const std::vector<std::uint8_t>& lumen,
                                              const LumenNumbering& numbering, std::size_t f,
                                              double rrIntervalMs, const BloodProperties& blood) {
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

// The least-squares system over the lumen's edges: for each pair of 6-neighbours i, j in the
// lumen, p_j - p_i should equal the mean gradient of the two dotted with the edge (weight
// 1 / |edge|^2). Its normal equations are the pressure Poisson equation with the wall's Neumann
// condition (no edge leaves the lumen). The matrix depends on the lumen only.
Eigen::SparseMatrix<double> edgeLaplacian(const VolumeGeometry& g,
                                          const LumenNumbering& numbering) {
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t i = 0; i < numbering.voxelOf.size(); ++i) {
    const std::size_t v = numbering.voxelOf[i];
    for (int axis = 0; axis < 3; ++axis) {
      const std::ptrdiff_t n = neighbour(g, v, axis, 1);
      if (n < 0 || numbering.unknownOf[std::size_t(n)] < 0) continue;
      const auto j = std::size_t(numbering.unknownOf[std::size_t(n)]);
      const double edgeM = g.spacingMm[axis] * kMPerMm, w = 1.0 / (edgeM * edgeM);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
    }
  }
  const auto size = Eigen::Index(numbering.voxelOf.size());
  Eigen::SparseMatrix<double> a(size, size);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

Eigen::VectorXd edgeRightHandSide(const VolumeGeometry& g, const LumenNumbering& numbering,
                                  const std::vector<Eigen::Vector3d>& gradientPaPerM) {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(Eigen::Index(numbering.voxelOf.size()));
  for (std::size_t i = 0; i < numbering.voxelOf.size(); ++i) {
    const std::size_t v = numbering.voxelOf[i];
    for (int axis = 0; axis < 3; ++axis) {
      const std::ptrdiff_t n = neighbour(g, v, axis, 1);
      if (n < 0 || numbering.unknownOf[std::size_t(n)] < 0) continue;
      const auto j = std::size_t(numbering.unknownOf[std::size_t(n)]);
      const double edgeM = g.spacingMm[axis] * kMPerMm, w = 1.0 / (edgeM * edgeM);
      const Eigen::Vector3d edge = g.direction.col(axis) * edgeM;
      const double drop = 0.5 * (gradientPaPerM[i] + gradientPaPerM[j]).dot(edge);  // p_j - p_i
      b[Eigen::Index(i)] -= w * drop;
      b[Eigen::Index(j)] += w * drop;
    }
  }
  return b;
}

void removePieceMeans(const LumenNumbering& numbering, Eigen::VectorXd& pressure) {
  std::vector<double> sum(std::size_t(numbering.pieces), 0.0);
  std::vector<std::size_t> count(std::size_t(numbering.pieces), 0);
  for (std::size_t i = 0; i < numbering.voxelOf.size(); ++i) {
    const auto piece = std::size_t(numbering.pieceOf[numbering.voxelOf[i]]);
    sum[piece] += pressure[Eigen::Index(i)];
    ++count[piece];
  }
  for (std::size_t i = 0; i < numbering.voxelOf.size(); ++i) {
    const auto piece = std::size_t(numbering.pieceOf[numbering.voxelOf[i]]);
    pressure[Eigen::Index(i)] -= sum[piece] / double(count[piece]);
  }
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
  const LumenNumbering numbering = numberLumen(g, lumen);
  RelativePressure out{MaskedField(lumen), numbering.pieceOf};
  if (numbering.voxelOf.empty()) {
    for (std::size_t f = 0; f < frames; ++f) out.pressurePa.addFrame(FloatVolume(lumen.size()));
    return out;
  }
  const Eigen::SparseMatrix<double> a = edgeLaplacian(g, numbering);
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> solver;
  solver.setTolerance(kSolverTolerance);
  solver.compute(a);
  Eigen::VectorXd pressure = Eigen::VectorXd::Zero(a.rows());
  FloatVolume dense(lumen.size(), 0.0f);
  for (std::size_t f = 0; f < frames; ++f) {
    progress.throwIfCancelled();
    progress.report("relative pressure", double(f) / double(frames));
    const Eigen::VectorXd b = edgeRightHandSide(
        g, numbering, pressureGradient(series, lumen, numbering, f, rrIntervalMs, blood));
    pressure = solver.solveWithGuess(b, pressure);  // the previous frame's is a close guess
    removePieceMeans(numbering, pressure);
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
