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
// The rows must have unit noise per column (the caller scales them): the inlier threshold is
// absolute, and the bisquare scale at least 1, so a cluster of outliers cannot inflate them.
// 1. MSAC: the fit with the least sum of squared residual norms each capped at the 99 % chi-square
//    quantile (11.3 for three columns), searched from the plain least-squares fit and from
//    `trials` fits on random subsets of terms + 2 rows (a seeded generator: the same result every
//    run), each improved by concentration steps (refit on the rows under the cap);
// 2. Tukey bisquare reweighting from there (cut-off 4.685 times the larger of 1 and the median
//    residual norm's sigma).
// Rows that follow another polynomial then get weight 0. Random subsets find a clean start only
// while (1 - outlier fraction)^(terms + 2) x trials is well above 1: a large coherent cluster
// (a band along a face, 30 % of the rows) must be taken out before (src/EdgeBands.h).
RobustFitResult robustLeastSquares(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                   int trials = 300, std::uint64_t seed = 1);

}  // namespace flowlens::preprocess::detail
