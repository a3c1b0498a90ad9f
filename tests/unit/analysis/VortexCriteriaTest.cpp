// Velocity gradients and vortex criteria against analytic answers.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "flowlens/analysis/VortexCriteria.h"

using namespace flowlens;
using namespace flowlens::analysis;

namespace {

// An oblique, anisotropic grid centred near the origin.
VolumeGeometry obliqueGrid(std::array<int, 3> size, Eigen::Vector3d spacing) {
  VolumeGeometry g;
  g.size = size;
  g.spacingMm = spacing;
  g.direction = rotationFromLpsAnglesDeg(20, -35, 50);
  g.originLps = -g.direction *
                spacing.cwiseProduct(Eigen::Vector3d(size[0] - 1, size[1] - 1, size[2] - 1)) / 2;
  return g;
}

// Samples v(x) (cm/s, x in mm) on the grid.
std::array<FloatVolume, 3> sample(const VolumeGeometry& g,
                                  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& v) {
  std::array<FloatVolume, 3> out;
  for (auto& c : out) c.resize(g.voxelCount());
  for (int k = 0; k < g.size[2]; ++k) {
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const Eigen::Vector3d x = v(g.lpsFromIjk(Eigen::Vector3d(i, j, k)));
        for (int c = 0; c < 3; ++c) out[c][g.linearIndex(i, j, k)] = static_cast<float>(x[c]);
      }
    }
  }
  return out;
}

}  // namespace

TEST(VelocityGradient, LinearFieldsAreExactInPatientAxesForBothMethods) {
  const auto g = obliqueGrid({20, 16, 12}, {1.7, 2.3, 3.1});
  Eigen::Matrix3d a;  // (cm/s) per mm
  a << 0.3, -1.2, 0.5, 0.8, -0.1, 0.4, -0.6, 0.2, -0.2;
  const auto v = sample(g, [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(a * x + Eigen::Vector3d(5, -3, 2));
  });
  const Eigen::Matrix3d expected = 10.0 * a;  // 1/s
  for (auto method : {DerivativeMethod::CentralDifference, DerivativeMethod::GaussianDerivative}) {
    GradientOptions options;
    options.method = method;
    const auto field = velocityGradient(g, v, options);
    // Gaussian kernels reach 3 voxels: look away from the clamped border.
    const int margin = method == DerivativeMethod::GaussianDerivative ? 3 : 0;
    double worst = 0.0;
    for (int k = margin; k < g.size[2] - margin; ++k) {
      for (int j = margin; j < g.size[1] - margin; ++j) {
        for (int i = margin; i < g.size[0] - margin; ++i) {
          worst =
              std::max(worst, (field.at(g.linearIndex(i, j, k)) - expected).cwiseAbs().maxCoeff());
        }
      }
    }
    EXPECT_LT(worst, 2e-3) << (margin ? "gaussian" : "central");  // float storage of ~10 1/s values
  }
}

TEST(VelocityGradient, CentralDifferencesDoNotReachAcrossTheMask) {
  const auto g = obliqueGrid({12, 10, 8}, {2.0, 2.0, 2.0});
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity() * 0.5;
  std::vector<std::uint8_t> mask(g.voxelCount());
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 12; ++i) mask[g.linearIndex(i, j, k)] = i < 6;
  auto v = sample(g, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(a * x); });
  for (std::size_t n = 0; n < mask.size(); ++n) {
    if (!mask[n]) v[0][n] = 1e4f;  // garbage outside
  }
  const auto field = velocityGradient(g, v, {}, &mask);
  const Eigen::Matrix3d at = field.at(g.linearIndex(5, 4, 4));  // on the mask border
  EXPECT_LT((at - 10.0 * a).cwiseAbs().maxCoeff(), 2e-3);
}

TEST(VelocityGradient, GaussianDerivativeHasAbout6Point7TimesLowerNoiseGain) {
  // On white noise: central differences pass sigma^2 / 2 per axis; a sigma = 1 voxel Gaussian
  // derivative about 0.0112 sigma^2 (sum d^2 (sum g^2)^2), a ratio of standard deviations of
  // 6.68 (thesis 4.4.2: about 6.7).
  VolumeGeometry g;
  g.size = {48, 48, 48};
  std::mt19937 rng(3);
  std::normal_distribution<float> noise;
  std::array<FloatVolume, 3> v;
  for (auto& c : v) {
    c.resize(g.voxelCount());
    for (auto& x : c) x = noise(rng);
  }
  auto deviation = [&](DerivativeMethod method) {
    GradientOptions options;
    options.method = method;
    const auto field = velocityGradient(g, v, options);
    double sum = 0.0;
    std::size_t n = 0;
    for (int k = 4; k < 44; ++k)
      for (int j = 4; j < 44; ++j)
        for (int i = 4; i < 44; ++i) {
          const double x = field.components[0][g.linearIndex(i, j, k)];
          sum += x * x;
          ++n;
        }
    return std::sqrt(sum / static_cast<double>(n));
  };
  const double ratio = deviation(DerivativeMethod::CentralDifference) /
                       deviation(DerivativeMethod::GaussianDerivative);
  EXPECT_NEAR(ratio, 6.68, 0.3);  // 64000 samples: about 1 % sampling error
}

TEST(Criteria, LinearFieldsHaveTheirAnalyticValues) {
  const double omega = 3.0;
  Eigen::Matrix3d rotation;  // solid-body rotation about S with angular velocity omega
  rotation << 0, -omega, 0, omega, 0, 0, 0, 0, 0;
  EXPECT_NEAR(lambda2(rotation), -omega * omega, 1e-12);
  EXPECT_NEAR(qCriterion(rotation), omega * omega, 1e-12);
  EXPECT_LT((vorticity(rotation) - Eigen::Vector3d(0, 0, 2 * omega)).norm(), 1e-12);
  EXPECT_NEAR(residualVorticityBruteForce(rotation).value, 2 * omega, 1e-12);
  EXPECT_NEAR(residualVorticityFast(rotation).value, 2 * omega, 1e-9);

  Eigen::Matrix3d strain = Eigen::Vector3d(2.0, -2.0, 0.0).asDiagonal();  // pure strain
  EXPECT_NEAR(lambda2(strain), 4.0, 1e-12);
  EXPECT_NEAR(qCriterion(strain), -4.0, 1e-12);
  EXPECT_EQ(residualVorticityFast(strain).value, 0.0);  // exactly: no vortex in any plane
  EXPECT_EQ(residualVorticityBruteForce(strain).value, 0.0);

  Eigen::Matrix3d shear;  // simple shear: vorticity and strain of equal strength
  shear << 0, 1.5, 0, 0, 0, 0, 0, 0, 0;
  EXPECT_NEAR(lambda2(shear), 0.0, 1e-12);
  EXPECT_NEAR(qCriterion(shear), 0.0, 1e-12);
  EXPECT_NEAR(residualVorticityFast(shear).value, 0.0, 1e-9);
}

TEST(Criteria, LambOseenVortexMatchesTheAnalyticLambda2AndQ) {
  // u_theta(r) = Gamma / (2 pi r) (1 - exp(-r^2 / rc^2)) about S. For a planar vortex
  // lambda2 = -Q = S_rtheta^2 - w^2 / 4 with w = (1/r) d(r u)/dr and S_rtheta = (r/2) d(u/r)/dr.
  const double gamma = 2000.0;  // cm/s * mm
  const double rc = 6.0;        // mm
  auto u = [&](double r) {
    return gamma / (2 * std::numbers::pi * r) * (1 - std::exp(-r * r / (rc * rc)));
  };
  VolumeGeometry g;
  g.size = {81, 81, 5};
  g.spacingMm = {0.4, 0.4, 0.4};
  g.originLps = Eigen::Vector3d(-16.0, -16.0, -0.8);
  const auto v = sample(g, [&](const Eigen::Vector3d& x) {
    const double r = std::hypot(x[0], x[1]);
    if (r < 1e-9) return Eigen::Vector3d::Zero().eval();
    return Eigen::Vector3d(-x[1] / r * u(r), x[0] / r * u(r), 0.0);
  });
  const auto field = velocityGradient(g, v);
  for (double r : {1.2, 4.0, 6.0, 9.2, 14.0}) {
    const int i = static_cast<int>(std::lround((r + 16.0) / 0.4));
    const double rs = -16.0 + 0.4 * i;  // the sampled radius (on the L axis)
    const double h = 1e-4;
    const double w = ((rs + h) * u(rs + h) - (rs - h) * u(rs - h)) / (2 * h) / rs;
    const double srt = 0.5 * rs * ((u(rs + h) / (rs + h)) - (u(rs - h) / (rs - h))) / (2 * h);
    const double expected = 100.0 * (srt * srt - 0.25 * w * w);  // (10 /s per cm/s/mm)^2
    const Eigen::Matrix3d j = field.at(g.linearIndex(i, 40, 2));
    // Central differences on 0.4 mm against a 6 mm core: O(h^2) error of a few per cent of the
    // core value.
    const double scale = 100.0 * std::pow(gamma / (2 * std::numbers::pi * rc * rc), 2);
    EXPECT_NEAR(lambda2(j), expected, 0.02 * scale) << "r = " << rs;
    EXPECT_NEAR(qCriterion(j), -expected, 0.02 * scale) << "r = " << rs;
  }
}

TEST(ResidualVorticity, ExactlyZeroWhereNoPlaneHasAVortex) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n;
  for (int t = 0; t < 200; ++t) {
    Eigen::Matrix3d a;
    for (int k = 0; k < 9; ++k) a.data()[k] = n(rng);
    const Eigen::Matrix3d symmetric = a + a.transpose();  // no rotation at all
    EXPECT_EQ(residualVorticityFast(symmetric).value, 0.0);
    EXPECT_EQ(residualVorticityBruteForce(symmetric).value, 0.0);
  }
}

// The fast method's value is the 2D residual vorticity of the plane it reports, computed here
// with an explicit in-plane basis (t1, t2, n right-handed): the 2D gradient G = T' J T, its
// rotation g10 - g01 and its strain eigenvalue spread sqrt((g00 - g11)^2 + (g01 + g10)^2), so
// |rotation| - spread. This pins every term of the method's plane objective (its cofactors
// included), which the agreement with the brute force bounds only loosely.
TEST(ResidualVorticity, FastValueIsThe2DValueOfItsOwnPlane) {
  std::mt19937_64 rng(31);
  std::normal_distribution<double> n;
  int vortical = 0;
  for (int t = 0; t < 2000; ++t) {
    Eigen::Matrix3d j;
    for (int k = 0; k < 9; ++k) j.data()[k] = n(rng);
    const auto fast = residualVorticityFast(j);
    if (fast.value <= 0.0) continue;
    ++vortical;
    const Eigen::Vector3d normal = fast.normal.normalized();
    const Eigen::Vector3d helper =
        std::abs(normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d t1 = normal.cross(helper).normalized();
    const Eigen::Vector3d t2 = normal.cross(t1);  // t1 x t2 = n
    Eigen::Matrix<double, 3, 2> basis;
    basis << t1, t2;
    const Eigen::Matrix2d g = basis.transpose() * j * basis;
    const double rotation = g(1, 0) - g(0, 1);
    const double spread = std::hypot(g(0, 0) - g(1, 1), g(0, 1) + g(1, 0));
    EXPECT_NEAR(fast.value, std::abs(rotation) - spread, 1e-9 * j.norm()) << "gradient " << t;
  }
  EXPECT_GT(vortical, 1500);
}
