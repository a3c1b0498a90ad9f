#include "flowlens/analysis/VortexCriteria.h"

#include <cmath>

#include "flowlens/core/ParallelFor.h"

namespace flowlens::analysis {
namespace {

template <typename F>
FloatVolume perVoxel(const GradientField& field, F&& f) {
  const std::size_t n = field.components[0].size();
  FloatVolume out(n);
  parallelFor(0, n, [&](std::size_t v) { out[v] = static_cast<float>(f(field.at(v))); });
  return out;
}

}  // namespace

double lambda2(const Eigen::Matrix3d& j) {
  const Eigen::Matrix3d s = 0.5 * (j + j.transpose());
  const Eigen::Matrix3d w = 0.5 * (j - j.transpose());
  const Eigen::Matrix3d m = s * s + w * w;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(m, Eigen::EigenvaluesOnly);  // closed form, ascending
  Eigen::Vector3d e = solver.eigenvalues();
  if (!e.allFinite()) {
    solver.compute(m, Eigen::EigenvaluesOnly);  // iterative fallback
    e = solver.eigenvalues();
  }
  return e[1];
}

double qCriterion(const Eigen::Matrix3d& j) {
  const Eigen::Matrix3d s = 0.5 * (j + j.transpose());
  const Eigen::Matrix3d w = 0.5 * (j - j.transpose());
  return 0.5 * (w.squaredNorm() - s.squaredNorm());
}

Eigen::Vector3d vorticity(const Eigen::Matrix3d& j) {
  return {j(2, 1) - j(1, 2), j(0, 2) - j(2, 0), j(1, 0) - j(0, 1)};
}

FloatVolume lambda2Field(const GradientField& field) { return perVoxel(field, lambda2); }
FloatVolume qField(const GradientField& field) { return perVoxel(field, qCriterion); }
FloatVolume vorticityMagnitudeField(const GradientField& field) {
  return perVoxel(field, [](const Eigen::Matrix3d& j) { return vorticity(j).norm(); });
}
FloatVolume residualVorticityField(const GradientField& field) {
  return perVoxel(field, [](const Eigen::Matrix3d& j) { return residualVorticityFast(j).value; });
}

}  // namespace flowlens::analysis
