#include "flowlens/core/Geometry.h"

#include <numbers>

namespace flowlens {

Eigen::Vector3d VolumeGeometry::lpsFromIjk(const Eigen::Vector3d& ijk) const {
  return originLps + direction * spacingMm.cwiseProduct(ijk);
}

Eigen::Vector3d VolumeGeometry::ijkFromLps(const Eigen::Vector3d& lps) const {
  // The direction matrix is orthonormal for DICOM images, but a general inverse keeps this exact
  // for sheared grids too.
  return (direction.inverse() * (lps - originLps)).cwiseQuotient(spacingMm);
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> VolumeGeometry::boundingBoxLps() const {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d ijk((corner & 1) ? size[0] - 1 : 0, (corner & 2) ? size[1] - 1 : 0,
                              (corner & 4) ? size[2] - 1 : 0);
    const Eigen::Vector3d p = lpsFromIjk(ijk);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

Eigen::Matrix3d rotationFromLpsAnglesDeg(double aboutL, double aboutP, double aboutS) {
  const double toRad = std::numbers::pi / 180.0;
  const Eigen::Matrix3d rl = Eigen::AngleAxisd(aboutL * toRad, Eigen::Vector3d::UnitX()).matrix();
  const Eigen::Matrix3d rp = Eigen::AngleAxisd(aboutP * toRad, Eigen::Vector3d::UnitY()).matrix();
  const Eigen::Matrix3d rs = Eigen::AngleAxisd(aboutS * toRad, Eigen::Vector3d::UnitZ()).matrix();
  return rs * rp * rl;
}

}  // namespace flowlens
