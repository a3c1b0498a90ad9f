#include "LumenPotential.h"

#include <array>

namespace flowlens::analysis::detail {
namespace {

// The solver stops when the residual is this share of the right-hand side's norm: far below a
// measured field's noise (the pressure differences it gives move by less than 0.01 %).
constexpr double kSolverTolerance = 1e-7;

std::array<std::ptrdiff_t, 3> axisStrides(const VolumeGeometry& g) {
  return {1, g.size[0], std::ptrdiff_t(g.size[0]) * g.size[1]};
}

}  // namespace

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

namespace {

// Calls visit(i, j, axis) for each pair of 6-neighbouring unknowns, j one step along `axis`.
template <class Visit>
void forEachEdge(const VolumeGeometry& g, const LumenNumbering& numbering, const Visit& visit) {
  for (std::size_t i = 0; i < numbering.voxelOf.size(); ++i)
    for (int axis = 0; axis < 3; ++axis) {
      const std::ptrdiff_t n = neighbour(g, numbering.voxelOf[i], axis, 1);
      if (n < 0 || numbering.unknownOf[std::size_t(n)] < 0) continue;
      visit(i, std::size_t(numbering.unknownOf[std::size_t(n)]), axis);
    }
}

// The least-squares system over the lumen's edges (LumenPotential.h): phi_j - phi_i should
// equal the field's mean at the two dotted with the edge, weight 1 / |edge|^2. The matrix depends
// on the lumen only.
Eigen::SparseMatrix<double> edgeLaplacian(const VolumeGeometry& g,
                                          const LumenNumbering& numbering) {
  std::vector<Eigen::Triplet<double>> entries;
  forEachEdge(g, numbering, [&](std::size_t i, std::size_t j, int axis) {
    const double w = 1.0 / (g.spacingMm[axis] * g.spacingMm[axis]);
    entries.emplace_back(i, i, w);
    entries.emplace_back(j, j, w);
    entries.emplace_back(i, j, -w);
    entries.emplace_back(j, i, -w);
  });
  const auto size = Eigen::Index(numbering.voxelOf.size());
  Eigen::SparseMatrix<double> a(size, size);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

Eigen::VectorXd edgeRightHandSide(const VolumeGeometry& g, const LumenNumbering& numbering,
                                  const std::vector<Eigen::Vector3d>& field) {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(Eigen::Index(numbering.voxelOf.size()));
  forEachEdge(g, numbering, [&](std::size_t i, std::size_t j, int axis) {
    const double edgeMm = g.spacingMm[axis], w = 1.0 / (edgeMm * edgeMm);
    const Eigen::Vector3d edge = g.direction.col(axis) * edgeMm;
    const double drop = 0.5 * (field[i] + field[j]).dot(edge);  // phi_j - phi_i
    b[Eigen::Index(i)] -= w * drop;
    b[Eigen::Index(j)] += w * drop;
  });
  return b;
}

void removePieceMeans(const LumenNumbering& numbering, Eigen::VectorXd& potential) {
  std::vector<double> sum(std::size_t(numbering.pieces), 0.0);
  std::vector<std::size_t> count(std::size_t(numbering.pieces), 0);
  for (std::size_t i = 0; i < numbering.voxelOf.size(); ++i) {
    const auto piece = std::size_t(numbering.pieceOf[numbering.voxelOf[i]]);
    sum[piece] += potential[Eigen::Index(i)];
    ++count[piece];
  }
  for (std::size_t i = 0; i < numbering.voxelOf.size(); ++i) {
    const auto piece = std::size_t(numbering.pieceOf[numbering.voxelOf[i]]);
    potential[Eigen::Index(i)] -= sum[piece] / double(count[piece]);
  }
}

}  // namespace

LumenPotential::LumenPotential(const VolumeGeometry& g, const LumenNumbering& numbering)
    : g_(g), numbering_(numbering), matrix_(edgeLaplacian(g, numbering)) {
  solver_.setTolerance(kSolverTolerance);
  solver_.compute(matrix_);
}

Eigen::VectorXd LumenPotential::solve(const std::vector<Eigen::Vector3d>& field,
                                      const Eigen::VectorXd& guess) {
  Eigen::VectorXd potential = solver_.solveWithGuess(
      edgeRightHandSide(g_, numbering_, field),
      guess.size() == matrix_.rows() ? guess : Eigen::VectorXd::Zero(matrix_.rows()));
  removePieceMeans(numbering_, potential);
  return potential;
}

}  // namespace flowlens::analysis::detail
