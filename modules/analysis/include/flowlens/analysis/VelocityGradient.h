#pragma once
// The velocity gradient tensor J_ij = d v_i / d x_j in 1/s, in patient axes (L, P, S), from
// velocity in cm/s on a grid in mm (anisotropic spacing and oblique directions handled).

#include <array>
#include <cstdint>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/SeparableFilter.h"  // gaussianKernelRadiusVoxels

namespace flowlens::analysis {

enum class DerivativeMethod {
  CentralDifference,   // second order; one-sided at the grid border and the mask border
  GaussianDerivative,  // convolution with Gaussian derivative kernels, sigma in voxels
};

struct GradientOptions {
  DerivativeMethod method = DerivativeMethod::CentralDifference;
  double sigmaVoxels = 1.0;  // Gaussian derivative: standard deviation, truncated at 3 sigma
};

// J for every voxel of one frame: component (i, j) is components[3 * i + j], i = velocity
// component (L, P, S), j = derivative direction (L, P, S). 1/s.
struct GradientField {
  std::array<FloatVolume, 9> components;
  Eigen::Matrix3d at(std::size_t voxel) const;
};

// How far the derivative reaches on each side, in voxels: 1 for central differences, the
// Gaussian kernels' half-width otherwise.
int gradientReachVoxels(const GradientOptions& options);

// How many voxel layers along the grid's border have a gradient noise more than `tolerance` times
// the interior's (white velocity noise, after a Gaussian smoothing of `smoothingSigmaVoxels` when
// positive): the kernels' reach past the border repeats the edge voxel (Gaussian sigma 1 voxel:
// 2 layers, up to 1.4x; central differences: at least 1 layer, where the one-sided difference is
// 2x as noisy).
int noisyBorderLayers(const GradientOptions& options, double smoothingSigmaVoxels = 0.0,
                      double tolerance = 1.1);

// J at one voxel by central differences (one-sided at the grid's border), as velocityGradient's
// CentralDifference without a mask gives it there, without computing the whole field.
Eigen::Matrix3d centralDifferenceGradientAt(const VolumeGeometry& grid,
                                            const std::array<FloatVolume, 3>& velocity,
                                            const std::array<int, 3>& ijk);

// `velocity` holds the L, P, S components of one frame (cm/s). `mask` (optional, per voxel):
// central differences never reach across its border. Throws InputError on a bad sigma.
GradientField velocityGradient(const VolumeGeometry& grid,
                               const std::array<FloatVolume, 3>& velocity,
                               const GradientOptions& options = {},
                               const std::vector<std::uint8_t>* mask = nullptr);

}  // namespace flowlens::analysis
