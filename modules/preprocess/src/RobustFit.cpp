#include "RobustFit.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace flowlens::preprocess::detail {
namespace {

constexpr int kConcentrationSteps = 4;  // on the whole set, after the search
constexpr int kSearchSteps = 2;         // per candidate, on the evaluation sample
constexpr Eigen::Index kEvaluationRows = 6000;
constexpr int kTukeyPasses = 5;
// Bisquare cut-off in noise sigmas. 3 rather than the usual 4.685: it also rejects the weak
// fringe of a fold-over band (whose offset fades to 0), at the price of a few per cent of clean
// rows (about 7 % of the static voxels of the eddy-current test grid).
constexpr double kTukeyCutoff = 4.685;

Eigen::VectorXd squaredResiduals(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                 const Eigen::MatrixXd& c) {
  return (b - a * c).rowwise().squaredNorm();
}

// The value below which `fraction` of `values` lie.
double quantile(const Eigen::VectorXd& values, double fraction) {
  std::vector<double> v(values.data(), values.data() + values.size());
  const auto at =
      v.begin() + static_cast<std::ptrdiff_t>(fraction * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), at, v.end());
  return *at;
}

// Weight 1 on the best-fitting half of the rows, 0 elsewhere.
Eigen::VectorXd bestHalf(const Eigen::VectorXd& squared) {
  const double cut = quantile(squared, 0.5);
  return (squared.array() <= cut).cast<double>();
}

// Sum of the smaller half of the squared residuals: the trimmed cost.
double trimmedCost(const Eigen::VectorXd& squared) {
  const double cut = quantile(squared, 0.5);
  return (squared.array() <= cut).select(squared.array(), 0.0).sum();
}

Eigen::MatrixXd concentrate(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd c,
                            int steps) {
  for (int s = 0; s < steps; ++s)
    c = weightedLeastSquares(a, b, bestHalf(squaredResiduals(a, b, c)));
  return c;
}

// The median of a chi distribution with k degrees of freedom (|x| of k unit Gaussians),
// by the Wilson-Hilferty approximation: sqrt(k (1 - 2 / (9 k))^3).
double chiMedian(Eigen::Index k) {
  const double d = static_cast<double>(k);
  return std::sqrt(d * std::pow(1.0 - 2.0 / (9.0 * d), 3.0));
}

}  // namespace

Eigen::MatrixXd weightedLeastSquares(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                     const Eigen::VectorXd& w) {
  const Eigen::MatrixXd gram = a.transpose() * w.asDiagonal() * a;
  return gram.ldlt().solve(a.transpose() * w.asDiagonal() * b);
}

Eigen::MatrixXd rejectOutlierRows(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                  Eigen::VectorXd& keep, double cutoff) {
  const Eigen::MatrixXd first = weightedLeastSquares(a, b, keep);
  const Eigen::VectorXd norms = squaredResiduals(a, b, first).cwiseSqrt();
  std::vector<double> kept;
  for (Eigen::Index r = 0; r < norms.size(); ++r)
    if (keep[r] > 0.0) kept.push_back(norms[r]);
  if (kept.empty()) return first;
  const auto mid = kept.begin() + static_cast<std::ptrdiff_t>(kept.size() / 2);
  std::nth_element(kept.begin(), mid, kept.end());
  const double sigma = std::max(*mid, 1e-12) / chiMedian(b.cols());
  for (Eigen::Index r = 0; r < norms.size(); ++r)
    if (norms[r] > cutoff * sigma) keep[r] = 0.0;
  return weightedLeastSquares(a, b, keep);
}

RobustFitResult robustLeastSquares(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, int trials,
                                   std::uint64_t seed) {
  const Eigen::Index rows = a.rows(), terms = a.cols();
  std::mt19937_64 rng(seed);
  // The search runs on an evenly spread sample of the rows; the result is refined on all.
  const Eigen::Index sampleSize = std::min(rows, kEvaluationRows);
  std::vector<Eigen::Index> sample(static_cast<std::size_t>(sampleSize));
  for (Eigen::Index r = 0; r < sampleSize; ++r)
    sample[static_cast<std::size_t>(r)] = r * rows / sampleSize;
  Eigen::MatrixXd as(sampleSize, terms), bs(sampleSize, b.cols());
  for (Eigen::Index r = 0; r < sampleSize; ++r) {
    as.row(r) = a.row(sample[static_cast<std::size_t>(r)]);
    bs.row(r) = b.row(sample[static_cast<std::size_t>(r)]);
  }

  Eigen::MatrixXd best = concentrate(
      as, bs, weightedLeastSquares(as, bs, Eigen::VectorXd::Ones(sampleSize)), kSearchSteps);
  double bestCost = trimmedCost(squaredResiduals(as, bs, best));
  std::uniform_int_distribution<Eigen::Index> pick(0, sampleSize - 1);
  const Eigen::Index subsetSize = std::min(sampleSize, terms + 2);
  for (int t = 0; t < trials; ++t) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(sampleSize);
    for (Eigen::Index k = 0; k < subsetSize; ++k) w[pick(rng)] = 1.0;
    const Eigen::MatrixXd gram = as.transpose() * w.asDiagonal() * as;
    if (gram.ldlt().rcond() < 1e-12) continue;  // a degenerate subset
    const Eigen::MatrixXd c = concentrate(as, bs, weightedLeastSquares(as, bs, w), kSearchSteps);
    const double cost = trimmedCost(squaredResiduals(as, bs, c));
    if (cost < bestCost) {
      bestCost = cost;
      best = c;
    }
  }

  RobustFitResult out;
  out.coefficients = concentrate(a, b, best, kConcentrationSteps);
  out.weights = Eigen::VectorXd::Ones(rows);
  for (int pass = 0; pass < kTukeyPasses; ++pass) {
    const Eigen::VectorXd norms = squaredResiduals(a, b, out.coefficients).cwiseSqrt();
    // The noise sigma per column from the median residual norm (of `columns` Gaussian
    // components, a chi distribution: median 1.538 sigma for three columns, 0.674 for one).
    const double scale = std::max(quantile(norms, 0.5), 1e-9) / chiMedian(b.cols());
    for (Eigen::Index r = 0; r < rows; ++r) {
      const double u = norms[r] / (kTukeyCutoff * scale);
      out.weights[r] = u < 1.0 ? (1.0 - u * u) * (1.0 - u * u) : 0.0;
    }
    out.coefficients = weightedLeastSquares(a, b, out.weights);
  }
  return out;
}

}  // namespace flowlens::preprocess::detail
