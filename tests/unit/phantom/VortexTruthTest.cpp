// The vortex truth and the detection score against fields whose lambda2 is known by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flowlens/phantom/MrForwardModel.h"
#include "flowlens/phantom/Phantoms.h"
#include "flowlens/phantom/VortexTruth.h"

using namespace flowlens;
using namespace flowlens::phantom;

namespace {

// Inside a cylinder of radius 20 mm along S: solid-body rotation about S at `omega(phase)` 1/s
// plus a simple shear of `shear` 1/s (v_L grows along P). lambda2 = -omega^2 for the rotation
// alone and 0 for the shear alone (S^2 + W^2 vanishes in the shear plane).
class HandField final : public FlowPhantom {
 public:
  HandField(double omega, double shear, bool transient)
      : omega_(omega), shear_(shear), transient_(transient) {}
  std::string name() const override { return "hand"; }
  double omegaAt(double phase) const {
    return transient_ ? omega_ * std::max(0.0, std::sin(2.0 * std::numbers::pi * phase)) : omega_;
  }
  Eigen::Vector3d velocityCmS(const Eigen::Vector3d& lps, double phase) const override {
    if (!insideLumen(lps)) return Eigen::Vector3d::Zero();
    const Eigen::Vector3d r = local(lps) / 10.0;  // cm
    return omegaAt(phase) * Eigen::Vector3d(-r.y(), r.x(), 0.0) +
           Eigen::Vector3d(shear_ * r.y(), 0.0, 0.0);
  }
  bool insideLumen(const Eigen::Vector3d& lps) const override {
    return local(lps).head<2>().norm() <= 20.0;
  }
  double peakSpeedCmS() const override { return 2.0 * (omega_ + shear_); }

 private:
  double omega_, shear_;
  bool transient_;
};

// A pure strain v = (20 x, 10 y, -30 z) 1/s (divergence-free): S^2 has eigenvalues 100, 400 and
// 900 1/s^2, so lambda2, the middle one, is 400 (the smallest or largest would be wrong).
class StrainField final : public FlowPhantom {
 public:
  std::string name() const override { return "strain"; }
  Eigen::Vector3d velocityCmS(const Eigen::Vector3d& lps, double) const override {
    const Eigen::Vector3d r = local(lps) / 10.0;  // cm
    return {20.0 * r.x(), 10.0 * r.y(), -30.0 * r.z()};
  }
  bool insideLumen(const Eigen::Vector3d&) const override { return true; }
  double peakSpeedCmS() const override { return 100.0; }
};

VolumeGeometry grid() {
  return centredGrid({24, 24, 8}, {2.0, 2.0, 2.0}, Eigen::Matrix3d::Identity(),
                     Eigen::Vector3d::Zero());
}

}  // namespace

TEST(VortexTruth, Lambda2OfRotationShearAndStrainIsKnownByHand) {
  const auto g = grid();
  const std::size_t centre = g.linearIndex(12, 12, 4);
  EXPECT_NEAR(trueLambda2(HandField(30.0, 0.0, false), g, 0.3)[centre], -900.0, 1e-3);
  EXPECT_NEAR(trueLambda2(HandField(0.0, 50.0, false), g, 0.3)[centre], 0.0, 1e-3);
  EXPECT_NEAR(trueLambda2(StrainField(), g, 0.3)[centre], 400.0, 1e-3);
  // Outside the lumen: 0.
  EXPECT_EQ(trueLambda2(HandField(30.0, 0.0, false), g, 0.3)[g.linearIndex(0, 0, 0)], 0.0f);
  // The gradient itself: d v_P / d x_L = omega, d v_L / d x_P = shear - omega.
  const Eigen::Matrix3d j =
      trueVelocityGradient(HandField(30.0, 50.0, false), Eigen::Vector3d(1, 2, 0), 0.3);
  EXPECT_NEAR(j(1, 0), 30.0, 1e-6);
  EXPECT_NEAR(j(0, 1), 20.0, 1e-6);
}

TEST(VortexTruth, AVortexThatStopsLeavesItsFramesWithoutTruth) {
  const auto g = grid();
  const auto masks = trueVortexMasks(HandField(30.0, 0.0, true), g, 8, 0.2);
  ASSERT_EQ(masks.size(), 8u);
  auto count = [](const std::vector<std::uint8_t>& m) {
    std::size_t n = 0;
    for (auto x : m) n += x;
    return n;
  };
  EXPECT_GT(count(masks[2]), 100u);  // phase 0.25: the vortex at its peak
  EXPECT_EQ(count(masks[0]), 0u);    // phase 0: omega = 0
  for (std::size_t f = 4; f < 8; ++f) EXPECT_EQ(count(masks[f]), 0u) << f;  // sin <= 0
  // A pure shear has no vortex in any frame.
  for (const auto& m : trueVortexMasks(HandField(0.0, 50.0, false), g, 4, 0.2))
    EXPECT_EQ(count(m), 0u);
}

TEST(VortexTruth, ScoreCountsRecallPrecisionWithOneVoxelToleranceAndFalseRegions) {
  const auto g = grid();
  std::vector<std::uint8_t> truth(g.voxelCount(), 0);
  for (int k = 2; k < 6; ++k)
    for (int j = 8; j < 12; ++j)
      for (int i = 8; i < 12; ++i) truth[g.linearIndex(i, j, k)] = 1;  // 64 voxels
  const auto same = scoreVortexDetection(g, truth, truth);
  EXPECT_EQ(same.trueVoxels, 64u);
  EXPECT_DOUBLE_EQ(same.recall(), 1.0);
  EXPECT_DOUBLE_EQ(same.precision(), 1.0);
  EXPECT_EQ(same.falseRegions, 0u);
  // Shifted by one voxel along i: every detected voxel is within one voxel of the truth, but a
  // quarter of the truth is missed.
  std::vector<std::uint8_t> shifted(g.voxelCount(), 0);
  for (int k = 2; k < 6; ++k)
    for (int j = 8; j < 12; ++j)
      for (int i = 9; i < 13; ++i) shifted[g.linearIndex(i, j, k)] = 1;
  const auto moved = scoreVortexDetection(g, truth, shifted);
  EXPECT_DOUBLE_EQ(moved.precision(), 1.0);
  EXPECT_DOUBLE_EQ(moved.recall(), 0.75);
  // And a separate blob of 8 voxels far away: one false region, precision 64 / 72.
  std::vector<std::uint8_t> extra = truth;
  for (int k = 2; k < 4; ++k)
    for (int j = 18; j < 20; ++j)
      for (int i = 18; i < 20; ++i) extra[g.linearIndex(i, j, k)] = 1;
  const auto blob = scoreVortexDetection(g, truth, extra);
  EXPECT_EQ(blob.falseRegions, 1u);
  EXPECT_DOUBLE_EQ(blob.precision(), 64.0 / 72.0);
  EXPECT_DOUBLE_EQ(blob.recall(), 1.0);
}

// Why the curved tube carries a lambda2 "vortex" (docs/methods/vortex-regions.md): for flow
// u(R, z) along a bend, lambda2 = -(u / R) du/dR, negative wherever the speed rises away from
// the bend's axis, which no-slip forces along the inner wall.
TEST(VortexTruth, ABendsLambda2IsMinusUOverRTimesDuDR) {
  const TorusParams p;
  const TorusPhantom torus(p);
  const double phase = 0.1;
  const double s = TorusPhantom::timeFactor(phase) * p.peakCmS;
  int inner = 0;
  for (const double offset : {-8.0, -5.0, -2.0, 1.0, 4.0, 7.0})
    for (const double z : {-3.0, 0.0, 2.5}) {
      const double R = p.majorRadiusMm + offset;
      const double angle = 0.3 + offset;  // anywhere around the bend
      const Eigen::Vector3d at(R * std::cos(angle), R * std::sin(angle), z);
      const double d2 = (offset * offset + z * z) / (p.minorRadiusMm * p.minorRadiusMm);
      if (d2 >= 0.95) continue;
      const double u = s * (1.0 - d2);                                              // cm/s
      const double dudR = s * -2.0 * offset / (p.minorRadiusMm * p.minorRadiusMm);  // cm/s per mm
      const double expected = -100.0 * (u / R) * dudR;  // (cm/s per mm)^2 = 100 / s^2
      const Eigen::Matrix3d j = trueVelocityGradient(torus, at, phase);
      const Eigen::Matrix3d sym = 0.5 * (j + j.transpose()), anti = 0.5 * (j - j.transpose());
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(sym * sym + anti * anti);
      EXPECT_NEAR(eigen.eigenvalues()[1], expected, 1e-3 * (1.0 + std::abs(expected)))
          << "offset " << offset << " z " << z;
      if (offset < 0) {
        EXPECT_LT(eigen.eigenvalues()[1], 0.0);  // the inner half: a lambda2 "vortex"
        ++inner;
      }
    }
  EXPECT_GE(inner, 6);
}
