#pragma once
// A smooth background velocity offset (cm/s, LPS) as a polynomial in normalised coordinates:
// the phantom's model of eddy-current phase errors.

#include <cstdint>

#include "flowlens/core/Geometry.h"
#include "flowlens/core/Polynomial3.h"

namespace flowlens::phantom {

struct EddyCurrentField {
  int order = -1;  // -1: no background
  NormalisedFrame frame;
  std::vector<std::array<int, 3>> exponents;
  std::array<std::vector<double>, 3> coefficientsCmS;  // per L, P, S component

  bool enabled() const { return order >= 0; }
  // Background velocity at a position (mm, LPS), cm/s along L, P, S.
  Eigen::Vector3d atLps(const Eigen::Vector3d& lps) const;

  // Random coefficients (seeded), scaled so each component's largest |value| over the field of
  // view of `grid` equals amplitudeCmS. Coordinates are normalised over the grid's LPS bounding
  // box. order in 0..3.
  static EddyCurrentField random(int order, double amplitudeCmS, const VolumeGeometry& grid,
                                 std::uint64_t seed);
};

}  // namespace flowlens::phantom
