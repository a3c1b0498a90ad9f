// Straight tubes along S with an analytic flow: Womersley's pulsatile profile, a stenosis, and a
// transient swirl segment.

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>

#include "flowlens/phantom/Phantoms.h"

namespace flowlens::phantom {
namespace {

constexpr double kPi = std::numbers::pi;

// J0 of a complex argument by its power series, sum (-z^2 / 4)^k / (k!)^2: it converges for every
// z, and for |z| up to about 20 (alpha 10, three harmonics: 17.3) double precision keeps about
// 8 digits through the cancellation, far below the voxel noise.
std::complex<double> besselJ0(std::complex<double> z) {
  const std::complex<double> q = -0.25 * z * z;
  std::complex<double> term = 1.0, sum = 1.0;
  for (int k = 1; k < 200; ++k) {
    term *= q / (static_cast<double>(k) * k);
    sum += term;
    if (std::abs(term) < 1e-17 * std::abs(sum)) break;
  }
  return sum;
}

// The harmonics of the centreline waveform, as complex amplitudes relative to the mean: a
// systolic peak early in the cycle and a small reversal near the wall after it.
constexpr std::array<std::complex<double>, 3> kHarmonics = {std::complex<double>{0.0, -1.6},
                                                            std::complex<double>{-0.7, -0.3},
                                                            std::complex<double>{0.0, 0.25}};

bool insideTube(const Eigen::Vector3d& q, double radiusMm) {
  return std::hypot(q.x(), q.y()) <= radiusMm;
}

}  // namespace

WomersleyTubePhantom::WomersleyTubePhantom(WomersleyParams p) : p_(p) {
  double largest = 0.0;  // of |unitProfile| over a fine grid of radius and phase
  for (int t = 0; t < 200; ++t)
    for (int r = 0; r <= 50; ++r)
      largest = std::max(largest, std::abs(unitProfile(r / 50.0, t / 200.0)));
  scale_ = p_.peakAxialCmS / largest;
}

double WomersleyTubePhantom::unitProfile(double x, double phase) const {
  const std::complex<double> rotation = std::polar(1.0, 3.0 * kPi / 4.0);  // i^(3/2)
  double u = 1.0 - x * x;  // the Poiseuille mean, centreline 1
  for (std::size_t n = 1; n <= kHarmonics.size(); ++n) {
    const double alpha = p_.womersleyNumber * std::sqrt(static_cast<double>(n));
    const std::complex<double> shape =
        1.0 - besselJ0(rotation * alpha * x) / besselJ0(rotation * alpha);
    const std::complex<double> time = std::polar(1.0, 2.0 * kPi * static_cast<double>(n) * phase);
    u += std::real(kHarmonics[n - 1] * shape * time);
  }
  return u;
}

bool WomersleyTubePhantom::insideLumen(const Eigen::Vector3d& lps) const {
  return insideTube(local(lps), p_.radiusMm);
}

Eigen::Vector3d WomersleyTubePhantom::velocityCmS(const Eigen::Vector3d& lps, double phase) const {
  const Eigen::Vector3d q = local(lps);
  if (!insideTube(q, p_.radiusMm)) return Eigen::Vector3d::Zero();
  const double x = std::hypot(q.x(), q.y()) / p_.radiusMm;
  return {0.0, 0.0, scale_ * unitProfile(x, phase)};
}

double StenosisPhantom::radiusAtMm(double zMm) const {
  if (std::abs(zMm) >= p_.halfLengthMm) return p_.radiusMm;
  return p_.radiusMm *
         (1.0 - p_.diameterReduction * 0.5 * (1.0 + std::cos(kPi * zMm / p_.halfLengthMm)));
}

bool StenosisPhantom::insideLumen(const Eigen::Vector3d& lps) const {
  const Eigen::Vector3d q = local(lps);
  return std::hypot(q.x(), q.y()) <= radiusAtMm(q.z());
}

Eigen::Vector3d StenosisPhantom::velocityCmS(const Eigen::Vector3d& lps, double phase) const {
  const Eigen::Vector3d q = local(lps);
  const double radius = radiusAtMm(q.z());
  const double r = std::hypot(q.x(), q.y());
  if (r > radius) return Eigen::Vector3d::Zero();
  const double slope = std::abs(q.z()) >= p_.halfLengthMm
                           ? 0.0
                           : p_.radiusMm * p_.diameterReduction * 0.5 * kPi / p_.halfLengthMm *
                                 std::sin(kPi * q.z() / p_.halfLengthMm);  // dR/dz
  const double eta = r / radius;
  const double throat = 1.0 - p_.diameterReduction;
  // Centreline speed p_.peakAxialCmS at the throat in peak systole (waveform 1).
  const double axial = systolicWaveform(phase) * p_.peakAxialCmS * throat * throat *
                       (p_.radiusMm / radius) * (p_.radiusMm / radius) * (1.0 - eta * eta);
  const double radial = eta * slope * axial;  // outward, along (x, y) / r
  if (r < 1e-12) return {0.0, 0.0, axial};
  return {radial * q.x() / r, radial * q.y() / r, axial};
}

double SwirlTubePhantom::swirlStrength(std::size_t segment, double phase) const {
  const auto& g = p_.segments.at(segment);
  const double s = (phase - g.onPhase) / (g.offPhase - g.onPhase);
  return s > 0.0 && s < 1.0 ? std::pow(std::sin(kPi * s), 2) : 0.0;
}

double SwirlTubePhantom::swirlCentreMm(std::size_t segment, double phase) const {
  const auto& g = p_.segments.at(segment);
  const double s = std::clamp((phase - g.onPhase) / (g.offPhase - g.onPhase), 0.0, 1.0);
  return g.startMm + s * (g.endMm - g.startMm);
}

double SwirlTubePhantom::swirlAt(double zMm, double phase) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < p_.segments.size(); ++i) {
    const double along = (zMm - swirlCentreMm(i, phase)) / p_.envelopeMm;
    sum += p_.segments[i].sense * p_.segments[i].amplitude * swirlStrength(i, phase) *
           std::exp(-0.5 * along * along);
  }
  return sum;
}

std::vector<std::unique_ptr<FlowPhantom>> SwirlTubePhantom::vortexComponents() const {
  std::vector<std::unique_ptr<FlowPhantom>> out;
  if (!p_.truthPerSwirl) return out;
  for (const auto& segment : p_.segments) {
    SwirlTubeParams one = p_;
    one.segments = {segment};
    auto component = std::make_unique<SwirlTubePhantom>(one, name_);
    component->setCentre(centreLps());
    out.push_back(std::move(component));
  }
  return out;
}

bool SwirlTubePhantom::insideLumen(const Eigen::Vector3d& lps) const {
  return insideTube(local(lps), p_.radiusMm);
}

double SwirlTubePhantom::peakSpeedCmS() const {
  // The largest speed over the cycle, sampled over phase and radius at each segment's centre
  // (where its envelope is 1): the axial waveform and the swirls peak at different phases.
  double largest = 0.0;
  for (int t = 0; t < 400; ++t) {
    const double phase = t / 400.0;
    const double w = systolicWaveform(phase);
    for (std::size_t i = 0; i < p_.segments.size(); ++i) {
      const double envelope = std::abs(swirlAt(swirlCentreMm(i, phase), phase));
      for (int r = 0; r <= 200; ++r) {
        const double x = r / 200.0;
        const double axial = p_.peakAxialCmS * w * (1.0 - x * x);
        const double swirl = p_.swirlRatio * p_.peakAxialCmS * envelope * 4.0 * x * (1.0 - x * x);
        largest = std::max(largest, std::hypot(axial, swirl));
      }
    }
  }
  return largest;
}

Eigen::Vector3d SwirlTubePhantom::velocityCmS(const Eigen::Vector3d& lps, double phase) const {
  const Eigen::Vector3d q = local(lps);
  if (!insideTube(q, p_.radiusMm)) return Eigen::Vector3d::Zero();
  const double r = std::hypot(q.x(), q.y());
  const double x = r / p_.radiusMm;
  const double w = systolicWaveform(phase);
  const double swirl =
      p_.swirlRatio * p_.peakAxialCmS * swirlAt(q.z(), phase) * 4.0 * x * (1.0 - x * x);
  // Azimuthal (-y, x) / r, counter-clockwise seen from S.
  const Eigen::Vector3d azimuthal =
      r > 1e-12 ? Eigen::Vector3d(-q.y() / r, q.x() / r, 0.0) : Eigen::Vector3d::Zero();
  return swirl * azimuthal + Eigen::Vector3d(0.0, 0.0, p_.peakAxialCmS * w * (1.0 - x * x));
}

}  // namespace flowlens::phantom
