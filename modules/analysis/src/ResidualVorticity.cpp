// 3D residual vorticity (Kolar 2007): the largest 2D residual vorticity over all planes through
// the point. The value in a plane depends on its normal n only: |n . w| (w = curl v) minus the
// spread of the in-plane strain eigenvalues.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "flowlens/analysis/VortexCriteria.h"

namespace flowlens::analysis {
namespace {

// Two unit vectors completing n to an orthonormal basis.
std::pair<Eigen::Vector3d, Eigen::Vector3d> planeBasis(const Eigen::Vector3d& n) {
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = n.cross(helper).normalized();
  return {e1, n.cross(e1)};
}

}  // namespace

double residualVorticityInPlane(const Eigen::Matrix3d& j, const Eigen::Vector3d& n) {
  const auto [e1, e2] = planeBasis(n);
  const double ux = e1.dot(j * e1), uy = e1.dot(j * e2);
  const double vx = e2.dot(j * e1), vy = e2.dot(j * e2);
  return std::abs(vx - uy) - std::hypot(ux - vy, vx + uy);
}

namespace {

// The brute force's plane normals with, for each, the coefficients that give the in-plane
// strain terms from the six entries of S = (Sxx, Syy, Szz, Sxy, Sxz, Syz):
// s11 - s22 = a . S6 and s12 = b . S6 (s11 = e1' S e1, s22 = e2' S e2, s12 = e1' S e2).
struct BruteForceTable {
  std::vector<Eigen::Vector3d> normals;
  std::vector<Eigen::Matrix<double, 6, 1>> a, b;
};

Eigen::Matrix<double, 6, 1> quadratic(const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
  // x' S y for symmetric S, as coefficients of (Sxx, Syy, Szz, Sxy, Sxz, Syz).
  Eigen::Matrix<double, 6, 1> q;
  q << x[0] * y[0], x[1] * y[1], x[2] * y[2], x[0] * y[1] + x[1] * y[0], x[0] * y[2] + x[2] * y[0],
      x[1] * y[2] + x[2] * y[1];
  return q;
}

const BruteForceTable& bruteForceTable() {
  static const BruteForceTable table = [] {
    constexpr double kDegree = std::numbers::pi / 180.0;
    BruteForceTable t;
    t.normals.push_back(Eigen::Vector3d::UnitZ());
    for (int theta = 1; theta <= 90; ++theta) {
      for (int phi = 0; phi < 360; ++phi) {
        const double th = theta * kDegree, ph = phi * kDegree;
        t.normals.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                               std::cos(th));
      }
    }
    for (const auto& n : t.normals) {
      const auto [e1, e2] = planeBasis(n);
      t.a.push_back(quadratic(e1, e1) - quadratic(e2, e2));
      t.b.push_back(quadratic(e1, e2));
    }
    return t;
  }();
  return table;
}

}  // namespace

ResidualVorticity residualVorticityBruteForce(const Eigen::Matrix3d& j) {
  const auto& table = bruteForceTable();
  const Eigen::Matrix3d s = 0.5 * (j + j.transpose());
  Eigen::Matrix<double, 6, 1> s6;
  s6 << s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(0, 2), s(1, 2);
  const Eigen::Vector3d w = vorticity(j);
  ResidualVorticity best;
  best.value = -1e300;
  for (std::size_t k = 0; k < table.normals.size(); ++k) {
    const double d = table.a[k].dot(s6), o = 2.0 * table.b[k].dot(s6);
    const double spread = std::sqrt(d * d + o * o);  // no overflow risk at 1/s scales: not hypot
    const double value = std::abs(table.normals[k].dot(w)) - spread;
    if (value > best.value) {
      best.value = value;
      best.normal = table.normals[k];
    }
  }
  best.evaluations = static_cast<int>(table.normals.size());
  best.value = std::max(best.value, 0.0);
  return best;
}

namespace {

// The 2D residual vorticity as a function of the plane normal only, without an in-plane basis:
// for symmetric S restricted to the plane n-perp, trace = tr S - n'Sn and determinant =
// n' adj(S) n, so the eigenvalue spread is sqrt(trace^2 - 4 det).
class PlaneObjective {
 public:
  explicit PlaneObjective(const Eigen::Matrix3d& j)
      : s_(0.5 * (j + j.transpose())), w_(vorticity(j)), trace_(s_.trace()) {
    // adj(S) of a symmetric matrix: the cofactor matrix.
    adj_(0, 0) = s_(1, 1) * s_(2, 2) - s_(1, 2) * s_(1, 2);
    adj_(1, 1) = s_(0, 0) * s_(2, 2) - s_(0, 2) * s_(0, 2);
    adj_(2, 2) = s_(0, 0) * s_(1, 1) - s_(0, 1) * s_(0, 1);
    adj_(0, 1) = adj_(1, 0) = s_(0, 2) * s_(1, 2) - s_(0, 1) * s_(2, 2);
    adj_(0, 2) = adj_(2, 0) = s_(0, 1) * s_(1, 2) - s_(0, 2) * s_(1, 1);
    adj_(1, 2) = adj_(2, 1) = s_(0, 1) * s_(0, 2) - s_(0, 0) * s_(1, 2);
  }
  double operator()(const Eigen::Vector3d& n) const {
    const double t = trace_ - n.dot(s_ * n);
    const double spread2 = t * t - 4.0 * n.dot(adj_ * n);
    return std::abs(n.dot(w_)) - std::sqrt(std::max(spread2, 0.0));
  }

 private:
  Eigen::Matrix3d s_, adj_;
  Eigen::Vector3d w_;
  double trace_;
};

// The 8 tangent directions of the pattern search, as (cos, sin) of multiples of 45 degrees.
constexpr double kHalfSqrt2 = 0.70710678118654752440;
constexpr double kCompass[8][2] = {
    {1, 0},  {kHalfSqrt2, kHalfSqrt2},   {0, 1},  {-kHalfSqrt2, kHalfSqrt2},
    {-1, 0}, {-kHalfSqrt2, -kHalfSqrt2}, {0, -1}, {kHalfSqrt2, -kHalfSqrt2}};

// Pattern search on the sphere: from n, try 8 tangent directions at `step` radians; move to the
// first that improves, else halve the step, until it is below `finalStep`.
double refine(const PlaneObjective& objective, Eigen::Vector3d& n, double value, int& evaluations) {
  constexpr double kFinalStep = 1e-4;  // radians; the value changes by less than 1e-4 |J| within it
  double step = 0.15;                  // about half the spacing of the start directions
  while (step > kFinalStep) {
    const auto [t1, t2] = planeBasis(n);
    const double c = std::cos(step), sn = std::sin(step);
    bool improved = false;
    for (int d = 0; d < 8 && !improved; ++d) {
      const Eigen::Vector3d direction = kCompass[d][0] * t1 + kCompass[d][1] * t2;
      const Eigen::Vector3d candidate = (n * c + direction * sn).normalized();
      const double v = objective(candidate);
      ++evaluations;
      if (v > value) {
        value = v;
        n = candidate;
        improved = true;
      }
    }
    if (!improved) step *= 0.5;
  }
  return value;
}

// 64 directions spread evenly over the hemisphere (a Fibonacci lattice; normals n and -n are the
// same plane).
const std::vector<Eigen::Vector3d>& latticeStarts() {
  static const std::vector<Eigen::Vector3d> starts = [] {
    constexpr int kLattice = 64;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    std::vector<Eigen::Vector3d> out;
    for (int k = 0; k < kLattice; ++k) {
      const double z = (k + 0.5) / kLattice;
      const double r = std::sqrt(1.0 - z * z);
      out.emplace_back(r * std::cos(golden * k), r * std::sin(golden * k), z);
    }
    return out;
  }();
  return starts;
}

}  // namespace

ResidualVorticity residualVorticityFast(const Eigen::Matrix3d& j) {
  // Starts: the vorticity direction, the real eigenvectors of J, the strain eigenvectors, and
  // 64 directions spread evenly over the hemisphere (a Fibonacci lattice): the landscape can
  // have narrow peaks far from the physical directions.
  std::vector<Eigen::Vector3d> starts;
  const Eigen::Vector3d w = vorticity(j);
  if (w.norm() > 0.0) starts.push_back(w.normalized());
  Eigen::EigenSolver<Eigen::Matrix3d> eigen(j);
  for (int k = 0; k < 3; ++k) {
    if (std::abs(eigen.eigenvalues()[k].imag()) < 1e-12) {
      const Eigen::Vector3d r = eigen.eigenvectors().col(k).real();
      if (r.norm() > 0.0) starts.push_back(r.normalized());
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> strain;
  strain.computeDirect(0.5 * (j + j.transpose()));
  for (int k = 0; k < 3; ++k) starts.push_back(strain.eigenvectors().col(k));
  const auto& lattice = latticeStarts();
  starts.insert(starts.end(), lattice.begin(), lattice.end());
  const PlaneObjective objective(j);
  ResidualVorticity best;
  std::vector<std::pair<double, std::size_t>> ranked;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    ranked.emplace_back(objective(starts[k]), k);
    ++best.evaluations;
  }
  std::sort(ranked.begin(), ranked.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  best.value = -1e300;
  // The best starts of distinct peaks: a start within kSamePeak of one refined already (as a
  // plane, n and -n alike) most likely climbs the same peak.
  constexpr std::size_t kRefined = 3;
  constexpr double kSamePeakCos = 0.94;  // 20 degrees
  std::vector<Eigen::Vector3d> refined;
  for (std::size_t r = 0; r < ranked.size() && refined.size() < kRefined; ++r) {
    Eigen::Vector3d n = starts[ranked[r].second];
    const bool near = std::any_of(refined.begin(), refined.end(), [&](const Eigen::Vector3d& m) {
      return std::abs(m.dot(n)) > kSamePeakCos;
    });
    if (near) continue;
    refined.push_back(n);
    const double value = refine(objective, n, ranked[r].first, best.evaluations);
    if (value > best.value) {
      best.value = value;
      best.normal = n;
    }
  }
  best.value = best.value > 0.0 ? best.value : 0.0;  // exactly 0: no vortex in any plane
  return best;
}

}  // namespace flowlens::analysis
