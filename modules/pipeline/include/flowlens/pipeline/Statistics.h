#pragma once
// The statistics of a cohort's group comparison (docs/cohorts.md): a group's summary, Welch's
// t-test, the Mann-Whitney U test and Holm's correction for many comparisons. The distributions
// come from Boost.Math.

#include <cstddef>
#include <string>
#include <vector>

namespace flowlens::pipeline {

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

// Holm's step-down adjustment of a family of p-values (NaN stays NaN and is not counted).
std::vector<double> holmAdjusted(const std::vector<double>& p);

}  // namespace flowlens::pipeline
