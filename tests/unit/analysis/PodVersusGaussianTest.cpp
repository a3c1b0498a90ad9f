// The thesis' finding (4.3): at the same change(t), POD filtering keeps more of the true vortex
// than Gaussian smoothing, measured on the aortic arch phantom against its noiseless lambda2.

#include <gtest/gtest.h>

#include <iostream>
#include <numbers>

#include "TestSupport.h"
#include "flowlens/analysis/GaussianSmoothing.h"
#include "flowlens/analysis/ProperOrthogonalDecomposition.h"
#include "flowlens/analysis/VortexCriteria.h"
#include "flowlens/core/Error.h"
#include "flowlens/phantom/GroundTruth.h"

using namespace flowlens;
using namespace flowlens::analysis;

namespace {

test::SmallStudySpec archSpec(double snr) {
  test::SmallStudySpec spec;
  spec.size = {48, 60, 14};  // sagittal: P x S x L at 2 mm, arch top and upper legs
  spec.spacingMm = {2.0, 2.0, 2.0};
  spec.frames = 16;
  spec.vencCmS = 200.0;  // no wrapping: this test is about filtering
  spec.peakCmS = 120.0;
  spec.snr = snr;
  spec.seed = 11;
  return spec;
}

FlowSeries trueSeries(const phantom::SimulatedAcquisition& acq) {
  FlowSeries s = phantom::measuredSeries(acq);
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    for (int c = 0; c < 3; ++c)
      s.velocityCmS[f][c].assign(acq.trueVelocityCmS[f][c].begin(),
                                 acq.trueVelocityCmS[f][c].end());
  }
  return s;
}

std::vector<FloatVolume> lambda2PerFrame(const FlowSeries& s,
                                         const std::vector<std::uint8_t>& mask) {
  std::vector<FloatVolume> out;
  for (const auto& frame : s.velocityCmS)
    out.push_back(lambda2Field(velocityGradient(s.geometry, frame, {}, &mask)));
  return out;
}

struct Detection {
  std::size_t truePositives = 0, falsePositives = 0;
};

Detection detect(const std::vector<FloatVolume>& l2, const std::vector<FloatVolume>& truth,
                 const std::vector<std::uint8_t>& mask, double level) {
  Detection d;
  for (std::size_t f = 0; f < l2.size(); ++f) {
    for (std::size_t v = 0; v < mask.size(); ++v) {
      if (!mask[v] || !(l2[f][v] < level)) continue;
      (truth[f][v] < level ? d.truePositives : d.falsePositives)++;
    }
  }
  return d;
}

}  // namespace

TEST(PodVersusGaussian, PodAtMatchedChangeDetectsAtLeastAsManyTrueVortexVoxels) {
  const auto spec = archSpec(15.0);
  const auto acq = test::simulateSmallStudy(spec);
  const FlowSeries measured = phantom::measuredSeries(acq);
  std::vector<std::uint8_t> lumen(acq.tissueClass.size());
  for (std::size_t v = 0; v < lumen.size(); ++v)
    lumen[v] = acq.tissueClass[v] == static_cast<std::uint8_t>(phantom::TissueClass::Blood);

  // The true vortex: the swirl core, where the noiseless lambda2 is below 10 % of its most
  // negative value over the cycle.
  const auto truth = lambda2PerFrame(trueSeries(acq), lumen);
  double strongest = 0.0;
  std::size_t trueVoxels = 0;
  for (const auto& f : truth)
    for (std::size_t v = 0; v < lumen.size(); ++v)
      if (lumen[v]) strongest = std::min(strongest, double(f[v]));
  const double level = 0.1 * strongest;
  for (const auto& f : truth)
    for (std::size_t v = 0; v < lumen.size(); ++v) trueVoxels += lumen[v] && f[v] < level;
  ASSERT_LT(strongest, 0.0);
  ASSERT_GT(trueVoxels, 500u);

  // POD in the lumen, modes by the Gavish-Donoho rule for the known noise level.
  const double sigmaV = std::sqrt(2.0) * spec.vencCmS / (std::numbers::pi * spec.snr);
  PodOptions options;
  options.mask = &lumen;
  const Pod pod = computePod(measured, options);
  const std::size_t modes = std::max<std::size_t>(1, modesForNoise(pod, sigmaV));
  const FlowSeries podFiltered = reconstruct(measured, pod, modes);
  const double change = totalChange(changePerFrame(measured, podFiltered, &lumen));
  const auto gauss = gaussianSmoothMatchedTo(measured, change, &lumen);
  EXPECT_NEAR(gauss.totalChangeCmS, change, 0.005 * change);

  const auto podDetect = detect(lambda2PerFrame(podFiltered, lumen), truth, lumen, level);
  const auto gaussDetect = detect(lambda2PerFrame(gauss.smoothed, lumen), truth, lumen, level);
  const auto rawDetect = detect(lambda2PerFrame(measured, lumen), truth, lumen, level);
  std::cout << "true vortex voxels " << trueVoxels << " (lambda2 < " << level << " 1/s^2); POD "
            << modes << " modes: " << podDetect.truePositives << " true, "
            << podDetect.falsePositives << " false; Gaussian sigma " << gauss.sigmaVoxels
            << " voxels: " << gaussDetect.truePositives << " true, " << gaussDetect.falsePositives
            << " false; unfiltered: " << rawDetect.truePositives << " true, "
            << rawDetect.falsePositives << " false; change " << change << " cm/s\n";
  EXPECT_GE(podDetect.truePositives, gaussDetect.truePositives);
  // And POD is not winning by flagging everything: its false detections stay below the
  // unfiltered data's.
  EXPECT_LT(podDetect.falsePositives, rawDetect.falsePositives);
}

TEST(GaussianSmoothing, ConstantsAreKeptAndTheMatchedSigmaHitsTheTarget) {
  auto spec = archSpec(10.0);
  spec.size = {24, 24, 10};
  spec.frames = 3;
  const FlowSeries s = phantom::measuredSeries(test::simulateSmallStudy(spec));
  FlowSeries constant = s;
  for (auto& frame : constant.velocityCmS)
    for (auto& c : frame) std::fill(c.begin(), c.end(), 12.5f);
  const FlowSeries smoothedConstant = gaussianSmooth(constant, 2.0);
  for (const auto& frame : smoothedConstant.velocityCmS)
    for (const auto& c : frame)
      for (float x : c) ASSERT_NEAR(x, 12.5f, 1e-4f);
  // The change grows with sigma, and the matched sigma lands on the target.
  const double small = totalChange(changePerFrame(s, gaussianSmooth(s, 0.7)));
  const double large = totalChange(changePerFrame(s, gaussianSmooth(s, 1.5)));
  EXPECT_LT(small, large);
  const auto matched = gaussianSmoothMatchedTo(s, 0.5 * (small + large));
  EXPECT_GT(matched.sigmaVoxels, 0.7);
  EXPECT_LT(matched.sigmaVoxels, 1.5);
  EXPECT_NEAR(matched.totalChangeCmS, 0.5 * (small + large), 0.005 * 0.5 * (small + large));
  EXPECT_THROW(gaussianSmoothMatchedTo(s, 1e12), InputError);
}
