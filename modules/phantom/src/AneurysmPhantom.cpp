#include <cmath>
#include <numbers>

#include "flowlens/phantom/Phantoms.h"

namespace flowlens::phantom {
namespace {

// max over r in [0, R] of r (1 - r^2 / R^2) is R * 2 / (3 sqrt 3).
constexpr double kVortexProfilePeak = 0.38490017945975;

}  // namespace

bool AneurysmPhantom::insideVessel(const Eigen::Vector3d& lps) const {
  const Eigen::Vector3d q = local(lps);
  return std::hypot(q.x(), q.y()) <= p_.vesselRadiusMm &&
         std::abs(q.z()) <= 0.5 * p_.vesselLengthMm;
}

bool AneurysmPhantom::insideSac(const Eigen::Vector3d& lps) const {
  const Eigen::Vector3d q = local(lps) - Eigen::Vector3d(0.0, p_.neckOffsetMm, 0.0);
  return q.norm() <= p_.sacRadiusMm;
}

bool AneurysmPhantom::insideLumen(const Eigen::Vector3d& lps) const {
  return insideVessel(lps) || insideSac(lps);
}

Eigen::Vector3d AneurysmPhantom::velocityCmS(const Eigen::Vector3d& lps, double phase) const {
  const double w = systolicWaveform(phase);
  const Eigen::Vector3d q = local(lps);
  if (insideVessel(lps)) {
    const double x = std::hypot(q.x(), q.y()) / p_.vesselRadiusMm;
    return Eigen::Vector3d(0.0, 0.0, p_.peakAxialCmS * w * (1.0 - x * x));
  }
  if (insideSac(lps)) {
    // v = omega (axis x r) (1 - |r|^2/R^2): divergence-free, zero at the sac wall. The axis -L
    // makes the sac side nearest the vessel move with the parent flow (+S).
    const Eigen::Vector3d r = q - Eigen::Vector3d(0.0, p_.neckOffsetMm, 0.0);
    const double R = p_.sacRadiusMm;
    double strength = w;
    if (p_.transientVortex) {
      const double span = p_.vortexOffPhase - p_.vortexOnPhase;
      const double s = (phase - p_.vortexOnPhase) / span;
      strength = s > 0.0 && s < 1.0 ? std::pow(std::sin(std::numbers::pi * s), 2) : 0.0;
    }
    const double omega = p_.vortexPeakRatio * p_.peakAxialCmS * strength / (kVortexProfilePeak * R);
    const Eigen::Vector3d axis = -Eigen::Vector3d::UnitX();
    return omega * (1.0 - r.squaredNorm() / (R * R)) * axis.cross(r);
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace flowlens::phantom
