#pragma once
// Spatial Gaussian smoothing of a 4D flow study, and the sigma that changes the data as much as a
// given filter (thesis 4.3: POD and Gaussian smoothing are compared at equal change(t), Eq. 11).

#include <cstdint>
#include <vector>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::analysis {

// Every frame and velocity component convolved with a 3D Gaussian of `sigmaVoxels` standard
// deviation along each voxel axis (truncated at 3 sigma, borders clamped). Magnitude unchanged.
// Throws InputError unless 0 < sigma <= 10.
FlowSeries gaussianSmooth(const FlowSeries& series, double sigmaVoxels);

struct MatchedSmoothing {
  double sigmaVoxels = 0.0;
  double totalChangeCmS = 0.0;  // sqrt(sum over frames of change(t)^2) reached
  FlowSeries smoothed;
};

// The Gaussian smoothing whose total change sqrt(sum_t change(t)^2), measured over `mask`
// (null: all voxels), equals `targetTotalChangeCmS` within 0.5 %, found on sigma in (0, 10]
// voxels by doubling from 0.5 and then regula falsi (the change grows monotonically with
// sigma). Throws InputError when even sigma = 10 changes the data less than the target.
MatchedSmoothing gaussianSmoothMatchedTo(const FlowSeries& series, double targetTotalChangeCmS,
                                         const std::vector<std::uint8_t>* mask = nullptr);

// sqrt(sum over frames of change(t)^2), the one number both filters are matched on.
double totalChange(const std::vector<double>& changePerFrame);

}  // namespace flowlens::analysis
