#include <cmath>
#include <numbers>

#include "flowlens/phantom/Phantoms.h"

namespace flowlens::phantom {

double TorusPhantom::timeFactor(double phase) {
  return 0.2 + 0.8 * (0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * phase));
}

bool TorusPhantom::insideLumen(const Eigen::Vector3d& lps) const {
  const Eigen::Vector3d q = local(lps);
  const double tube = std::hypot(std::hypot(q.x(), q.y()) - p_.majorRadiusMm, q.z());
  return tube <= p_.minorRadiusMm;
}

Eigen::Vector3d TorusPhantom::velocityCmS(const Eigen::Vector3d& lps, double phase) const {
  const Eigen::Vector3d q = local(lps);
  const double rho = std::hypot(q.x(), q.y());
  const double tube = std::hypot(rho - p_.majorRadiusMm, q.z());
  if (tube > p_.minorRadiusMm || rho < 1e-9) {
    return Eigen::Vector3d::Zero();
  }
  const double x = tube / p_.minorRadiusMm;
  const Eigen::Vector3d azimuthal(-q.y() / rho, q.x() / rho, 0.0);
  return timeFactor(phase) * p_.peakCmS * (1.0 - x * x) * azimuthal;
}

}  // namespace flowlens::phantom
