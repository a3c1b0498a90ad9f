#pragma once
// The gradient part of a vector field over a lumen (its Helmholtz decomposition on the lumen's
// voxels): the potential phi whose differences along each pair of 6-neighbouring lumen voxels
// come closest, by least squares with weight 1 / edge length^2, to the field's mean at the two
// dotted with the edge. Its normal equations are the Poisson equation lap phi = div field with
// the wall's Neumann condition (no edge leaves the lumen). The relative pressure is the potential
// of the momentum balance's pressure gradient.

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <cstdint>
#include <vector>

#include "flowlens/core/Geometry.h"

namespace flowlens::analysis::detail {

// The neighbour of `voxel` one step along `axis` in `sense` (+1 or -1), or -1 off the grid.
std::ptrdiff_t neighbour(const VolumeGeometry& g, std::size_t voxel, int axis, int sense);

// The lumen's voxels numbered as unknowns, and each one's 6-connected piece.
struct LumenNumbering {
  std::vector<std::int64_t> unknownOf;  // per voxel, -1 outside the lumen
  std::vector<std::size_t> voxelOf;     // per unknown
  std::vector<std::int32_t> pieceOf;    // per voxel, -1 outside the lumen
  std::int32_t pieces = 0;
};
LumenNumbering numberLumen(const VolumeGeometry& g, const std::vector<std::uint8_t>& lumen);

class LumenPotential {
 public:
  LumenPotential(const VolumeGeometry& g, const LumenNumbering& numbering);
  // The potential (the field's unit x mm) of `field` (one vector per unknown, LPS, per mm of
  // the potential's unit), each piece of the lumen with mean 0; `guess` starts the solver (a
  // previous frame's potential is a close one).
  Eigen::VectorXd solve(const std::vector<Eigen::Vector3d>& field, const Eigen::VectorXd& guess);

 private:
  const VolumeGeometry& g_;
  const LumenNumbering& numbering_;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> solver_;
  Eigen::SparseMatrix<double> matrix_;
};

}  // namespace flowlens::analysis::detail
