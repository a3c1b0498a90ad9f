// Eddy-current correction against the phantom's true background.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "UnwrapTestSupport.h"
#include "flowlens/core/Error.h"
#include "flowlens/preprocess/CorrectionPipeline.h"

using namespace flowlens;

namespace {

// RMS and largest |value| over the lumen (all voxels of the vessels) of true minus estimated
// background, cm/s, taking every component. A fold-over band's own voxels are left out: their
// measured velocity is the phase of two signals, useless whatever the background.
struct OffsetError {
  double rms = 0.0, max = 0.0;
};
OffsetError lumenBackgroundError(const phantom::SimulatedAcquisition& acq,
                                 const preprocess::EddyFit& fit) {
  const auto& g = acq.geometry;
  double sum = 0.0, largest = 0.0;
  std::size_t n = 0;
  for (int k = 0; k < g.size[2]; ++k) {
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t v = g.linearIndex(i, j, k);
        if (acq.tissueClass[v] != static_cast<std::uint8_t>(phantom::TissueClass::Blood) ||
            acq.foldedOver[v])
          continue;
        const Eigen::Vector3d estimated = fit.backgroundAt(g.lpsFromIjk(Eigen::Vector3d(i, j, k)));
        for (int c = 0; c < 3; ++c) {
          const double d = acq.backgroundVelocityCmS[c][v] - estimated[c];
          sum += d * d;
          largest = std::max(largest, std::abs(d));
          ++n;
        }
      }
    }
  }
  return {std::sqrt(sum / static_cast<double>(n)), largest};
}

double lumenBackgroundRms(const phantom::SimulatedAcquisition& acq,
                          const preprocess::EddyFit& fit) {
  return lumenBackgroundError(acq, fit).rms;
}

// A clinical field of view (326 x 245 x 57 mm, 20 frames) at coarse voxels: the fit's noise
// depends on how much static tissue surrounds the vessel, which a small test grid lacks
// (on 52 x 72 x 14 voxels of 2 mm an order-3 fit leaves 0.29 cm/s; here 0.03).
test::SmallStudySpec eddySpec(int order, double amplitude, int foldOverRows = 0,
                              const std::string& shape = "aorta") {
  auto spec = test::unwrapSpec(shape, 100.0 / 150.0, 15.0);  // VENC 150, peak 100: no wrap
  spec.size = {96, 72, 26};
  spec.spacingMm = {3.4, 3.4, 2.2};
  spec.frames = 20;
  spec.eddyOrder = order;
  spec.eddyAmplitudeCmS = amplitude;
  spec.foldOverRows = foldOverRows;
  return spec;
}

struct EddyCase {
  int order;
  double amplitude;
  int foldOverRows = 0;
  const char* shape = "aorta";  // aorta-vein: a steady vein the temporal test takes for tissue
};

class EddyGoal : public ::testing::TestWithParam<EddyCase> {};

}  // namespace

// The goal (issues 4 and 11): background error in the vessel RMS <= 0.05 cm/s at VENC 150,
// SNR 15, for orders 1 to 3 and 0.5 to 5 cm/s, and with a fold-over band (12 of 72 rows of
// tissue from beyond the field of view, with that place's background) largest error <= 0.15 cm/s
// and the band left out of the fit; with a steady vein (20 cm/s, constant over the cycle, which
// the temporal test takes for static tissue), alone and with the band, the same. Without a band
// no edge band is found. Clinical acceptability: 0.6 cm/s (Gatehouse 2005).
TEST_P(EddyGoal, BackgroundInTheVesselIsRecovered) {
  const auto c = GetParam();
  const auto acq =
      test::simulateSmallStudy(eddySpec(c.order, c.amplitude, c.foldOverRows, c.shape));
  FlowSeries s = test::toFlowSeries(acq);
  preprocess::EddyOptions options;
  options.order = c.order;
  const auto fit = preprocess::fitEddyCurrents(s, options);
  const auto error = lumenBackgroundError(acq, fit);
  std::cout << "[ score    ] order " << c.order << ", amplitude " << c.amplitude
            << " cm/s, fold-over rows " << c.foldOverRows << ", " << c.shape << ": lumen RMS "
            << error.rms << " max " << error.max << " cm/s, static " << 100 * fit.staticFraction
            << " % of the FOV\n";
  EXPECT_LE(error.rms, 0.05);
  if (c.foldOverRows == 0) {
    EXPECT_TRUE(fit.edgeBands.empty());
  }
  if (c.foldOverRows > 0) {
    EXPECT_LE(error.max, 0.15);
    // The band is what the robust fit leaves out.
    std::size_t band = 0;
    for (std::size_t v = 0; v < acq.foldedOver.size(); ++v) band += acq.foldedOver[v];
    EXPECT_GE(fit.rejectedVoxels, band * 9 / 10);
    std::size_t bandUsed = 0;
    for (std::size_t v = 0; v < acq.foldedOver.size(); ++v)
      bandUsed += fit.staticMask[v] && acq.foldedOver[v];
    EXPECT_LT(bandUsed, band / 20);
  }
  // The static mask holds (almost) no blood.
  std::size_t bloodInMask = 0;
  for (std::size_t v = 0; v < fit.staticMask.size(); ++v) {
    bloodInMask += fit.staticMask[v] &&
                   acq.tissueClass[v] == static_cast<std::uint8_t>(phantom::TissueClass::Blood);
  }
  EXPECT_LT(bloodInMask, fit.staticVoxels / 100);
}

INSTANTIATE_TEST_SUITE_P(OrdersAndAmplitudes, EddyGoal,
                         ::testing::Values(EddyCase{1, 0.5}, EddyCase{1, 5.0}, EddyCase{2, 0.5},
                                           EddyCase{2, 5.0}, EddyCase{3, 0.5}, EddyCase{3, 5.0},
                                           EddyCase{2, 3.6, 12}, EddyCase{1, 3.6, 12},
                                           EddyCase{3, 3.6, 12}, EddyCase{2, 3.6, 0, "aorta-vein"},
                                           EddyCase{2, 3.6, 12, "aorta-vein"}),
                         [](const auto& testInfo) {
                           return "order" + std::to_string(testInfo.param.order) + "_" +
                                  std::to_string(static_cast<int>(testInfo.param.amplitude * 10)) +
                                  "tenths" +
                                  (testInfo.param.foldOverRows
                                       ? "_foldover" + std::to_string(testInfo.param.foldOverRows)
                                       : "") +
                                  (std::string(testInfo.param.shape) == "aorta" ? "" : "_vein");
                         });

TEST(EddyCurrents, NoiselessBackgroundIsRecoveredExactlyAndSubtracted) {
  auto spec = eddySpec(2, 3.0);
  spec.snr = 0.0;
  const auto acq = test::simulateSmallStudy(spec);
  FlowSeries s = test::toFlowSeries(acq);
  preprocess::EddyOptions options;
  options.order = 2;
  options.mask.stdFraction = 0.01;  // noiseless static tissue has zero temporal deviation
  const auto fit = preprocess::fitEddyCurrents(s, options);
  EXPECT_LT(lumenBackgroundRms(acq, fit), 1e-4);
  EXPECT_LT(fit.residualRmsCmS[0], 1e-4);
  // Without noise the robust fit must not see bands or outliers in an exact polynomial.
  EXPECT_TRUE(fit.edgeBands.empty());
  EXPECT_LT(fit.rejectedVoxels, fit.staticVoxels / 100);
  preprocess::subtractEddyCurrents(s, fit);
  for (std::size_t v = 0; v < acq.geometry.voxelCount(); ++v) {
    if (acq.tissueClass[v] == static_cast<std::uint8_t>(phantom::TissueClass::Air))
      continue;  // no signal
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(s.velocityCmS[3][c][v], acq.trueVelocityCmS[3][c][v], 1e-3);
  }
}

// A background of higher order than the fit: the robust fit's cut-off must widen with the misfit
// rather than reject most of the mask, so it stays as close as plain least squares.
TEST(EddyCurrents, RobustFitOfTooLowAnOrderStaysNearThePlainFit) {
  const auto acq = test::simulateSmallStudy(eddySpec(3, 12.0));
  FlowSeries s = test::toFlowSeries(acq);
  preprocess::EddyOptions options;
  options.order = 2;
  const auto robust = preprocess::fitEddyCurrents(s, options);
  options.robust = false;
  const auto plain = preprocess::fitEddyCurrents(s, options);
  const auto robustError = lumenBackgroundError(acq, robust);
  const auto plainError = lumenBackgroundError(acq, plain);
  std::cout << "[ score    ] order-3 background fitted at order 2: robust RMS " << robustError.rms
            << " max " << robustError.max << ", plain RMS " << plainError.rms << " max "
            << plainError.max << " cm/s; rejected " << robust.rejectedVoxels << " of "
            << plain.staticVoxels << "\n";
  EXPECT_LE(robustError.rms, 1.25 * plainError.rms + 0.01);
  EXPECT_LT(robust.rejectedVoxels, plain.staticVoxels / 4);
}

TEST(EddyCurrents, RefusesAFitTheStaticTissueCannotSupport) {
  const auto acq = test::simulateSmallStudy(eddySpec(3, 2.0));
  FlowSeries s = test::toFlowSeries(acq);
  preprocess::EddyOptions options;
  options.order = 3;
  options.mask.magnitudeFraction = 0.9;  // only the brightest voxels: almost no static tissue
  try {
    preprocess::fitEddyCurrents(s, options);
    FAIL() << "fit accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("refused"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("% of the field of view"), std::string::npos) << e.what();
  }
  options.order = 4;
  EXPECT_THROW(preprocess::fitEddyCurrents(s, options), InputError);
}

// The pipeline unwraps first, then fits: a study with both wrap and eddy currents meets both
// goals at once.
TEST(CorrectionPipeline, HandlesAStudyWithBothWrapAndEddyCurrents) {
  auto spec = test::unwrapSpec("aorta", 1.5, 15.0);
  spec.eddyOrder = 2;
  spec.eddyAmplitudeCmS = 4.0;
  const auto acq = test::simulateSmallStudy(spec);
  FlowSeries s = test::toFlowSeries(acq);
  const auto report = test::correctWithDefaults(s, 2);
  ASSERT_TRUE(report.eddy.has_value());
  const auto score = test::scoreUnwrap(acq, report.unwrap);
  EXPECT_GE(score.correctedFraction(), 0.999);
  EXPECT_EQ(score.madeWrong, 0u);
  EXPECT_LE(lumenBackgroundRms(acq, *report.eddy), 0.2);
  // And the corrected velocity in the vessel is the truth plus noise only.
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    for (std::size_t v = 0; v < acq.geometry.voxelCount(); ++v) {
      if (acq.tissueClass[v] != static_cast<std::uint8_t>(phantom::TissueClass::Blood)) continue;
      for (int c = 0; c < 3; ++c) {
        const double d = s.velocityCmS[f][c][v] - acq.trueVelocityCmS[f][c][v];
        sum += d * d;
        ++n;
      }
    }
  }
  const double sigma = std::sqrt(2.0) * spec.vencCmS / (3.14159265358979 * spec.snr);
  EXPECT_LT(std::sqrt(sum / static_cast<double>(n)), 1.2 * sigma);
}

namespace {

// A study written here, not by the phantom: uniform static tissue everywhere, an order-2
// background, Gaussian noise of 1 cm/s per frame, and optionally a band of `bandLayers` layers
// at one face whose offset follows another smooth field (as tissue folded in from beyond the
// field of view would).
struct BandCase {
  int axis;
  bool highEnd;
  int bandLayers;
};

Eigen::Vector3d smoothBackground(const Eigen::Vector3d& x) {
  return {0.8 + 0.5 * x[0] - 0.4 * x[1] * x[2], -0.6 + 0.7 * x[1] * x[1] + 0.3 * x[0],
          0.4 - 0.5 * x[2] + 0.6 * x[0] * x[1]};
}

FlowSeries bandStudy(const BandCase& c, std::uint64_t seed) {
  FlowSeries s;
  VolumeGeometry g;
  g.size = {40, 36, 30};
  g.spacingMm = {3.0, 3.0, 3.0};
  const std::size_t frames = 16;
  s.allocate(g, frames);
  for (std::size_t f = 0; f < frames; ++f) s.triggerTimesMs[f] = 50.0 * static_cast<double>(f);
  for (int e = 0; e < 3; ++e) {
    s.encoding[e].directionLps = Eigen::Vector3d::Unit(e);
    s.encoding[e].vencCmS = 100.0;
  }
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t v = g.linearIndex(i, j, k);
        const std::array<int, 3> ijk = {i, j, k};
        const int at = ijk[c.axis];
        const bool band = c.highEnd ? at >= g.size[c.axis] - c.bandLayers : at < c.bandLayers;
        const Eigen::Vector3d x(2.0 * i / (g.size[0] - 1) - 1, 2.0 * j / (g.size[1] - 1) - 1,
                                2.0 * k / (g.size[2] - 1) - 1);
        // The folded tissue's background: the same field one field of view further on.
        Eigen::Vector3d shifted = x;
        shifted[c.axis] += c.highEnd ? -2.0 : 2.0;
        const Eigen::Vector3d offset = band ? smoothBackground(shifted) : smoothBackground(x);
        for (std::size_t f = 0; f < frames; ++f) {
          s.magnitude[f][v] = 100.0f;
          for (int e = 0; e < 3; ++e)
            s.velocityCmS[f][e][v] = static_cast<float>(offset[e] + noise(rng));
        }
      }
  return s;
}

class EdgeBandGoal : public ::testing::TestWithParam<BandCase> {};

}  // namespace

// A band at any face is found by its step, its width is right, and the background outside it
// is what the fit recovers; without a band, none is found (seeds 1 to 3).
TEST_P(EdgeBandGoal, BandAtAnyFaceIsFoundAndLeftOut) {
  const BandCase c = GetParam();
  for (std::uint64_t seed = 1; seed <= (c.bandLayers ? 1u : 3u); ++seed) {
    FlowSeries s = bandStudy(c, seed);
    preprocess::EddyOptions options;
    options.order = 2;
    const auto fit = preprocess::fitEddyCurrents(s, options);
    const auto& g = s.geometry;
    if (c.bandLayers == 0) {
      EXPECT_TRUE(fit.edgeBands.empty())
          << "seed " << seed << ": a band at face " << fit.edgeBands[0].axis << " of "
          << fit.edgeBands[0].layers << " layers";
    } else {
      ASSERT_EQ(fit.edgeBands.size(), 1u);
      EXPECT_EQ(fit.edgeBands[0].axis, c.axis);
      EXPECT_EQ(fit.edgeBands[0].highEnd, c.highEnd);
      EXPECT_EQ(fit.edgeBands[0].layers, c.bandLayers);
    }
    double largest = 0.0;
    for (int k = 0; k < g.size[2]; ++k)
      for (int j = 0; j < g.size[1]; ++j)
        for (int i = 0; i < g.size[0]; ++i) {
          const Eigen::Vector3d x(2.0 * i / (g.size[0] - 1) - 1, 2.0 * j / (g.size[1] - 1) - 1,
                                  2.0 * k / (g.size[2] - 1) - 1);
          const Eigen::Vector3d error =
              fit.backgroundAt(g.lpsFromIjk(Eigen::Vector3d(i, j, k))) - smoothBackground(x);
          largest = std::max(largest, error.cwiseAbs().maxCoeff());
        }
    EXPECT_LT(largest, 0.15) << "seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Faces, EdgeBandGoal,
                         ::testing::Values(BandCase{0, true, 7}, BandCase{2, false, 5},
                                           BandCase{1, true, 10}, BandCase{0, false, 0}),
                         [](const auto& testInfo) {
                           return testInfo.param.bandLayers == 0
                                      ? std::string("none")
                                      : std::string(1, "ijk"[testInfo.param.axis]) +
                                            (testInfo.param.highEnd ? "_high_" : "_low_") +
                                            std::to_string(testInfo.param.bandLayers);
                         });
