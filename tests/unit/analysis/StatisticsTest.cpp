// The cohort statistics against SciPy 1.10 (scipy.stats.ttest_ind with equal_var=False,
// mannwhitneyu with method='exact' and method='asymptotic'), numpy.percentile, Holm's procedure
// and Bland-Altman limits worked by hand, and the ICC against Shrout and Fleiss (1979), Table 2.
// The expected numbers come from those sources, not from this code.

#include <gtest/gtest.h>

#include <cmath>

#include "flowlens/analysis/Statistics.h"

using namespace flowlens::analysis;

namespace {
const std::vector<double> kA{3.1, 2.4, 5.0, 4.4, 3.9};
const std::vector<double> kB{6.2, 5.1, 7.7, 4.9, 6.8, 7.0};
}  // namespace

TEST(Statistics, SummaryMatchesNumpy) {
  const Summary s = summarise({3.1, 2.4, NAN, 5.0, 4.4, 3.9});  // NaN: a missing value
  EXPECT_EQ(s.n, 5u);
  EXPECT_NEAR(s.mean, 3.76, 1e-12);
  EXPECT_NEAR(s.sd, 1.0310189135025603, 1e-12);
  EXPECT_NEAR(s.q1, 3.1, 1e-12);
  EXPECT_NEAR(s.median, 3.9, 1e-12);
  EXPECT_NEAR(s.q3, 4.4, 1e-12);
  const Summary four = summarise({1.0, 2.0, 3.0, 10.0});
  EXPECT_NEAR(four.q1, 1.75, 1e-12);  // numpy.percentile([1, 2, 3, 10], 25)
  EXPECT_NEAR(four.median, 2.5, 1e-12);
  EXPECT_TRUE(std::isnan(summarise({1.0}).sd));
}

TEST(Statistics, WelchTTestMatchesScipy) {
  const TestResult t = welchTTest(kA, kB);
  EXPECT_NEAR(t.statistic, -3.91126993642095, 1e-10);
  EXPECT_NEAR(t.df, 8.842327408568835, 1e-10);
  EXPECT_NEAR(t.p, 0.0036815180335048065, 1e-10);
  const TestResult same = welchTTest({1.0, 1.0}, {1.0, 1.0});
  EXPECT_TRUE(std::isnan(same.p));
  EXPECT_NE(same.method.find("no variation"), std::string::npos);
  EXPECT_TRUE(std::isnan(welchTTest({1.0}, {2.0, 3.0}).p));
}

TEST(Statistics, MannWhitneyMatchesScipyExactAndWithTies) {
  const TestResult exact = mannWhitneyU(kA, kB);
  EXPECT_EQ(exact.method, "exact distribution of U");
  EXPECT_DOUBLE_EQ(exact.statistic, 1.0);
  EXPECT_NEAR(exact.p, 0.008658008658008658, 1e-12);
  // The other way round: U of the first group is m n - U, the same p.
  EXPECT_DOUBLE_EQ(mannWhitneyU(kB, kA).statistic, 29.0);
  EXPECT_NEAR(mannWhitneyU(kB, kA).p, 0.008658008658008658, 1e-12);
  const TestResult ties = mannWhitneyU({1, 2, 2, 3, 4, 4, 4, 5}, {3, 4, 5, 5, 6, 7, 7, 8, 9});
  EXPECT_NE(ties.method.find("normal approximation"), std::string::npos);
  EXPECT_DOUBLE_EQ(ties.statistic, 8.0);
  EXPECT_NEAR(ties.p, 0.007490965982002552, 1e-12);
  // Four against four, fully separated: the smallest two-sided p there is, 2 / C(8, 4).
  EXPECT_NEAR(mannWhitneyU({1, 2, 3, 4}, {5, 6, 7, 8}).p, 2.0 / 70.0, 1e-12);
}

TEST(Statistics, HolmAdjustsStepDownAndKeepsTheOrder) {
  const auto adjusted = holmAdjusted({0.01, 0.04, 0.03, NAN, 0.5});
  EXPECT_NEAR(adjusted[0], 0.04, 1e-12);  // 4 x 0.01
  EXPECT_NEAR(adjusted[2], 0.09, 1e-12);  // 3 x 0.03
  EXPECT_NEAR(adjusted[1], 0.09, 1e-12);  // 2 x 0.04 = 0.08, raised to the one before
  EXPECT_TRUE(std::isnan(adjusted[3]));
  EXPECT_NEAR(adjusted[4], 0.5, 1e-12);
}

TEST(Statistics, BlandAltmanLimitsFromTheDifferences) {
  // Differences b - a: 1, -1, 2, 0 (mean 0.5, SD sqrt(5/3)); the pair with NaN is left out.
  const BlandAltman ba = blandAltman({10, 12, 9, 11, NAN}, {11, 11, 11, 11, 3});
  EXPECT_EQ(ba.pairs, 4u);
  EXPECT_NEAR(ba.bias, 0.5, 1e-12);
  EXPECT_NEAR(ba.sdDifference, std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_NEAR(ba.lowerLimit, 0.5 - 1.96 * std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_NEAR(ba.upperLimit, 0.5 + 1.96 * std::sqrt(5.0 / 3.0), 1e-12);
}

TEST(Statistics, IccMatchesShroutAndFleissTable2) {
  // Six targets rated by four judges; the paper gives ICC(2,1) = 0.29.
  const std::vector<std::vector<double>> ratings{{9, 2, 5, 8}, {6, 1, 3, 2},  {8, 4, 6, 8},
                                                 {7, 1, 2, 6}, {10, 5, 6, 9}, {6, 2, 4, 7}};
  EXPECT_NEAR(iccAbsoluteAgreement(ratings), 0.29, 0.005);
  // Perfect agreement is 1; a constant offset between two raters lowers absolute agreement.
  EXPECT_NEAR(iccAbsoluteAgreement({{1, 1}, {2, 2}, {3, 3}}), 1.0, 1e-12);
  EXPECT_LT(iccAbsoluteAgreement({{1, 2}, {2, 3}, {3, 4}}), 0.8);
  EXPECT_TRUE(std::isnan(iccAbsoluteAgreement({{1, 2}})));
}
