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
  // Coherent flow: the PCMRA vessel grows, by up to three voxel layers, into neighbours with
  // signal whose velocity follows, frame by frame, the mean velocity T(t) of the vessel voxels
  // within two voxels: sum_t v(t) . T(t) / |T| (|T| over all frames and components) past this
  // many of the voxel's velocity noise sigma_v (per component and frame, from the magnitude noise
  // and the voxel's magnitude, at least the phase quantisation's) and past twice the acceptable
  // background offset (0.6 cm/s) times sqrt(frames). Static tissue's noise is independent of T,
  // so there the statistic is a standard normal; a sac's slow or transient flow, which the PCMRA
  // threshold misses, passes. 0 = off.
  double coherentFlowFactor = 3.5;
  // Every connected vessel (26-connectivity) at least this large is kept, each with its own
  // label; smaller pieces are dropped as noise.
  double minVesselVolumeMl = 1.0;
  // Holes in a vessel's cross-section up to this area (mm^2) are vessel: a vortex's slow core,
  // which no angiogram shows, seen in the slices along each grid axis. 0 = off.
  double sliceHoleMaxAreaMm2 = 40.0;
  bool fillHoles = true;
  int closingRadiusVoxels = 1;  // morphological closing with a ball; 0 = none
};

struct Vessel {
  int label = 0;  // 1 = the largest
  std::size_t voxels = 0;
  double volumeMl = 0.0;
  Eigen::Vector3d centroidLps = Eigen::Vector3d::Zero();  // mm
};

// What the last clean-up of the mask removed, so that it holds only blood (voxels, in order).
struct MaskCleanUp {
  std::size_t airLevelVoxels = 0;  // time-averaged magnitude at the air's noise level or below
  std::size_t edgeVoxels = 0;      // on the grid's border with no vessel voxel inward of them
  std::size_t speckVoxels = 0;     // in face-connected pieces below the minimum vessel volume
};

struct Segmentation {
  FloatVolume pcmra;
  double threshold = 0.0;
  ThresholdMethod methodUsed = ThresholdMethod::AboveNoise;  // Otsu when AboveNoise had no noise
  double noiseSigma = 0.0;           // of the complex images, magnitude units; 0: not measured
  std::string noiseSource;           // preprocess::noiseSourceName
  std::vector<std::uint8_t> mask;    // 1 = vessel
  std::vector<std::int32_t> labels;  // per voxel: its vessel's label, 0 outside
  std::vector<Vessel> vessels;       // by decreasing size
  std::size_t voxels = 0;
  std::size_t coherentFlowOnlyVoxels = 0;  // candidates the PCMRA threshold alone would miss
  MaskCleanUp cleanUp;
};

// PCMRA threshold or coherent flow, closing, the vessels above the size limit, hole filling
// (ITK), then the clean-up (MaskCleanUp): no voxel without signal, none on the grid's border
// unless the vessel runs out of the field of view there, no speck. Throws InputError when
// nothing is selected.
Segmentation segmentVessels(const FlowSeries& series, const SegmentationOptions& options = {});

// Dice coefficient 2 |A and B| / (|A| + |B|) of two masks of equal size.
double dice(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

namespace detail {
// Connected components (26-connected, or face-connected only) of at least `minVoxels`,
// labelled 1, 2, ... by decreasing size; 0 elsewhere.
std::vector<std::int32_t> labelComponents(const VolumeGeometry& g,
                                          const std::vector<std::uint8_t>& mask,
                                          std::size_t minVoxels, bool fullyConnected = true);
std::vector<std::uint8_t> fillHoles(const VolumeGeometry& g, const std::vector<std::uint8_t>& mask);
// Holes of at most `maxAreaMm2` in the 2D slices along each grid axis (background pieces,
// 4-connected, that do not reach the slice's edge), filled.
std::vector<std::uint8_t> fillSmallSliceHoles(const VolumeGeometry& g,
                                              const std::vector<std::uint8_t>& mask,
                                              double maxAreaMm2);
std::vector<std::uint8_t> close(const VolumeGeometry& g, const std::vector<std::uint8_t>& mask,
                                int radius);
}  // namespace detail

}  // namespace flowlens::segment
