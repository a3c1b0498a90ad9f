#include "flowlens/analysis/VortexCriteria.h"

#include <algorithm>
#include <cmath>

#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"

namespace flowlens::analysis {
namespace {

// f(J) per voxel of the mask (0 outside it). The loop runs over the list of masked voxels, so the
// threads share the work evenly however the vessel lies in the grid.
template <typename F>
FloatVolume perVoxel(const GradientField& field, const std::vector<std::uint8_t>* mask, F&& f) {
  const std::size_t n = field.components[0].size();
  if (mask && mask->size() != n) throw InputError("vortex criterion: mask and field sizes differ");
  FloatVolume out(n);
  if (!mask) {
    parallelFor(0, n, [&](std::size_t v) { out[v] = static_cast<float>(f(field.at(v))); });
    return out;
  }
  std::fill(out.begin(), out.end(), 0.0f);
  std::vector<std::size_t> voxels;
  for (std::size_t v = 0; v < n; ++v)
    if ((*mask)[v]) voxels.push_back(v);
  parallelFor(0, voxels.size(),
              [&](std::size_t k) { out[voxels[k]] = static_cast<float>(f(field.at(voxels[k]))); });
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

FloatVolume lambda2Field(const GradientField& field, const std::vector<std::uint8_t>* mask) {
  return perVoxel(field, mask, lambda2);
}
FloatVolume qField(const GradientField& field, const std::vector<std::uint8_t>* mask) {
  return perVoxel(field, mask, qCriterion);
}
FloatVolume vorticityMagnitudeField(const GradientField& field,
                                    const std::vector<std::uint8_t>* mask) {
  return perVoxel(field, mask, [](const Eigen::Matrix3d& j) { return vorticity(j).norm(); });
}
FloatVolume residualVorticityField(const GradientField& field,
                                   const std::vector<std::uint8_t>* mask) {
  return perVoxel(field, mask,
                  [](const Eigen::Matrix3d& j) { return residualVorticityFast(j).value; });
}

}  // namespace flowlens::analysis
