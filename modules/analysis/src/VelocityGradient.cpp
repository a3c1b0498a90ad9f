#include "flowlens/analysis/VelocityGradient.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"
#include "flowlens/core/SeparableFilter.h"

namespace flowlens::analysis {

int gradientReachVoxels(const GradientOptions& options) {
  return options.method == DerivativeMethod::GaussianDerivative
             ? gaussianKernelRadiusVoxels(options.sigmaVoxels)
             : 1;
}
namespace {

// The noise gain (root sum of squared weights) of `kernels` applied one after the other, the last
// one at `distance` voxels from a clamped border, as convolveAlongAxis does: the taps past the
// border all fall on the edge voxel.
double clampedGain(const std::vector<const std::vector<double>*>& kernels, int distance) {
  std::vector<double> weight(static_cast<std::size_t>(distance) + 1, 0.0);
  weight[static_cast<std::size_t>(distance)] = 1.0;  // the output voxel
  for (auto k = kernels.rbegin(); k != kernels.rend(); ++k) {
    const int r = static_cast<int>((*k)->size() / 2);
    std::vector<double> before(weight.size() + static_cast<std::size_t>(r), 0.0);
    for (std::size_t p = 0; p < weight.size(); ++p)
      for (int t = -r; t <= r; ++t)
        before[static_cast<std::size_t>(std::max(static_cast<int>(p) + t, 0))] +=
            weight[p] * (**k)[static_cast<std::size_t>(t + r)];
    weight = std::move(before);
  }
  double sum = 0.0;
  for (double w : weight) sum += w * w;
  return std::sqrt(sum);
}

// cm/s per mm is 10 per second.
constexpr double kPerSecondFromCmSPerMm = 10.0;

// Patient axes: the derivative along voxel axis a (per step) is J d_a spacing_a, so
// J = G (D diag(spacing))^-1 with G's columns the per-step derivatives; this is that inverse, in
// 1/s per (cm/s per step).
Eigen::Matrix3d perStepToPatient(const VolumeGeometry& g) {
  return (g.direction * g.spacingMm.asDiagonal()).inverse() * kPerSecondFromCmSPerMm;
}

// Derivative of one scalar volume along voxel axis `axis` by central differences (per voxel step),
// one-sided at the border of the grid or of the mask.
void centralDifference(const VolumeGeometry& g, const FloatVolume& f, int axis,
                       const std::vector<std::uint8_t>* mask, FloatVolume& out) {
  const std::array<std::size_t, 3> stride = {1, static_cast<std::size_t>(g.size[0]),
                                             static_cast<std::size_t>(g.size[0]) * g.size[1]};
  parallelFor(0, static_cast<std::size_t>(g.size[2]), [&](std::size_t kk) {
    const int k = static_cast<int>(kk);
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const int idx[3] = {i, j, k};
        const std::size_t v = g.linearIndex(i, j, k);
        const bool hasLow = idx[axis] > 0 && (!mask || (*mask)[v - stride[axis]]);
        const bool hasHigh = idx[axis] + 1 < g.size[axis] && (!mask || (*mask)[v + stride[axis]]);
        if (hasLow && hasHigh) {
          out[v] = 0.5f * (f[v + stride[axis]] - f[v - stride[axis]]);
        } else if (hasHigh) {
          out[v] = f[v + stride[axis]] - f[v];
        } else if (hasLow) {
          out[v] = f[v] - f[v - stride[axis]];
        } else {
          out[v] = 0.0f;
        }
      }
    }
  });
}

}  // namespace

int noisyBorderLayers(const GradientOptions& options, double smoothingSigmaVoxels,
                      double tolerance) {
  // The smoothing of the data (GaussianSmoothing, also clamped) before the derivative.
  std::vector<double> smoothing;
  int reach = 0;
  if (smoothingSigmaVoxels > 0.0) {
    smoothing = gaussianKernels(smoothingSigmaVoxels).first;
    reach += gaussianKernelRadiusVoxels(smoothingSigmaVoxels);
  }
  std::vector<double> along, across;  // the derivative's kernels along and across its axis
  if (options.method == DerivativeMethod::GaussianDerivative) {
    std::tie(across, along) = gaussianKernels(options.sigmaVoxels);
    reach += gaussianKernelRadiusVoxels(options.sigmaVoxels);
  }
  const auto gain = [&](const std::vector<double>& last, int distance) {
    std::vector<const std::vector<double>*> kernels;
    if (!smoothing.empty()) kernels.push_back(&smoothing);
    if (!last.empty()) kernels.push_back(&last);
    return kernels.empty() ? 1.0 : clampedGain(kernels, distance);
  };
  int layers = 0;
  for (int d = 0; d < reach; ++d) {
    // A gradient entry is the derivative along one axis and smoothing along the other two; at
    // one border only one of them is near it.
    const double raised = std::max(gain(along, d) / gain(along, reach + 1),
                                   gain(across, d) / gain(across, reach + 1));
    if (raised > tolerance) layers = d + 1;
  }
  // Central differences are one-sided in the edge layer, twice as noisy there.
  if (options.method == DerivativeMethod::CentralDifference) layers = std::max(layers, 1);
  return layers;
}

Eigen::Matrix3d GradientField::at(std::size_t voxel) const {
  Eigen::Matrix3d j;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) j(r, c) = components[3 * r + c][voxel];
  }
  return j;
}

Eigen::Matrix3d centralDifferenceGradientAt(const VolumeGeometry& g,
                                            const std::array<FloatVolume, 3>& velocity,
                                            const std::array<int, 3>& ijk) {
  const std::array<std::size_t, 3> stride = {1, static_cast<std::size_t>(g.size[0]),
                                             static_cast<std::size_t>(g.size[0]) * g.size[1]};
  const std::size_t v = g.linearIndex(ijk[0], ijk[1], ijk[2]);
  Eigen::Matrix3d perStep;
  for (int a = 0; a < 3; ++a) {
    // As centralDifference without a mask: one-sided at the grid's border.
    const bool hasLow = ijk[a] > 0, hasHigh = ijk[a] + 1 < g.size[a];
    const std::size_t low = hasLow ? v - stride[a] : v, high = hasHigh ? v + stride[a] : v;
    const float steps = hasLow && hasHigh ? 2.0f : 1.0f;
    for (int c = 0; c < 3; ++c)
      perStep(c, a) = hasLow || hasHigh ? (velocity[c][high] - velocity[c][low]) / steps : 0.0f;
  }
  return perStep * perStepToPatient(g);
}

GradientField velocityGradient(const VolumeGeometry& g, const std::array<FloatVolume, 3>& velocity,
                               const GradientOptions& options,
                               const std::vector<std::uint8_t>* mask) {
  const bool gaussian = options.method == DerivativeMethod::GaussianDerivative;
  if (gaussian && !(options.sigmaVoxels >= 0.3 && options.sigmaVoxels <= 10.0)) {
    throw InputError("Gaussian derivative sigma must be 0.3 to 10 voxels");
  }
  const std::size_t n = g.voxelCount();
  // Derivatives per voxel step along the voxel axes: voxelDerivative[c][a].
  std::array<std::array<FloatVolume, 3>, 3> voxelDerivative;
  FloatVolume tmpA(n), tmpB(n);
  const auto kernels = gaussian ? gaussianKernels(options.sigmaVoxels)
                                : std::pair<std::vector<double>, std::vector<double>>{};
  for (int c = 0; c < 3; ++c) {
    for (int a = 0; a < 3; ++a) {
      FloatVolume& out = voxelDerivative[c][a];
      out.resize(n);
      if (!gaussian) {
        centralDifference(g, velocity[c], a, mask, out);
        continue;
      }
      // Derivative along a, smoothing along the other two axes.
      const int b = (a + 1) % 3, d = (a + 2) % 3;
      convolveAlongAxis(g, velocity[c], a, kernels.second, tmpA);
      convolveAlongAxis(g, tmpA, b, kernels.first, tmpB);
      convolveAlongAxis(g, tmpB, d, kernels.first, out);
    }
  }
  const Eigen::Matrix3d toPatient = perStepToPatient(g);
  GradientField field;
  for (auto& component : field.components) component.resize(n);
  parallelFor(0, n, [&](std::size_t v) {
    Eigen::Matrix3d perStep;
    for (int c = 0; c < 3; ++c) {
      for (int a = 0; a < 3; ++a) perStep(c, a) = voxelDerivative[c][a][v];
    }
    const Eigen::Matrix3d j = perStep * toPatient;
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col)
        field.components[3 * r + col][v] = static_cast<float>(j(r, col));
    }
  });
  return field;
}

}  // namespace flowlens::analysis
