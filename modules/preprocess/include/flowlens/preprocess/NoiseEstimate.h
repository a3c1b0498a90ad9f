#pragma once
// What the magnitude says about noise: per-voxel temporal statistics and the noise level of the
// complex images, estimated from voxels that contain only noise.

#include <vector>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::preprocess {

struct MagnitudeStatistics {
  std::vector<float> mean;       // over frames, per voxel
  std::vector<float> deviation;  // standard deviation over frames, per voxel
  double percentile99 = 0.0;     // of the mean
  // Noise standard deviation of each complex image's real (or imaginary) part, in magnitude
  // units; 0 when the field of view holds too little air to tell (fewer than 1000 voxels).
  // Noise-only voxels are Rayleigh: mean / deviation = sqrt(pi / (4 - pi)) = 1.91 and
  // mean = 1.2533 sigma; sigma is the median mean of the voxels that look like that / 1.2533.
  double noiseSigma = 0.0;
};

MagnitudeStatistics magnitudeStatistics(const FlowSeries& series);

}  // namespace flowlens::preprocess
