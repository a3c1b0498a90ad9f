// Phase unwrapping against phantom ground truth: the goals, the building blocks on
// analytic fields, and no change where nothing is wrapped.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "UnwrapTestSupport.h"
#include "flowlens/core/Error.h"

using namespace flowlens;
using preprocess::UnwrapMethod;

namespace {

test::UnwrapScore unwrapAndScore(const test::SmallStudySpec& spec, UnwrapMethod method) {
  const auto acq = test::simulateSmallStudy(spec);
  FlowSeries s = test::toFlowSeries(acq);
  preprocess::UnwrapOptions options;
  options.method = method;
  const auto result = preprocess::unwrapPhase(s, options);
  const auto score = test::scoreUnwrap(acq, result);
  std::cout << "[ score    ] " << spec.shape << " v_peak/VENC " << spec.peakCmS / spec.vencCmS
            << " SNR " << spec.snr << " " << preprocess::methodName(method) << ": "
            << score.wrappedInLumen << " wrapped in lumen, " << 100.0 * score.correctedFraction()
            << " % corrected, " << score.madeWrong << " made wrong\n";
  return score;
}

struct GoalCase {
  const char* shape;
  double ratio;
  double snr;
  std::size_t maxMadeWrong;  // 0 where the goal is met (SNR >= 10)
  bool tilted = false;       // the grid tilted by 10, 15, -5 degrees about L, P, S
};

class UnwrapGoal : public ::testing::TestWithParam<GoalCase> {};

}  // namespace

// The goal (issues 3 and 11): at v_peak/VENC 1.5-2 and SNR 10-30, at least 99.9 % of the
// wrapped voxels in the vessel corrected and none made wrong anywhere, for smooth (aorta,
// aneurysm), plug and jet profiles, Womersley flow (reversing at the wall) and a stenosis (the
// jet at its throat) (plug profiles made 45-56 static-tissue components next to the
// wall wrong until the temporal pass's revert asked for two supporting neighbours). At SNR 5
// every wrapped voxel is still corrected but about 165 components of noisy tissue change
// (0.007 %; 17 before auto gained its temporal pass): bound 200.
TEST_P(UnwrapGoal, AutoCorrectsWrappedVesselVoxelsAndBreaksNothing) {
  const auto c = GetParam();
  auto spec = test::unwrapSpec(c.shape, c.ratio, c.snr);
  if (c.tilted) spec.tiltDeg = {10.0, 15.0, -5.0};
  const auto score = unwrapAndScore(spec, UnwrapMethod::Auto);
  ASSERT_GT(score.wrappedInLumen, 20u);  // the stenosis wraps only at its throat: 25 to 85
  EXPECT_GE(score.correctedFraction(), 0.999);
  EXPECT_LE(score.madeWrong, c.maxMadeWrong);
}

INSTANTIATE_TEST_SUITE_P(
    Phantoms, UnwrapGoal,
    ::testing::Values(GoalCase{"aorta", 1.2, 10, 0}, GoalCase{"aorta", 1.5, 10, 0},
                      GoalCase{"aorta", 1.5, 30, 0}, GoalCase{"aorta", 2.0, 10, 0},
                      GoalCase{"aorta", 2.0, 30, 0}, GoalCase{"aorta", 1.2, 5, 200},
                      GoalCase{"aorta", 2.0, 5, 200}, GoalCase{"aneurysm", 1.2, 10, 0},
                      GoalCase{"aneurysm", 1.5, 10, 0}, GoalCase{"aneurysm", 1.5, 30, 0},
                      GoalCase{"aneurysm", 2.0, 10, 0}, GoalCase{"aneurysm", 2.0, 30, 0},
                      GoalCase{"aneurysm", 1.2, 5, 200}, GoalCase{"aneurysm", 2.0, 5, 200},
                      GoalCase{"aorta-plug", 1.5, 10, 0}, GoalCase{"aorta-plug", 1.5, 30, 0},
                      GoalCase{"aorta-plug", 2.0, 10, 0}, GoalCase{"aorta-plug", 2.0, 30, 0},
                      GoalCase{"aorta-plug", 1.9, 20, 0, true},
                      GoalCase{"aorta-plug", 1.5, 10, 0, true}, GoalCase{"aorta", 2.0, 10, 0, true},
                      GoalCase{"aorta-jet", 2.0, 10, 0, true},
                      GoalCase{"tube-womersley", 2.0, 10, 0, true},
                      GoalCase{"stenosis", 2.0, 10, 0, true}, GoalCase{"aorta-jet", 1.5, 10, 0},
                      GoalCase{"aorta-jet", 1.5, 30, 0}, GoalCase{"aorta-jet", 2.0, 10, 0},
                      GoalCase{"aorta-jet", 2.0, 30, 0}, GoalCase{"tube-womersley", 1.5, 10, 0},
                      GoalCase{"tube-womersley", 2.0, 10, 0},
                      GoalCase{"tube-womersley", 2.0, 30, 0}, GoalCase{"stenosis", 1.5, 10, 0},
                      GoalCase{"stenosis", 2.0, 10, 0}, GoalCase{"stenosis", 2.0, 30, 0}),
    [](const auto& testInfo) {
      std::string shape = testInfo.param.shape;
      std::replace(shape.begin(), shape.end(), '-', '_');  // test names allow no '-'
      return shape + "_" + std::to_string(static_cast<int>(testInfo.param.ratio * 10)) + "_snr" +
             std::to_string(static_cast<int>(testInfo.param.snr)) +
             (testInfo.param.tilted ? "_tilted" : "");
    });

TEST(Unwrap, NothingChangesWithoutAliasing) {
  for (double snr : {10.0, 30.0}) {
    for (const char* shape : {"aorta", "aneurysm"}) {
      const auto acq = test::simulateSmallStudy(test::unwrapSpec(shape, 0.8, snr));
      const FlowSeries before = test::toFlowSeries(acq);
      FlowSeries s = before;
      const auto result = preprocess::unwrapPhase(s, {});
      for (std::size_t f = 0; f < s.frameCount(); ++f) {
        EXPECT_EQ(result.changedPerFrame[f], 0u) << shape << " SNR " << snr << " frame " << f;
        for (int c = 0; c < 3; ++c) EXPECT_TRUE(s.velocityCmS[f][c] == before.velocityCmS[f][c]);
      }
    }
  }
}

TEST(Unwrap, ObliqueEncodingAxesAreUnwrappedAlongTheirOwnDirections) {
  auto spec = test::unwrapSpec("aorta", 1.5, 30);
  spec.style = dicom::VendorStyle::Enhanced;  // encoding along the tilted image axes
  spec.tiltDeg = {12, -8, 20};
  const auto score = unwrapAndScore(spec, UnwrapMethod::Auto);
  EXPECT_GE(score.correctedFraction(), 0.999);
  EXPECT_EQ(score.madeWrong, 0u);
}

TEST(Unwrap, CorrectedVelocityMatchesTheTruthInTheVessel) {
  const auto spec = test::unwrapSpec("aorta", 1.5, 30);
  const auto acq = test::simulateSmallStudy(spec);
  FlowSeries s = test::toFlowSeries(acq);
  preprocess::unwrapPhase(s, {});
  // After unwrapping only noise remains: sigma_v = sqrt(2) VENC / (pi SNR) = 2.25 cm/s; no
  // voxel component may be off by anything near 2 VENC = 300 cm/s.
  double worst = 0.0;
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    for (std::size_t v = 0; v < acq.geometry.voxelCount(); ++v) {
      if (acq.tissueClass[v] != static_cast<std::uint8_t>(phantom::TissueClass::Blood)) continue;
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst,
                         std::abs(double(s.velocityCmS[f][c][v]) - acq.trueVelocityCmS[f][c][v]));
      }
    }
  }
  EXPECT_LT(worst, 8 * 2.25);
}

TEST(LaplacianUnwrap, RecoversASmoothAnalyticPhaseExactly) {
  // A smooth 4D phase reaching 2.6 pi (well below pi between neighbours in space and time, as
  // the method needs), wrapped: n must equal the true count everywhere (up to one constant, which
  // the zero mode leaves free; here it comes out 0, the mean count being below one half). Frame
  // counts that are not multiples of 3, and 3 and 2: the method keeps sin and cos of three
  // frames at a time.
  for (const std::size_t frames : {24u, 8u, 7u, 3u, 2u}) {
    VolumeGeometry g;
    g.size = {24, 20, 12};
    const std::size_t voxels = g.voxelCount();
    FloatVolume p(voxels * frames);
    std::vector<int> truth(p.size());
    for (std::size_t t = 0; t < frames; ++t) {
      for (int z = 0; z < g.size[2]; ++z) {
        for (int y = 0; y < g.size[1]; ++y) {
          for (int x = 0; x < g.size[0]; ++x) {
            const double cycle =
                2 * std::numbers::pi * static_cast<double>(t) / static_cast<double>(frames);
            const double phase =
                2.6 * (0.75 + 0.25 * std::sin(cycle)) *
                std::exp(-((x - 12.0) * (x - 12.0) + (y - 10.0) * (y - 10.0)) / 60.0) *
                std::cos(0.1 * z);  // in units of pi
            const double wrapped = phase - 2.0 * std::floor((phase + 1.0) / 2.0);
            const std::size_t i = t * voxels + g.linearIndex(x, y, z);
            p[i] = static_cast<float>(wrapped);
            truth[i] = static_cast<int>(std::lround((phase - wrapped) / 2.0));
          }
        }
      }
    }
    std::vector<std::int8_t> n(p.size(), 0);
    preprocess::detail::laplacianUnwrap({&g, frames, &p, &n}, 2.0);
    std::size_t wrong = 0, wrapped = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      wrong += n[i] != truth[i];
      wrapped += truth[i] != 0;
    }
    EXPECT_GT(wrapped, 1000u) << frames << " frames";
    EXPECT_EQ(wrong, 0u) << frames << " frames";
  }
}

TEST(TemporalUnwrap, UndoesASystolicWrapInOneVoxel) {
  VolumeGeometry g;
  g.size = {1, 1, 1};
  const std::vector<double> truth = {0.1, 0.4, 0.9, 1.3, 1.6, 1.2, 0.7, 0.3};  // in VENC
  FloatVolume p;
  for (double v : truth) p.push_back(static_cast<float>(v - 2.0 * std::floor((v + 1.0) / 2.0)));
  std::vector<std::int8_t> n(p.size(), 0);
  preprocess::detail::temporalUnwrap({&g, truth.size(), &p, &n}, 1.5, nullptr);
  for (std::size_t t = 0; t < truth.size(); ++t)
    EXPECT_NEAR(p[t] + 2.0 * n[t], truth[t], 1e-6) << t;
}

TEST(Unwrap, RejectsBadOptionsAndNames) {
  FlowSeries s;
  VolumeGeometry g;
  g.size = {2, 2, 2};
  s.allocate(g, 2);
  preprocess::UnwrapOptions o;
  o.temporalJumpVenc = 2.5;
  EXPECT_THROW(preprocess::unwrapPhase(s, o), InputError);
  EXPECT_THROW(preprocess::parseUnwrapMethod("magic"), InputError);
  EXPECT_EQ(preprocess::parseUnwrapMethod("laplacian4d"), UnwrapMethod::Laplacian4D);
}
