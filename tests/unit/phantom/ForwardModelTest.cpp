// The MR forward model against its definition: encoding, wrapping, noise level, background.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "TestSupport.h"
#include "flowlens/core/Error.h"
#include "flowlens/phantom/GroundTruth.h"
#include "flowlens/phantom/Phantoms.h"

using namespace flowlens;
using flowlens::test::SmallStudySpec;

namespace {

constexpr auto kBlood = static_cast<std::uint8_t>(phantom::TissueClass::Blood);

double wrapToVenc(double v, double venc) {
  return v - 2.0 * venc * std::floor((v + venc) / (2.0 * venc));
}

}  // namespace

TEST(ForwardModel, NoiselessEncodingIsTheProjectedVelocityWrappedIntoVenc) {
  SmallStudySpec spec;
  spec.peakCmS = 1.6 * spec.vencCmS;  // strong aliasing
  spec.tiltDeg = {10, -20, 30};
  spec.style = dicom::VendorStyle::Enhanced;  // oblique encoding axes
  const auto acq = test::simulateSmallStudy(spec);
  std::size_t wrapped = 0, blood = 0;
  for (std::size_t f = 0; f < acq.triggerTimesMs.size(); ++f) {
    for (std::size_t v = 0; v < acq.geometry.voxelCount(); ++v) {
      const Eigen::Vector3d truth(acq.trueVelocityCmS[f][0][v], acq.trueVelocityCmS[f][1][v],
                                  acq.trueVelocityCmS[f][2][v]);
      blood += acq.tissueClass[v] == kBlood;
      for (int e = 0; e < 3; ++e) {
        const double projected = acq.encoding[e].directionLps.dot(truth);
        const double expected = acq.tissueClass[v] == 0 ? 0.0 : wrapToVenc(projected, spec.vencCmS);
        // At exactly +-VENC either side of the wrap is right: compare modulo 2 VENC.
        const double d = acq.encodedVelocityCmS[f][e][v] - expected;
        const double residual =
            std::min({std::abs(d), std::abs(d - 2 * spec.vencCmS), std::abs(d + 2 * spec.vencCmS)});
        ASSERT_LT(residual, 1e-3) << "frame " << f << " voxel " << v;
        wrapped += std::abs(projected) >= spec.vencCmS;
      }
    }
  }
  EXPECT_GT(blood, 100u);
  EXPECT_GT(wrapped, 10u);
}

TEST(ForwardModel, PhaseNoiseMatchesSqrt2VencOverPiSnr) {
  // Two noise realisations of the same study: their difference has variance 2 sigma_v^2.
  SmallStudySpec spec;
  spec.size = {48, 40, 10};
  spec.frames = 6;
  spec.snr = 20.0;
  spec.peakCmS = 60.0;  // far from VENC: no wrapping in the noise tails
  auto a = test::simulateSmallStudy(spec);
  spec.seed = 99;
  auto b = test::simulateSmallStudy(spec);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < a.triggerTimesMs.size(); ++f) {
    for (std::size_t v = 0; v < a.geometry.voxelCount(); ++v) {
      if (a.tissueClass[v] != kBlood) continue;
      for (int e = 0; e < 3; ++e) {
        const double d = a.encodedVelocityCmS[f][e][v] - b.encodedVelocityCmS[f][e][v];
        sum += d * d;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 5000u);
  const double measured = std::sqrt(sum / static_cast<double>(n) / 2.0);
  const double expected = std::sqrt(2.0) * spec.vencCmS / (std::numbers::pi * spec.snr);
  // Sampling error of a standard deviation from n samples is about 1/sqrt(2n) < 1 %; the
  // arg() nonlinearity adds well under 1 % at SNR 20. 4 % leaves room for both.
  EXPECT_NEAR(measured / expected, 1.0, 0.04) << "n = " << n;
}

TEST(ForwardModel, AirMagnitudeIsRician) {
  SmallStudySpec spec;
  spec.snr = 10.0;
  const auto acq = test::simulateSmallStudy(spec);
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& frame : acq.magnitude) {
    for (std::size_t v = 0; v < frame.size(); ++v) {
      if (acq.tissueClass[v] == 0) {
        sum += frame[v];
        ++n;
      }
    }
  }
  ASSERT_GT(n, 1000u);
  // |n| for complex Gaussian noise with per-channel sigma has mean sigma sqrt(pi/2).
  const double sigma = 1.0 / spec.snr;
  EXPECT_NEAR(sum / static_cast<double>(n), sigma * std::sqrt(std::numbers::pi / 2.0),
              0.05 * sigma);
}

TEST(ForwardModel, EddyBackgroundAddsToStaticTissueAtTheRequestedAmplitude) {
  SmallStudySpec spec;
  spec.eddyOrder = 2;
  spec.eddyAmplitudeCmS = 3.0;
  const auto acq = test::simulateSmallStudy(spec);
  double peak = 0.0;
  std::size_t checked = 0;
  for (std::size_t v = 0; v < acq.geometry.voxelCount(); ++v) {
    for (int c = 0; c < 3; ++c)
      peak = std::max(peak, std::abs(double(acq.backgroundVelocityCmS[c][v])));
    if (acq.tissueClass[v] != static_cast<std::uint8_t>(phantom::TissueClass::StaticTissue))
      continue;
    ++checked;
    for (int e = 0; e < 3; ++e) {
      // Siemens style: encoding axes are L, P, S, so each component sees its own background.
      EXPECT_NEAR(acq.encodedVelocityCmS[0][e][v], acq.backgroundVelocityCmS[e][v], 1e-4);
    }
  }
  EXPECT_GT(checked, 100u);
  // The scale is set on a 9^3 lattice over the box; between lattice points a quadratic can
  // rise a little higher.
  EXPECT_LE(peak, 3.0 * 1.15);
  EXPECT_GT(peak, 3.0 * 0.5);
}

TEST(ForwardModel, RejectsBadParameters) {
  phantom::AcquisitionParams params;
  params.geometry.size = {4, 4, 4};
  params.frames = 0;
  phantom::TorusPhantom torus;
  EXPECT_THROW(phantom::simulateAcquisition(torus, params), InputError);
  params.frames = 2;
  params.encoding[1].vencCmS = -5.0;
  EXPECT_THROW(phantom::simulateAcquisition(torus, params), InputError);
}

TEST(GroundTruth, ScoringRewardsTheTrueCountsOnly) {
  SmallStudySpec spec;
  spec.peakCmS = 1.6 * spec.vencCmS;
  spec.snr = 20.0;
  const auto acq = test::simulateSmallStudy(spec);
  const auto truth = phantom::trueWrapCounts(acq);
  const auto perfect = phantom::scoreUnwrap(acq, truth);
  EXPECT_GT(perfect.wrappedInLumen, 10u);
  EXPECT_EQ(perfect.correctedInLumen, perfect.wrappedInLumen);
  EXPECT_EQ(perfect.madeWrong, 0u);
  auto nothing = truth;
  for (auto& f : nothing)
    for (auto& c : f) std::fill(c.begin(), c.end(), std::int8_t{0});
  EXPECT_EQ(phantom::scoreUnwrap(acq, nothing).correctedInLumen, 0u);
  auto everything = truth;
  for (auto& f : everything)
    for (auto& c : f)
      for (auto& n : c) n = static_cast<std::int8_t>(n + 1);
  EXPECT_GT(phantom::scoreUnwrap(acq, everything).madeWrong, 1000u);
  // The measured series holds the encoded measurement converted to LPS.
  const FlowSeries s = phantom::measuredSeries(acq);
  EXPECT_NEAR(s.velocityCmS[2][0][100], acq.encodedVelocityCmS[2][0][100], 1e-6);  // Siemens axes
}
