#pragma once
// The statistics of a cohort's group comparison (docs/cohorts.md): a group's summary, Welch's
// t-test, the Mann-Whitney U test and Holm's correction for many comparisons. The distributions
// come from Boost.Math.

#include <cstddef>
#include <string>
#include <vector>

namespace flowlens::analysis {

// Of the finite values; NaN where there are too few (sd needs 2).
struct Summary {
  std::size_t n = 0;
  double mean = 0.0, sd = 0.0;              // sd with n - 1
  double median = 0.0, q1 = 0.0, q3 = 0.0;  // linear interpolation between order statistics
};
Summary summarise(const std::vector<double>& values);

struct TestResult {
  std::string test;        // "Welch t-test", "Mann-Whitney U"
  std::string method;      // how p was found, e.g. "exact distribution of U"
  double statistic = 0.0;  // t (a - b), or U of the first group
  double df = 0.0;         // Welch-Satterthwaite degrees of freedom; NaN for U
  double p = 0.0;          // two-sided; NaN when the test cannot be computed (method says why)
};

// Two-sided tests of group a against group b (finite values only).
TestResult welchTTest(const std::vector<double>& a, const std::vector<double>& b);
// Exact distribution of U without ties and up to 20 cases a group; otherwise the normal
// approximation with the tie correction and a continuity correction of 0.5.
TestResult mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b);

// Agreement of paired measurements (a method comparison, or scan and rescan): the Bland-Altman
// bias (mean of b - a), the SD of the differences and the 95 % limits of agreement
// (bias +- 1.96 SD). Pairs with a value that is not finite are left out.
struct BlandAltman {
  std::size_t pairs = 0;
  double bias = 0.0, sdDifference = 0.0, lowerLimit = 0.0, upperLimit = 0.0;
};
BlandAltman blandAltman(const std::vector<double>& a, const std::vector<double>& b);

// The intraclass correlation ICC(2,1) of Shrout and Fleiss (ICC(A,1) of McGraw and Wong): two-way
// random effects, absolute agreement, single measurements. ratings[target][rater]; targets with a
// value that is not finite are left out; NaN with fewer than 2 targets or no variation.
double iccAbsoluteAgreement(const std::vector<std::vector<double>>& ratings);

// Holm's step-down adjustment of a family of p-values (NaN stays NaN and is not counted).
std::vector<double> holmAdjusted(const std::vector<double>& p);

}  // namespace flowlens::analysis
