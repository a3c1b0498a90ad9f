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
// Bisquare cut-off in noise sigmas: the usual 4.685 (95 % efficiency for Gaussian noise).
constexpr double kTukeyCutoff = 4.685;
constexpr double kInlierQuantileZ = 2.326;  // the inlier threshold: 99 % of unit-noise rows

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

// The chi-square quantile with k degrees of freedom at the standard normal quantile z, by the
// Wilson-Hilferty approximation: k (1 - 2 / (9 k) + z sqrt(2 / (9 k)))^3.
double chiSquareQuantile(Eigen::Index k, double z) {
  const double h = 2.0 / (9.0 * static_cast<double>(k));
  return static_cast<double>(k) * std::pow(1.0 - h + z * std::sqrt(h), 3.0);
}

// The MSAC cost: squared residual norms, each capped at the inlier threshold, summed. Unlike a
// trimmed sum it rewards a fit for every row it explains, so a fit pulled half-way to an outlier
// cluster (which still explains half the rows) costs more than the clean one.
double msacCost(const Eigen::VectorXd& squared, double threshold) {
  return squared.array().min(threshold).sum();
}

Eigen::MatrixXd concentrate(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::MatrixXd c,
                            double threshold, int steps) {
  for (int s = 0; s < steps; ++s) {
    const Eigen::VectorXd inliers = (squaredResiduals(a, b, c).array() <= threshold).cast<double>();
    if (inliers.sum() < static_cast<double>(a.cols())) break;
    c = weightedLeastSquares(a, b, inliers);
  }
  return c;
}

// The median of a chi distribution with k degrees of freedom (|x| of k unit Gaussians).
double chiMedian(Eigen::Index k) { return std::sqrt(chiSquareQuantile(k, 0.0)); }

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
  const double threshold = chiSquareQuantile(b.cols(), kInlierQuantileZ);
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

  // The plain fit is always a candidate (the caller has checked that it is determined), so the
  // search never ends without one.
  Eigen::MatrixXd best =
      concentrate(as, bs, weightedLeastSquares(as, bs, Eigen::VectorXd::Ones(sampleSize)),
                  threshold, kSearchSteps);
  double bestCost = msacCost(squaredResiduals(as, bs, best), threshold);
  auto tryStart = [&](const Eigen::VectorXd& w) {
    const Eigen::MatrixXd gram = as.transpose() * w.asDiagonal() * as;
    if (gram.ldlt().rcond() < 1e-12) return;  // a degenerate subset
    const Eigen::MatrixXd c =
        concentrate(as, bs, weightedLeastSquares(as, bs, w), threshold, kSearchSteps);
    const double cost = msacCost(squaredResiduals(as, bs, c), threshold);
    if (cost < bestCost) {
      bestCost = cost;
      best = c;
    }
  };
  std::uniform_int_distribution<Eigen::Index> pick(0, sampleSize - 1);
  const Eigen::Index subsetSize = std::min(sampleSize, terms + 2);
  for (int t = 0; t < trials; ++t) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(sampleSize);
    for (Eigen::Index k = 0; k < subsetSize; ++k) w[pick(rng)] = 1.0;
    tryStart(w);
  }

  RobustFitResult out;
  out.coefficients = concentrate(a, b, best, threshold, kConcentrationSteps);
  out.weights = Eigen::VectorXd::Ones(rows);
  for (int pass = 0; pass < kTukeyPasses; ++pass) {
    const Eigen::VectorXd norms = squaredResiduals(a, b, out.coefficients).cwiseSqrt();
    // Unit noise, unless the median residual says more: where the model cannot follow the data
    // (a background of higher order than fitted, or noise the caller underestimated) the
    // misfit then widens the cut-off instead of rejecting most rows.
    const double scale = std::max(1.0, quantile(norms, 0.5) / chiMedian(b.cols()));
    for (Eigen::Index r = 0; r < rows; ++r) {
      const double u = norms[r] / (kTukeyCutoff * scale);
      out.weights[r] = u < 1.0 ? (1.0 - u * u) * (1.0 - u * u) : 0.0;
    }
    out.coefficients = weightedLeastSquares(a, b, out.weights);
  }
  return out;
}

}  // namespace flowlens::preprocess::detail
