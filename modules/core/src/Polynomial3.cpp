#include "flowlens/core/Polynomial3.h"

#include <cmath>
#include <stdexcept>

namespace flowlens {

std::vector<std::array<int, 3>> monomialExponents(int order) {
  if (order < 0) {
    throw std::invalid_argument("polynomial order must be >= 0");
  }
  std::vector<std::array<int, 3>> exponents;
  for (int degree = 0; degree <= order; ++degree) {
    for (int a = degree; a >= 0; --a) {
      for (int b = degree - a; b >= 0; --b) {
        exponents.push_back({a, b, degree - a - b});
      }
    }
  }
  return exponents;
}

void evaluateMonomials(const std::vector<std::array<int, 3>>& exponents, const Eigen::Vector3d& x,
                       double* out) {
  for (std::size_t n = 0; n < exponents.size(); ++n) {
    const auto& e = exponents[n];
    double v = 1.0;
    for (int axis = 0; axis < 3; ++axis) {
      for (int p = 0; p < e[axis]; ++p) {
        v *= x[axis];
      }
    }
    out[n] = v;
  }
}

NormalisedFrame normalisedFrameOf(const VolumeGeometry& grid) {
  const auto [lo, hi] = grid.boundingBoxLps();
  NormalisedFrame f;
  f.centreLps = 0.5 * (lo + hi);
  f.halfExtentMm = (0.5 * (hi - lo)).cwiseMax(Eigen::Vector3d::Constant(1.0));
  return f;
}

}  // namespace flowlens
