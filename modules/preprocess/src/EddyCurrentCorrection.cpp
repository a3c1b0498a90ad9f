#include "flowlens/preprocess/EddyCurrentCorrection.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"

namespace flowlens::preprocess {
namespace {

constexpr std::size_t kVoxelsPerCoefficient = 50;
constexpr double kMaxCondition = 1e10;  // of the Gram matrix; double precision keeps ~6 digits
constexpr int kRobustPasses = 5;

double medianOf(std::vector<double> v) {
  if (v.empty()) return 0.0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Weighted least squares through the normal equations (A^T W A) c = A^T W b, solved by LDLT.
Eigen::VectorXd solveWeighted(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                              const Eigen::VectorXd& w) {
  const Eigen::MatrixXd gram = a.transpose() * w.asDiagonal() * a;
  return gram.ldlt().solve(a.transpose() * w.cwiseProduct(b));
}

}  // namespace

Eigen::Vector3d EddyFit::backgroundAt(const Eigen::Vector3d& lps) const {
  std::array<double, 20> m{};
  evaluateMonomials(exponents, frame.normalise(lps), m.data());
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int c = 0; c < 3; ++c) {
    for (std::size_t k = 0; k < exponents.size(); ++k) b[c] += coefficientsCmS[c][k] * m[k];
  }
  return b;
}

EddyFit fitEddyCurrents(const FlowSeries& s, const EddyOptions& o, const Progress& progress) {
  if (o.order < 0 || o.order > 3) {
    throw InputError("eddy-current order must be 0 to 3, got " + std::to_string(o.order));
  }
  progress.report("fitting eddy currents", 0.0);
  const auto& g = s.geometry;
  EddyFit fit;
  fit.order = o.order;
  fit.frame = normalisedFrameOf(g);
  fit.exponents = monomialExponents(o.order);
  fit.staticMask = staticTissueMask(s, o.mask);
  const std::size_t terms = fit.exponents.size();

  std::vector<std::size_t> voxels;
  for (std::size_t v = 0; v < fit.staticMask.size(); ++v) {
    if (fit.staticMask[v]) voxels.push_back(v);
  }
  fit.staticVoxels = voxels.size();
  fit.staticFraction = static_cast<double>(voxels.size()) / static_cast<double>(g.voxelCount());
  std::ostringstream percent;
  percent.precision(1);
  percent << std::fixed << 100.0 * fit.staticFraction;
  if (voxels.size() < kVoxelsPerCoefficient * terms) {
    throw InputError("eddy-current fit of order " + std::to_string(o.order) +
                     " refused: the static "
                     "tissue mask has " +
                     std::to_string(voxels.size()) + " voxels (" + percent.str() +
                     " % of the field of view), fewer than " +
                     std::to_string(kVoxelsPerCoefficient) + " per coefficient (" +
                     std::to_string(terms) +
                     " coefficients); use a lower "
                     "--eddy-order or relax the static-tissue thresholds");
  }

  // Design matrix over the static voxels and their time-averaged velocity (double).
  const std::size_t n = voxels.size();
  Eigen::MatrixXd a(n, static_cast<Eigen::Index>(terms));
  Eigen::MatrixXd b(n, 3);
  const auto frames = static_cast<double>(s.frameCount());
  parallelFor(0, n, [&](std::size_t r) {
    const std::size_t v = voxels[r];
    const int i = static_cast<int>(v % g.size[0]);
    const int j = static_cast<int>((v / g.size[0]) % g.size[1]);
    const int k = static_cast<int>(v / (static_cast<std::size_t>(g.size[0]) * g.size[1]));
    std::array<double, 20> m{};
    evaluateMonomials(fit.exponents, fit.frame.normalise(g.lpsFromIjk(Eigen::Vector3d(i, j, k))),
                      m.data());
    for (std::size_t t = 0; t < terms; ++t)
      a(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t)) = m[t];
    for (int c = 0; c < 3; ++c) {
      double sum = 0.0;
      for (std::size_t f = 0; f < s.frameCount(); ++f) sum += s.velocityCmS[f][c][v];
      b(static_cast<Eigen::Index>(r), c) = sum / frames;
    }
  });
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a.transpose() * a, Eigen::EigenvaluesOnly)
          .eigenvalues();
  if (eigenvalues.minCoeff() <= eigenvalues.maxCoeff() / kMaxCondition) {
    throw InputError("eddy-current fit of order " + std::to_string(o.order) +
                     " refused: the static "
                     "tissue (" +
                     percent.str() +
                     " % of the field of view) does not spread far enough "
                     "to determine all " +
                     std::to_string(terms) + " coefficients; use a lower --eddy-order");
  }

  for (int c = 0; c < 3; ++c) {
    progress.throwIfCancelled();
    progress.report("fitting eddy currents", (c + 1) / 4.0);
    Eigen::VectorXd w = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(n));
    Eigen::VectorXd coefficients = solveWeighted(a, b.col(c), w);
    for (int pass = 0; o.robust && pass < kRobustPasses; ++pass) {
      // Tukey bisquare weights with the scale from the median absolute residual.
      const Eigen::VectorXd residual = b.col(c) - a * coefficients;
      std::vector<double> absolute(residual.data(), residual.data() + residual.size());
      for (double& x : absolute) x = std::abs(x);
      const double cutoff = 4.685 * 1.4826 * std::max(medianOf(absolute), 1e-9);
      for (Eigen::Index r = 0; r < residual.size(); ++r) {
        const double u = residual[r] / cutoff;
        w[r] = std::abs(u) < 1.0 ? (1.0 - u * u) * (1.0 - u * u) : 0.0;
      }
      coefficients = solveWeighted(a, b.col(c), w);
    }
    fit.coefficientsCmS[c].assign(coefficients.data(), coefficients.data() + coefficients.size());
    fit.residualRmsCmS[c] =
        std::sqrt((b.col(c) - a * coefficients).squaredNorm() / static_cast<double>(n));
  }
  progress.report("fitting eddy currents", 1.0);
  return fit;
}

void subtractEddyCurrents(FlowSeries& s, const EddyFit& fit) {
  const auto& g = s.geometry;
  const std::size_t n = g.voxelCount();
  std::array<std::vector<float>, 3> background;
  for (auto& b : background) b.resize(n);
  parallelFor(0, static_cast<std::size_t>(g.size[2]), [&](std::size_t k) {
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t v = g.linearIndex(i, j, static_cast<int>(k));
        const Eigen::Vector3d b =
            fit.backgroundAt(g.lpsFromIjk(Eigen::Vector3d(i, j, static_cast<double>(k))));
        for (int c = 0; c < 3; ++c) background[c][v] = static_cast<float>(b[c]);
      }
    }
  });
  for (auto& frame : s.velocityCmS) {
    parallelFor(0, n, [&](std::size_t v) {
      for (int c = 0; c < 3; ++c) frame[c][v] -= background[c][v];
    });
  }
}

}  // namespace flowlens::preprocess
