#pragma once
// Internal: 1D convolution along one voxel axis and Gaussian kernels, shared by the Gaussian
// derivatives and the Gaussian smoothing.

#include <utility>
#include <vector>

#include "flowlens/core/Geometry.h"
#include "flowlens/core/VoxelArray.h"

namespace flowlens::analysis::detail {

// out = in correlated with `kernel` (half-width r = size / 2, offsets -r..r) along `axis`,
// borders clamped (the edge value repeats).
void convolveAlongAxis(const VolumeGeometry& g, const FloatVolume& in, int axis,
                       const std::vector<double>& kernel, FloatVolume& out);

// Gaussian (sum 1) and Gaussian-derivative (first moment 1, so that it reproduces the slope of a
// linear function exactly) kernels of standard deviation `sigma` voxels, truncated at 3 sigma.
std::pair<std::vector<double>, std::vector<double>> gaussianKernels(double sigma);

}  // namespace flowlens::analysis::detail
