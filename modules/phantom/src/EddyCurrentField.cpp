#include "flowlens/phantom/EddyCurrentField.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "flowlens/core/Error.h"

namespace flowlens::phantom {

Eigen::Vector3d EddyCurrentField::atLps(const Eigen::Vector3d& lps) const {
  if (!enabled()) {
    return Eigen::Vector3d::Zero();
  }
  std::array<double, 20> m{};
  evaluateMonomials(exponents, frame.normalise(lps), m.data());
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int c = 0; c < 3; ++c) {
    for (std::size_t n = 0; n < exponents.size(); ++n) {
      v[c] += coefficientsCmS[c][n] * m[n];
    }
  }
  return v;
}

EddyCurrentField EddyCurrentField::random(int order, double amplitudeCmS,
                                          const VolumeGeometry& grid, std::uint64_t seed) {
  if (order < 0 || order > 3) {
    throw InputError("eddy-current order must be 0 to 3, got " + std::to_string(order));
  }
  EddyCurrentField field;
  field.order = order;
  field.frame = normalisedFrameOf(grid);
  field.exponents = monomialExponents(order);
  std::mt19937_64 rng(seed ^ 0xEDD1C0FFEEull);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (auto& coefficients : field.coefficientsCmS) {
    coefficients.resize(field.exponents.size());
    for (double& c : coefficients) {
      c = uniform(rng);
    }
  }
  // Scale each component to the requested peak, measured on a 9^3 lattice over the box.
  Eigen::Vector3d peak = Eigen::Vector3d::Zero();
  for (int a = 0; a < 9; ++a) {
    for (int b = 0; b < 9; ++b) {
      for (int c = 0; c < 9; ++c) {
        const Eigen::Vector3d x(a / 4.0 - 1.0, b / 4.0 - 1.0, c / 4.0 - 1.0);
        const Eigen::Vector3d lps =
            field.frame.centreLps + x.cwiseProduct(field.frame.halfExtentMm);
        peak = peak.cwiseMax(field.atLps(lps).cwiseAbs());
      }
    }
  }
  for (int c = 0; c < 3; ++c) {
    const double scale = peak[c] > 0.0 ? amplitudeCmS / peak[c] : 0.0;
    for (double& coefficient : field.coefficientsCmS[c]) {
      coefficient *= scale;
    }
  }
  return field;
}

}  // namespace flowlens::phantom
