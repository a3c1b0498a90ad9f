// POD on the thesis' torus test (4.3) and against an SVD of the snapshot matrix.

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "TestSupport.h"
#include "flowlens/analysis/ProperOrthogonalDecomposition.h"
#include "flowlens/phantom/GroundTruth.h"

using namespace flowlens;

namespace {

// The torus of circular flow scaled in time by one factor (one POD mode), 17 frames, noiseless.
FlowSeries torusSeries() {
  test::SmallStudySpec spec;
  spec.shape = "torus";
  spec.size = {44, 12, 44};  // sagittal: P x S x L, covering the torus (radius 40 + 10 mm)
  spec.spacingMm = {2.5, 2.5, 2.5};
  spec.frames = 17;
  spec.vencCmS = 1000.0;  // no wrapping
  spec.peakCmS = 60.0;
  spec.snr = 0.0;
  return phantom::measuredSeries(test::simulateSmallStudy(spec));
}

double energy(const FlowSeries& s) {
  double sum = 0.0;
  for (const auto& frame : s.velocityCmS) {
    for (const auto& c : frame) {
      for (float v : c) sum += static_cast<double>(v) * v;
    }
  }
  return sum;
}

double differenceEnergy(const FlowSeries& a, const FlowSeries& b) {
  double sum = 0.0;
  for (std::size_t f = 0; f < a.frameCount(); ++f) {
    for (int c = 0; c < 3; ++c) {
      for (std::size_t v = 0; v < a.geometry.voxelCount(); ++v) {
        const double d = a.velocityCmS[f][c][v] - b.velocityCmS[f][c][v];
        sum += d * d;
      }
    }
  }
  return sum;
}

}  // namespace

TEST(Pod, TorusNoiseFallsFrom65Point9ToTheThesisFigureWithOneMode) {
  const FlowSeries clean = torusSeries();
  // White noise on every voxel and frame, scaled so it is 65.9 % of the total energy.
  const double signal = energy(clean);
  const double samples =
      3.0 * static_cast<double>(clean.geometry.voxelCount() * clean.frameCount());
  const double sigma = std::sqrt(signal * 0.659 / 0.341 / samples);
  FlowSeries noisy = clean;
  std::mt19937_64 rng(17);
  std::normal_distribution<double> noise(0.0, sigma);
  for (auto& frame : noisy.velocityCmS) {
    for (auto& c : frame) {
      for (float& v : c) v += static_cast<float>(noise(rng));
    }
  }
  const double dataFraction = differenceEnergy(noisy, clean) / energy(noisy);
  EXPECT_NEAR(dataFraction, 0.659, 0.005);

  // A rank-one reconstruction keeps every voxel's noise along one temporal direction, 1/N of
  // it; a separately kept temporal mean (Eq. 9) keeps another 1/N. Expected noise fractions:
  // one mode alone 0.659/17 / (0.341 + 0.659/17) = 10.2 % (the thesis' figure), mean plus one
  // mode 2 * 0.659/17 / (0.341 + 2 * 0.659/17) = 18.5 %.
  const auto pod = analysis::computePod(noisy);
  EXPECT_EQ(analysis::modesForNoise(pod, sigma), 1u);  // Gavish-Donoho finds the single mode
  const FlowSeries withMean = analysis::reconstruct(noisy, pod, 1);
  const double meanFraction = differenceEnergy(withMean, clean) / energy(withMean);
  // Without subtracting the mean, the one mode carries the mean too and its noise is filtered.
  analysis::PodOptions options;
  options.subtractMean = false;
  const auto podNoMean = analysis::computePod(noisy, options);
  const FlowSeries noMean = analysis::reconstruct(noisy, podNoMean, 1);
  const double noMeanFraction = differenceEnergy(noMean, clean) / energy(noMean);
  std::cout << "[ score    ] torus noise energy: data " << 100 * dataFraction
            << " %, mean + 1 mode " << 100 * meanFraction << " %, 1 mode without mean subtraction "
            << 100 * noMeanFraction << " % (thesis: 10.2 %)\n";
  // Sampling: 17 x 3 x 23232 noise values, so the fractions are good to about 0.1 %.
  EXPECT_NEAR(meanFraction, 0.185, 0.005);
  EXPECT_LE(noMeanFraction, 0.102);
  EXPECT_GE(noMeanFraction, 0.097);

  const auto change = analysis::changePerFrame(noisy, withMean);
  ASSERT_EQ(change.size(), 17u);
  double sum = 0.0;
  for (double c : change) sum += c * c;
  EXPECT_NEAR(sum, differenceEnergy(noisy, withMean), 1e-6 * sum);

  // In place: the same study, and the same change(t) as measured between the two copies, over
  // a mask too (half the voxels).
  std::vector<std::uint8_t> half(noisy.geometry.voxelCount(), 0);
  for (std::size_t v = 0; v < half.size(); v += 2) half[v] = 1;
  FlowSeries inPlace = noisy;
  const auto inPlaceChange = analysis::reconstructInPlace(inPlace, pod, 1, &half);
  EXPECT_EQ(differenceEnergy(inPlace, withMean), 0.0);
  const auto maskedChange = analysis::changePerFrame(noisy, withMean, &half);
  ASSERT_EQ(inPlaceChange.size(), maskedChange.size());
  for (std::size_t f = 0; f < maskedChange.size(); ++f)
    EXPECT_NEAR(inPlaceChange[f], maskedChange[f], 1e-9 * maskedChange[f] + 1e-12) << f;
}

TEST(Pod, NoiselessTorusIsExactlyOneModeAboutTheMean) {
  const FlowSeries clean = torusSeries();
  const auto pod = analysis::computePod(clean);
  EXPECT_GT(pod.energyFraction[0], 1.0 - 1e-6);
  EXPECT_EQ(analysis::modesForEnergy(pod, 0.99), 1u);
  const FlowSeries rebuilt = analysis::reconstruct(clean, pod, 1);
  EXPECT_LT(differenceEnergy(rebuilt, clean), 1e-8 * energy(clean));
}

TEST(Pod, GramRouteSingularValuesMatchAThinSvd) {
  VolumeGeometry g;
  g.size = {9, 7, 5};
  FlowSeries s;
  s.allocate(g, 6);
  std::mt19937 rng(4);
  std::normal_distribution<float> n;
  for (auto& frame : s.velocityCmS) {
    for (auto& c : frame) {
      for (float& v : c) v = n(rng);
    }
  }
  const auto pod = analysis::computePod(s);
  Eigen::MatrixXd x(3 * g.voxelCount(), 6);
  for (std::size_t f = 0; f < 6; ++f) {
    for (int c = 0; c < 3; ++c) {
      for (std::size_t v = 0; v < g.voxelCount(); ++v) {
        x(static_cast<Eigen::Index>(c * g.voxelCount() + v), static_cast<Eigen::Index>(f)) =
            s.velocityCmS[f][c][v] - pod.mean[c][v];
      }
    }
  }
  const Eigen::VectorXd sv = Eigen::BDCSVD<Eigen::MatrixXd>(x).singularValues();
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(pod.singularValues[i], sv[i], 1e-6 * sv[0]);
  EXPECT_LT(pod.singularValues[5], 1e-5 * sv[0]);  // the mean removes one dimension
}
