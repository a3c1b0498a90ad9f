#pragma once
// Internal: a least-squares fit that a contaminated minority of rows cannot pull. Used by the
// eddy-current fit, whose static mask can hold a fold-over band: tissue from beyond the field of
// view whose phase follows another background.

#include <Eigen/Dense>
#include <cstdint>

namespace flowlens::preprocess::detail {

// Weighted least squares through the normal equations (A^T W A) C = A^T W B, solved by LDLT.
Eigen::MatrixXd weightedLeastSquares(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                     const Eigen::VectorXd& w);

// Rows of `keep` (1 kept, 0 not) whose residual norm from the fit on the kept rows exceeds
// `cutoff` noise sigmas (sigma from the median norm of the kept rows) are set to 0; the fit on
// the rows left is returned. For single strong outliers, such as steady flow in the static mask.
Eigen::MatrixXd rejectOutlierRows(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                  Eigen::VectorXd& keep, double cutoff);

struct RobustFitResult {
  Eigen::MatrixXd coefficients;  // terms x columns of b
  Eigen::VectorXd weights;       // per row, in [0, 1]; 0: rejected as an outlier
};

// Fits b (rows x columns) ~ a (rows x terms) * coefficients, all columns sharing the rows' weights:
// 1. least trimmed squares: the fit whose smallest half of squared residual norms sums least,
//    searched from the plain least-squares fit and from `trials` fits on random subsets of
//    3 x terms rows (a seeded generator: the same result every run), each improved by
//    concentration steps (refit on the half that fits best);
// 2. Tukey bisquare reweighting from there, the scale from the median absolute residual norm.
// A minority of rows that follow another polynomial (up to about 45 %) then gets weight 0.
RobustFitResult robustLeastSquares(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                   int trials = 300, std::uint64_t seed = 1);

}  // namespace flowlens::preprocess::detail
