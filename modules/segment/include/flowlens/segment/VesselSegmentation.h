#pragma once
// Approximate vessel segmentation from the phase-contrast angiogram (thesis 4.1.2, Eq. 5).

#include <cstdint>
#include <string>
#include <vector>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::segment {

enum class PcmraVariant {
  MagnitudeWeighted,       // Eq. 5: sqrt((1/N) sum_t m(t)^2 |v(t)|^2)
  PseudoComplexDifference  // (1/N) sum_t m(t) sin(pi min(|v(t)|, VENC) / (2 VENC))
};
// PCMRA per voxel (scanner magnitude units times cm/s for Eq. 5; magnitude units otherwise).
FloatVolume pcmra(const FlowSeries& series, PcmraVariant variant = PcmraVariant::MagnitudeWeighted);

enum class ThresholdMethod {
  AboveNoise,     // parameter (default 1.4) times the PCMRA that phase noise alone gives static
                  // tissue: sqrt(6) VENC sigma / pi for Eq. 5 (independent of the magnitude),
                  // 1.128 sigma for the pseudo-complex difference; sigma from the air, or
                  // without air from the tissue's magnitude over time (preprocess/NoiseEstimate.h);
                  // Otsu only when neither can measure it
  Otsu,           // Otsu over a 256-bin histogram of the voxels with signal
  FractionOfMax,  // parameter: fraction of the maximum (0..1)
  Percentile      // parameter: percentile (0..100)
};
// Otsu, FractionOfMax and Percentile over `values` (AboveNoise needs the study: see
// segmentVessels).
double threshold(const FloatVolume& values, ThresholdMethod method, double parameter = 0.0);

struct SegmentationOptions {
  PcmraVariant variant = PcmraVariant::MagnitudeWeighted;
  ThresholdMethod method = ThresholdMethod::AboveNoise;
  double parameter = 1.4;  // AboveNoise: factor; FractionOfMax: fraction; Percentile: 0..100
  int keepComponents = 1;  // largest connected components kept (26-connectivity)
  bool fillHoles = true;
  int closingRadiusVoxels = 1;  // morphological closing with a ball; 0 = none
};

struct Segmentation {
  FloatVolume pcmra;
  double threshold = 0.0;
  ThresholdMethod methodUsed = ThresholdMethod::AboveNoise;  // Otsu when AboveNoise had no noise
  double noiseSigma = 0.0;         // of the complex images, magnitude units; 0: not measured
  std::string noiseSource;         // preprocess::noiseSourceName
  std::vector<std::uint8_t> mask;  // 1 = vessel
  std::size_t voxels = 0;
};

// Threshold, largest components, hole filling and closing (ITK). Throws InputError when the
// threshold selects nothing.
Segmentation segmentVessels(const FlowSeries& series, const SegmentationOptions& options = {});

// Dice coefficient 2 |A and B| / (|A| + |B|) of two masks of equal size.
double dice(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

namespace detail {
std::vector<std::uint8_t> keepLargestComponents(const VolumeGeometry& g,
                                                const std::vector<std::uint8_t>& mask, int count);
std::vector<std::uint8_t> fillHoles(const VolumeGeometry& g, const std::vector<std::uint8_t>& mask);
std::vector<std::uint8_t> close(const VolumeGeometry& g, const std::vector<std::uint8_t>& mask,
                                int radius);
}  // namespace detail

}  // namespace flowlens::segment
