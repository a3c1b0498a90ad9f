#include "flowlens/core/Geometry.h"

#include <cmath>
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

TrilinearCorners trilinearCorners(const VolumeGeometry& g, const Eigen::Vector3d& ijk) {
  const int i0 = static_cast<int>(std::floor(ijk[0])), j0 = static_cast<int>(std::floor(ijk[1])),
            k0 = static_cast<int>(std::floor(ijk[2]));
  const double fx = ijk[0] - i0, fy = ijk[1] - j0, fz = ijk[2] - k0;
  TrilinearCorners out;
  for (int c = 0; c < 8; ++c) {
    const int i = i0 + (c & 1), j = j0 + ((c >> 1) & 1), k = k0 + ((c >> 2) & 1);
    if (i < 0 || j < 0 || k < 0 || i >= g.size[0] || j >= g.size[1] || k >= g.size[2]) continue;
    const double w =
        ((c & 1) ? fx : 1 - fx) * (((c >> 1) & 1) ? fy : 1 - fy) * (((c >> 2) & 1) ? fz : 1 - fz);
    if (w > 0.0) out.corners[std::size_t(out.count++)] = {g.linearIndex(i, j, k), w};
  }
  return out;
}

double sampleTrilinear(const VolumeGeometry& g, const float* f, const Eigen::Vector3d& ijk) {
  const TrilinearCorners cell = trilinearCorners(g, ijk);
  double sum = 0.0;
  for (int c = 0; c < cell.count; ++c) sum += cell.corners[c].weight * f[cell.corners[c].voxel];
  return sum;
}

}  // namespace flowlens
