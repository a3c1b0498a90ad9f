#include <gtest/gtest.h>

#include <set>

#include "flowlens/core/Polynomial3.h"

TEST(Polynomial3, TermCountsMatchBinomials) {
  // Monomials of degree <= n in 3 variables: C(n+3, 3).
  EXPECT_EQ(flowlens::monomialExponents(0).size(), 1u);
  EXPECT_EQ(flowlens::monomialExponents(1).size(), 4u);
  EXPECT_EQ(flowlens::monomialExponents(2).size(), 10u);
  EXPECT_EQ(flowlens::monomialExponents(3).size(), 20u);
  const auto e = flowlens::monomialExponents(3);
  std::set<std::array<int, 3>> unique(e.begin(), e.end());
  EXPECT_EQ(unique.size(), e.size());
  for (const auto& x : e) EXPECT_LE(x[0] + x[1] + x[2], 3);
}

TEST(Polynomial3, EvaluatesMonomials) {
  const auto e = flowlens::monomialExponents(2);
  std::vector<double> values(e.size());
  flowlens::evaluateMonomials(e, {2.0, -3.0, 0.5}, values.data());
  for (std::size_t n = 0; n < e.size(); ++n) {
    const double expected =
        std::pow(2.0, e[n][0]) * std::pow(-3.0, e[n][1]) * std::pow(0.5, e[n][2]);
    EXPECT_DOUBLE_EQ(values[n], expected);
  }
}
