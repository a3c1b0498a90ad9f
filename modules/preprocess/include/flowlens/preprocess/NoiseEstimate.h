#pragma once
// What the magnitude says about noise: per-voxel temporal statistics and the noise level of the
// complex images, estimated from voxels that contain only noise.

#include <cstdint>
#include <vector>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::preprocess {

// Where the noise level came from.
enum class NoiseSource {
  Air,                   // voxels whose magnitude over time is Rayleigh (noise only)
  TissueTemporalSpread,  // no air: the spread over time of the magnitude of the brighter voxels
  None,                  // neither: too few voxels of either kind
};
const char* noiseSourceName(NoiseSource source);  // "air", "tissue temporal spread", "none"

struct MagnitudeStatistics {
  std::vector<float> mean;       // over frames, per voxel
  std::vector<float> deviation;  // standard deviation over frames, per voxel
  double percentile99 = 0.0;     // of the mean
  // Noise standard deviation of each complex image's real (or imaginary) part, in magnitude
  // units. From air when at least 1000 voxels look like it: noise-only voxels are Rayleigh,
  // mean / deviation = sqrt(pi / (4 - pi)) = 1.91 and mean = 1.2533 sigma; sigma is the median
  // mean of those voxels / 1.2533. Without air (a field of view filled with tissue), from the
  // brighter half of the voxels (by mean): the median of their deviation over time, corrected for
  // the number of frames, accepted when that half is well above it (median mean > 5 sigma, where
  // the Rician magnitude is Gaussian with deviation sigma). Static tissue is most of them, so
  // flow-related changes of the blood's magnitude do not move the median. 0 when neither holds
  // 1000 voxels (or one frame only).
  double noiseSigma = 0.0;
  NoiseSource noiseSource = NoiseSource::None;
};

MagnitudeStatistics magnitudeStatistics(const FlowSeries& series);

// The velocity noise (cm/s per component) where the magnitude is `magnitude`: sqrt(2) VENC sigma
// / (pi magnitude), VENC the RMS over the encoding axes, sigma the complex images' noise (the
// phase difference of two images, each with phase noise sigma / magnitude).
double velocityNoiseCmS(const FlowSeries& series, double noiseSigma, double magnitude);

// How alike the velocity noise of neighbouring frames is: the correlation at lags 1 and 2 (the
// cycle periodic), pooled over `voxels` and the three components after each voxel's temporal
// mean is taken away. Independent frames give about -1 / frames (the mean's share); a scanner
// that shares k-space lines between frames (view sharing) or interpolates in time gives up to 1.
// Not measured (`voxels` 0, lags 0) with fewer than 3 frames or kMinCorrelationVoxels voxels.
struct FrameNoiseCorrelation {
  double lag1 = 0.0, lag2 = 0.0;
  std::size_t voxels = 0;
};
constexpr std::size_t kMinCorrelationVoxels = 100;
FrameNoiseCorrelation frameNoiseCorrelation(const FlowSeries& series,
                                            const std::vector<std::uint8_t>& voxels);

}  // namespace flowlens::preprocess
