// Issue 11's goal for the whole correction (auto unwrap, then the robust eddy-current fit) on one
// study with aliasing, an order-2 background and a fold-over band at once: every lumen voxel
// component of every frame gets its true wrap count, and the background in the lumen is
// recovered to a largest error under 0.15 cm/s.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "UnwrapTestSupport.h"
#include "flowlens/phantom/GroundTruth.h"
#include "flowlens/preprocess/CorrectionPipeline.h"

using namespace flowlens;

namespace {

struct CorrectionCase {
  const char* shape;
  double ratio;  // v_peak / VENC
  double snr;
};

class CorrectionGoal : public ::testing::TestWithParam<CorrectionCase> {};

}  // namespace

// A clinical field of view at coarse voxels (as EddyGoal), 12 of 72 rows folded over, order-2
// background of 3.6 cm/s. In the band the measured phase mixes two signals and has no true wrap
// count: its voxels are left out of both scores.
TEST_P(CorrectionGoal, WrapCountsAndBackgroundAreRightWithAFoldOverBand) {
  const auto c = GetParam();
  auto spec = test::unwrapSpec(c.shape, c.ratio, c.snr);
  spec.size = {96, 72, 26};
  spec.spacingMm = {3.4, 3.4, 2.2};
  spec.frames = 20;
  spec.eddyOrder = 2;
  spec.eddyAmplitudeCmS = 3.6;
  spec.foldOverRows = 12;
  const auto acq = test::simulateSmallStudy(spec);
  FlowSeries s = test::toFlowSeries(acq);
  const auto report = test::correctWithDefaults(s, 2);
  ASSERT_TRUE(report.eddy.has_value());

  const auto truth = phantom::trueWrapCounts(acq);
  const auto& g = acq.geometry;
  std::size_t components = 0, wrong = 0, wrapped = 0;
  double largestOffset = 0.0;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t v = g.linearIndex(i, j, k);
        if (acq.tissueClass[v] != static_cast<std::uint8_t>(phantom::TissueClass::Blood) ||
            acq.foldedOver[v])
          continue;
        const Eigen::Vector3d fitted =
            report.eddy->backgroundAt(g.lpsFromIjk(Eigen::Vector3d(i, j, k)));
        for (int e = 0; e < 3; ++e)
          largestOffset =
              std::max(largestOffset, std::abs(fitted[e] - acq.backgroundVelocityCmS[e][v]));
        for (std::size_t f = 0; f < truth.size(); ++f)
          for (int e = 0; e < 3; ++e) {
            ++components;
            wrapped += truth[f][e][v] != 0;
            wrong += report.unwrap.wrapCount[f][e][v] != truth[f][e][v];
          }
      }
  std::cout << "[ score    ] " << c.shape << " v_peak/VENC " << c.ratio << " SNR " << c.snr << ": "
            << wrapped << " of " << components << " lumen components wrapped, " << wrong
            << " wrong; background max error " << largestOffset << " cm/s\n";
  EXPECT_GT(wrapped, 100u);
  EXPECT_EQ(wrong, 0u);
  EXPECT_LT(largestOffset, 0.15);
}

INSTANTIATE_TEST_SUITE_P(Profiles, CorrectionGoal,
                         ::testing::Values(CorrectionCase{"aorta", 1.5, 10},
                                           CorrectionCase{"aorta-plug", 2.0, 10},
                                           CorrectionCase{"aorta-jet", 2.0, 30},
                                           CorrectionCase{"tube-womersley", 2.0, 10}),
                         [](const auto& testInfo) {
                           std::string shape = testInfo.param.shape;
                           std::replace(shape.begin(), shape.end(), '-', '_');
                           return shape + "_" +
                                  std::to_string(static_cast<int>(testInfo.param.ratio * 10)) +
                                  "_snr" + std::to_string(static_cast<int>(testInfo.param.snr));
                         });
