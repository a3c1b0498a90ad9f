// The divergence-free filter (analysis/DivergenceFreeProjection.h) against fields whose parts are
// known: a linear solenoidal flow through the field of view's faces stays exactly, the gradient
// of a bump goes, the vorticity does not change, and on the noisy arch phantom the velocity
// comes closer to the phantom's truth.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "TestSupport.h"
#include "flowlens/analysis/DivergenceFreeProjection.h"
#include "flowlens/phantom/GroundTruth.h"

using namespace flowlens;
using namespace flowlens::analysis;

namespace {

// One frame on an oblique, anisotropic grid with `velocity` (cm/s, LPS) at each voxel centre.
template <typename Field>
FlowSeries sampledSeries(const Field& velocity) {
  FlowSeries s;
  VolumeGeometry& g = s.geometry;
  g.size = {34, 30, 26};
  g.spacingMm = {2.0, 2.2, 2.6};
  g.originLps = {-30.0, -35.0, -28.0};
  g.direction = (Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(-0.25, Eigen::Vector3d::UnitX()))
                    .toRotationMatrix();
  s.triggerTimesMs = {0.0};
  s.allocate(g, 1);
  for (std::size_t v = 0; v < g.voxelCount(); ++v) {
    const Eigen::Vector3d u = velocity(g.lpsOfVoxel(v));
    for (int c = 0; c < 3; ++c) s.velocityCmS[0][c][v] = static_cast<float>(u[c]);
  }
  return s;
}

// A rotation about an oblique axis through `centre` with a uniform flow along S: divergence-free,
// and it crosses the grid's faces.
Eigen::Vector3d solenoidal(const Eigen::Vector3d& lps) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.4, 1.0).normalized();
  return 1.5 * axis.cross(lps - Eigen::Vector3d(2.0, -3.0, 1.0)) + Eigen::Vector3d(0.0, 0.0, 40.0);
}

// The gradient of a Gaussian bump (sigma 7 mm) well inside the grid: all of it is compressive.
Eigen::Vector3d bumpGradient(const Eigen::Vector3d& lps) {
  const Eigen::Vector3d r = lps - Eigen::Vector3d(-3.0, 2.0, 4.0);
  const double sigma = 7.0;
  return -30.0 * r / sigma * std::exp(-r.squaredNorm() / (2.0 * sigma * sigma));
}

// Voxels at least `margin` from every face.
bool interior(const VolumeGeometry& g, std::size_t v, int margin) {
  const auto ijk = g.ijkOf(v);
  for (int d = 0; d < 3; ++d)
    if (ijk[d] < margin || ijk[d] >= g.size[d] - margin) return false;
  return true;
}

// The vorticity of frame 0 at v by central differences, on the grid's axes (cm/s per mm).
Eigen::Vector3d curlOnGridAxes(const FlowSeries& s, std::size_t v) {
  const VolumeGeometry& g = s.geometry;
  const auto ijk = g.ijkOf(v);
  Eigen::Matrix3d jacobian;  // d u_a / d x_d, u_a along grid axis a
  for (int d = 0; d < 3; ++d) {
    auto step = ijk;
    step[d] += 1;
    const std::size_t after = g.linearIndex(step[0], step[1], step[2]);
    step[d] -= 2;
    const std::size_t before = g.linearIndex(step[0], step[1], step[2]);
    for (int a = 0; a < 3; ++a) {
      double difference = 0.0;
      for (int c = 0; c < 3; ++c)
        difference +=
            g.direction(c, a) * (double(s.velocityCmS[0][c][after]) - s.velocityCmS[0][c][before]);
      jacobian(a, d) = difference / (2.0 * g.spacingMm[d]);
    }
  }
  return {jacobian(2, 1) - jacobian(1, 2), jacobian(0, 2) - jacobian(2, 0),
          jacobian(1, 0) - jacobian(0, 1)};
}

std::vector<std::uint8_t> everyVoxel(const FlowSeries& s) {
  return std::vector<std::uint8_t>(s.geometry.voxelCount(), 1);
}

}  // namespace

TEST(DivergenceFreeProjection, KeepsALinearSolenoidalFlowThroughTheFacesExactly) {
  FlowSeries s = sampledSeries(solenoidal);
  const FlowSeries before = s;
  projectDivergenceFree(s, everyVoxel(s), std::vector<std::uint8_t>(s.geometry.voxelCount(), 0));
  for (int c = 0; c < 3; ++c)
    for (std::size_t v = 0; v < s.geometry.voxelCount(); ++v)
      ASSERT_NEAR(s.velocityCmS[0][c][v], before.velocityCmS[0][c][v], 1e-3) << v;
}

TEST(DivergenceFreeProjection, RemovesTheGradientOfABumpAndLeavesTheRest) {
  FlowSeries s = sampledSeries(
      [](const Eigen::Vector3d& p) -> Eigen::Vector3d { return solenoidal(p) + bumpGradient(p); });
  projectDivergenceFree(s, everyVoxel(s), std::vector<std::uint8_t>(s.geometry.voxelCount(), 0));
  const VolumeGeometry& g = s.geometry;
  double error = 0.0, removed = 0.0;
  for (std::size_t v = 0; v < g.voxelCount(); ++v) {
    // Away from the faces, whose voxels' divergence the filter leaves.
    if (!interior(g, v, kWallReachVoxels + 2)) continue;
    const Eigen::Vector3d p = g.lpsOfVoxel(v);
    const Eigen::Vector3d result(s.velocityCmS[0][0][v], s.velocityCmS[0][1][v],
                                 s.velocityCmS[0][2][v]);
    error += (result - solenoidal(p)).squaredNorm();
    removed += bumpGradient(p).squaredNorm();
  }
  const double left = std::sqrt(error / removed);
  std::cout << "RMS of the bump's gradient left: " << left << " of it\n";
  // Exact on the cells' faces, each projection leaves part of the gradient at their centres
  // (measured: 0.124 after one pass, 0.097 after three).
  EXPECT_LT(left, 0.11);
}

TEST(DivergenceFreeProjection, LeavesTheVorticityAndTheVoxelsOutsideTheSignalAsTheyWere) {
  FlowSeries s = sampledSeries(
      [](const Eigen::Vector3d& p) -> Eigen::Vector3d { return solenoidal(p) + bumpGradient(p); });
  std::mt19937 random(5);
  std::normal_distribution<float> noise(0.0f, 8.0f);
  for (auto& c : s.velocityCmS[0])
    for (float& x : c) x += noise(random);
  // A slab of "air" (no signal) whose velocity is large noise.
  const VolumeGeometry& g = s.geometry;
  std::vector<std::uint8_t> signal = everyVoxel(s);
  std::uniform_real_distribution<float> air(-150.0f, 150.0f);
  for (std::size_t v = 0; v < g.voxelCount(); ++v)
    if (g.ijkOf(v)[0] < 4) {
      signal[v] = 0;
      for (auto& c : s.velocityCmS[0]) c[v] = air(random);
    }
  const FlowSeries before = s;
  projectDivergenceFree(s, signal, std::vector<std::uint8_t>(s.geometry.voxelCount(), 0));
  double change = 0.0;
  for (std::size_t v = 0; v < g.voxelCount(); ++v) {
    for (int c = 0; c < 3; ++c) {
      const double d = s.velocityCmS[0][c][v] - before.velocityCmS[0][c][v];
      if (!signal[v]) {
        ASSERT_EQ(d, 0.0) << "voxel " << v << " outside the signal changed";
      }
      change += d * d;
    }
    // Away from the air and the faces, where the difference of a difference commutes.
    if (interior(g, v, 1) && g.ijkOf(v)[0] > 5) {
      const Eigen::Vector3d was = curlOnGridAxes(before, v), is = curlOnGridAxes(s, v);
      ASSERT_LT((is - was).norm(), 1e-3 * (1.0 + was.norm())) << "voxel " << v;
    }
  }
  EXPECT_GT(std::sqrt(change / double(g.voxelCount())), 2.0);  // it did change the field
}

TEST(DivergenceFreeProjection, BringsTheNoisyArchCloserToItsTruthWithoutMovingTheTruth) {
  test::SmallStudySpec spec;
  spec.size = {48, 60, 14};
  spec.spacingMm = {2.0, 2.0, 2.0};
  spec.tiltDeg = {12.0, -8.0, 15.0};
  spec.frames = 6;
  spec.vencCmS = 200.0;
  spec.peakCmS = 120.0;
  spec.snr = 15.0;
  spec.seed = 3;
  const auto acq = test::simulateSmallStudy(spec);
  FlowSeries measured = phantom::measuredSeries(acq);
  FlowSeries truth = measured;
  for (std::size_t f = 0; f < truth.frameCount(); ++f)
    for (int c = 0; c < 3; ++c)
      truth.velocityCmS[f][c].assign(acq.trueVelocityCmS[f][c].begin(),
                                     acq.trueVelocityCmS[f][c].end());
  std::vector<std::uint8_t> lumen(acq.tissueClass.size());
  for (std::size_t v = 0; v < lumen.size(); ++v)
    lumen[v] = acq.tissueClass[v] == static_cast<std::uint8_t>(phantom::TissueClass::Blood);
  const auto signal = signalVoxels(measured, lumen);
  std::size_t signalCount = 0, air = 0;
  for (std::size_t v = 0; v < lumen.size(); ++v) {
    signalCount += signal[v];
    air += acq.tissueClass[v] == static_cast<std::uint8_t>(phantom::TissueClass::Air);
  }
  ASSERT_GT(air, 1000u);
  EXPECT_LT(signalCount, lumen.size() - air / 2) << "most air should be left out";

  auto rmsInLumen = [&](const FlowSeries& a, const FlowSeries& b) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t f = 0; f < a.frameCount(); ++f)
      for (std::size_t v = 0; v < lumen.size(); ++v)
        if (lumen[v]) {
          for (int c = 0; c < 3; ++c) {
            const double d = a.velocityCmS[f][c][v] - b.velocityCmS[f][c][v];
            sum += d * d;
          }
          ++n;
        }
    return std::sqrt(sum / double(n));
  };
  const double noiseBefore = rmsInLumen(measured, truth);
  FlowSeries filtered = measured;
  projectDivergenceFree(filtered, signal, lumen);
  const double noiseAfter = rmsInLumen(filtered, truth);
  FlowSeries truthFiltered = truth;
  projectDivergenceFree(truthFiltered, signal, lumen);
  const double bias = rmsInLumen(truthFiltered, truth);
  std::cout << "arch at SNR 15: velocity error in the lumen " << noiseBefore << " -> " << noiseAfter
            << " cm/s; the truth moved by " << bias << " cm/s\n";
  // Measured 2026-12-25: 10.42 -> 10.01 cm/s (one pass: 10.16), the truth moved by 0.21 (with
  // the divergence left out only one voxel from the wall and the faces: 0.36; not at all: 1.83).
  EXPECT_LT(noiseAfter, 0.97 * noiseBefore);
  EXPECT_LT(bias, 0.03 * noiseBefore);
}
