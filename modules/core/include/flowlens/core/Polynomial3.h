#pragma once
// Trivariate polynomials in normalised coordinates: all monomials x^a y^b z^c with a+b+c <= order.

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "flowlens/core/Geometry.h"

namespace flowlens {

// Exponents (a, b, c) of every monomial of total degree <= order, in a fixed order (by degree,
// then lexicographically). Order 0: 1 term, 1: 4, 2: 10, 3: 20.
std::vector<std::array<int, 3>> monomialExponents(int order);

// Values of those monomials at a point.
void evaluateMonomials(const std::vector<std::array<int, 3>>& exponents, const Eigen::Vector3d& x,
                       double* out);

// Maps an axis-aligned box in LPS (centre, half extents in mm) to [-1, 1]^3.
struct NormalisedFrame {
  Eigen::Vector3d centreLps = Eigen::Vector3d::Zero();
  Eigen::Vector3d halfExtentMm = Eigen::Vector3d::Ones();
  Eigen::Vector3d normalise(const Eigen::Vector3d& lps) const {
    return (lps - centreLps).cwiseQuotient(halfExtentMm);
  }
};

// The frame of a grid's LPS bounding box (half extents at least 1 mm, so flat grids work).
NormalisedFrame normalisedFrameOf(const VolumeGeometry& grid);

}  // namespace flowlens
