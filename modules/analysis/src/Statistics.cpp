#include "flowlens/analysis/Statistics.h"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numeric>

namespace flowlens::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The largest group for which U's exact distribution is counted.
constexpr std::size_t kExactUMaxGroup = 20;

std::vector<double> finite(const std::vector<double>& values) {
  std::vector<double> out;
  std::copy_if(values.begin(), values.end(), std::back_inserter(out),
               [](double v) { return std::isfinite(v); });
  return out;
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

double sampleVariance(const std::vector<double>& v) {
  const double m = mean(v);
  double sum = 0.0;
  for (double x : v) sum += (x - m) * (x - m);
  return sum / double(v.size() - 1);
}

// The q-quantile of sorted values, interpolated linearly between order statistics.
double quantile(const std::vector<double>& sorted, double q) {
  const double at = q * double(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (at - double(below)) * (sorted[above] - sorted[below]);
}

// How many of the C(m + n, m) orderings of m and n distinct values give each U in [0, m n].
std::vector<double> exactUCounts(std::size_t m, std::size_t n) {
  // counts[i][j][u] for i values of a and j of b, built up one value at a time: the largest
  // of the i + j values is either an a (it beats all j b's: U grows by j) or a b.
  std::vector<std::vector<std::vector<double>>> counts(m + 1,
                                                       std::vector<std::vector<double>>(n + 1));
  for (std::size_t i = 0; i <= m; ++i)
    for (std::size_t j = 0; j <= n; ++j) {
      auto& c = counts[i][j];
      c.assign(i * j + 1, 0.0);
      if (i == 0 || j == 0) {
        c[0] = 1.0;
        continue;
      }
      for (std::size_t u = 0; u < counts[i - 1][j].size(); ++u) c[u + j] += counts[i - 1][j][u];
      for (std::size_t u = 0; u < counts[i][j - 1].size(); ++u) c[u] += counts[i][j - 1][u];
    }
  return counts[m][n];
}

}  // namespace

Summary summarise(const std::vector<double>& values) {
  std::vector<double> v = finite(values);
  Summary s;
  s.n = v.size();
  if (v.empty()) return {0, kNaN, kNaN, kNaN, kNaN, kNaN};
  std::sort(v.begin(), v.end());
  s.mean = mean(v);
  s.sd = v.size() > 1 ? std::sqrt(sampleVariance(v)) : kNaN;
  s.median = quantile(v, 0.5);
  s.q1 = quantile(v, 0.25);
  s.q3 = quantile(v, 0.75);
  return s;
}

TestResult welchTTest(const std::vector<double>& aIn, const std::vector<double>& bIn) {
  const std::vector<double> a = finite(aIn), b = finite(bIn);
  TestResult r{"Welch t-test", "Student's t with Welch-Satterthwaite degrees of freedom", kNaN,
               kNaN, kNaN};
  if (a.size() < 2 || b.size() < 2) {
    r.method = "not computed: each group needs 2 values";
    return r;
  }
  const double ea = sampleVariance(a) / double(a.size()), eb = sampleVariance(b) / double(b.size());
  if (!(ea + eb > 0.0)) {
    r.method = "not computed: no variation within the groups";
    return r;
  }
  r.statistic = (mean(a) - mean(b)) / std::sqrt(ea + eb);
  r.df = (ea + eb) * (ea + eb) / (ea * ea / double(a.size() - 1) + eb * eb / double(b.size() - 1));
  if (!std::isfinite(r.statistic) || !(r.df > 0.0) || !std::isfinite(r.df)) {
    r.method = "not computed: the variances are out of the floating-point range";
    r.statistic = r.df = kNaN;
    return r;
  }
  const boost::math::students_t t(r.df);
  r.p = 2.0 * boost::math::cdf(boost::math::complement(t, std::abs(r.statistic)));
  return r;
}

TestResult mannWhitneyU(const std::vector<double>& aIn, const std::vector<double>& bIn) {
  const std::vector<double> a = finite(aIn), b = finite(bIn);
  TestResult r{"Mann-Whitney U", "", kNaN, kNaN, kNaN};
  if (a.empty() || b.empty()) {
    r.method = "not computed: a group has no values";
    return r;
  }
  // Ranks of the pooled values, ties sharing their mean rank.
  std::vector<std::pair<double, bool>> pooled;  // value, from a
  for (double x : a) pooled.emplace_back(x, true);
  for (double x : b) pooled.emplace_back(x, false);
  std::sort(pooled.begin(), pooled.end());
  double rankSumA = 0.0, tieTerm = 0.0;
  for (std::size_t first = 0; first < pooled.size();) {
    std::size_t last = first;
    while (last + 1 < pooled.size() && pooled[last + 1].first == pooled[first].first) ++last;
    const double tied = double(last - first + 1);
    const double rank = 0.5 * double(first + last) + 1.0;
    for (std::size_t k = first; k <= last; ++k)
      if (pooled[k].second) rankSumA += rank;
    tieTerm += tied * tied * tied - tied;
    first = last + 1;
  }
  const double m = double(a.size()), n = double(b.size());
  r.statistic = rankSumA - m * (m + 1.0) / 2.0;
  if (tieTerm == 0.0 && a.size() <= kExactUMaxGroup && b.size() <= kExactUMaxGroup) {
    r.method = "exact distribution of U";
    const auto counts = exactUCounts(a.size(), b.size());
    const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
    const auto u = static_cast<std::size_t>(std::llround(r.statistic));
    const double below = std::accumulate(counts.begin(), counts.begin() + long(u) + 1, 0.0);
    const double above = std::accumulate(counts.begin() + long(u), counts.end(), 0.0);
    r.p = std::min(1.0, 2.0 * std::min(below, above) / total);
    return r;
  }
  r.method = "normal approximation, tie-corrected, continuity correction 0.5";
  const double meanU = m * n / 2.0;
  const double variance = m * n / 12.0 * ((m + n + 1.0) - tieTerm / ((m + n) * (m + n - 1.0)));
  if (!(variance > 0.0)) {
    r.method = "not computed: every value is the same";
    return r;
  }
  const double z = std::max(0.0, std::abs(r.statistic - meanU) - 0.5) / std::sqrt(variance);
  r.p = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(boost::math::normal(), z)));
  return r;
}

BlandAltman blandAltman(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> differences;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (std::isfinite(a[i]) && std::isfinite(b[i])) differences.push_back(b[i] - a[i]);
  BlandAltman out;
  out.pairs = differences.size();
  if (differences.size() < 2) return {out.pairs, kNaN, kNaN, kNaN, kNaN};
  out.bias = mean(differences);
  out.sdDifference = std::sqrt(sampleVariance(differences));
  out.lowerLimit = out.bias - 1.96 * out.sdDifference;
  out.upperLimit = out.bias + 1.96 * out.sdDifference;
  return out;
}

double iccAbsoluteAgreement(const std::vector<std::vector<double>>& ratings) {
  std::vector<std::vector<double>> x;
  for (const auto& row : ratings)
    if (!row.empty() &&
        std::all_of(row.begin(), row.end(), [](double v) { return std::isfinite(v); }))
      x.push_back(row);
  if (x.size() < 2 || x[0].size() < 2) return kNaN;
  const double n = double(x.size()), k = double(x[0].size());
  double grand = 0.0;
  for (const auto& row : x) grand += std::accumulate(row.begin(), row.end(), 0.0);
  grand /= n * k;
  double rows = 0.0, columns = 0.0, total = 0.0;
  for (const auto& row : x) {
    const double m = mean(row) - grand;
    rows += k * m * m;
    for (double v : row) total += (v - grand) * (v - grand);
  }
  for (std::size_t j = 0; j < x[0].size(); ++j) {
    double m = 0.0;
    for (const auto& row : x) m += row[j];
    m = m / n - grand;
    columns += n * m * m;
  }
  const double msRows = rows / (n - 1.0), msColumns = columns / (k - 1.0);
  const double msError = (total - rows - columns) / ((n - 1.0) * (k - 1.0));
  const double denominator = msRows + (k - 1.0) * msError + k * (msColumns - msError) / n;
  return denominator > 0.0 ? (msRows - msError) / denominator : kNaN;
}

std::vector<double> holmAdjusted(const std::vector<double>& p) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::isfinite(p[i])) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return p[x] < p[y]; });
  std::vector<double> out(p.size(), kNaN);
  double running = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    running = std::max(running, std::min(1.0, double(order.size() - k) * p[order[k]]));
    out[order[k]] = running;
  }
  return out;
}

}  // namespace flowlens::analysis
