#pragma once
// 1D convolution along one voxel axis and Gaussian kernels, for the Gaussian derivatives and
// smoothing of the velocity (analysis) and the smoothing of a mask before its surface is
// contoured (segment).

#include <utility>
#include <vector>

#include "flowlens/core/Geometry.h"
#include "flowlens/core/VoxelArray.h"

namespace flowlens {

// out = in correlated with `kernel` (half-width r = size / 2, offsets -r..r) along `axis`,
// borders clamped (the edge value repeats).
void convolveAlongAxis(const VolumeGeometry& g, const FloatVolume& in, int axis,
                       const std::vector<double>& kernel, FloatVolume& out);

// The half-width of the Gaussian kernels of `sigmaVoxels` (truncated at 3 sigma), in voxels.
int gaussianKernelRadiusVoxels(double sigmaVoxels);

// Gaussian (sum 1) and Gaussian-derivative (first moment 1, so that it reproduces the slope of a
// linear function exactly) kernels of standard deviation `sigma` voxels, truncated at 3 sigma.
std::pair<std::vector<double>, std::vector<double>> gaussianKernels(double sigma);

// `volume` convolved with a 3D Gaussian of `sigmaVoxels` along each voxel axis, in place.
void gaussianBlur(const VolumeGeometry& g, FloatVolume& volume, double sigmaVoxels);

}  // namespace flowlens
