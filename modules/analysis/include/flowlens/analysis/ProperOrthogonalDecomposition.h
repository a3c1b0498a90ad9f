#pragma once
// Snapshot proper orthogonal decomposition of a 4D flow study (thesis 4.3, Eq. 9-11): each frame
// is one snapshot of the 3L velocity values (cm/s), optionally within a mask.

#include <cstdint>
#include <vector>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::analysis {

struct PodOptions {
  const std::vector<std::uint8_t>* mask = nullptr;  // voxels to decompose (null: all)
  // Eq. 9 subtracts the temporal mean and keeps it beside the modes, noise included (1/N of
  // the noise energy). Without it the mean is carried by the first mode and filtered with it:
  // on the thesis' one-mode torus this halves the remaining noise (18.5 % -> 10.2 %).
  bool subtractMean = true;
};

struct Pod {
  bool meanSubtracted = true;
  std::vector<double>
      singularValues;  // descending, cm/s (the square roots of the Gram eigenvalues)
  std::vector<double> energyFraction;  // per mode, summing to 1
  Eigen::MatrixXd rightVectors;        // N x N: column i holds mode i's temporal pattern (unit)
  std::vector<float> mean[3];          // per masked voxel, the temporal mean (when subtracted)
  std::vector<std::size_t> voxels;     // the decomposed voxels
};

// The snapshot method: the N x N Gram matrix of the snapshots, accumulated in double precision,
// and its symmetric eigen decomposition.
Pod computePod(const FlowSeries& series, const PodOptions& options = {});

// Modes kept: the fewest whose energy reaches `fraction` (0..1].
std::size_t modesForEnergy(const Pod& pod, double fraction);
// Modes kept by the Gavish-Donoho optimal hard threshold for noise of known standard deviation
// (cm/s per velocity component, e.g. sqrt(2) VENC / (pi SNR)): singular values above
// lambda*(beta) sqrt(n) sigma, n = 3L, beta = N / n.
std::size_t modesForNoise(const Pod& pod, double noiseSigmaCmS);

// The study rebuilt from the mean (if subtracted) and the first `modes` modes; voxels outside
// the decomposition keep their values.
FlowSeries reconstruct(const FlowSeries& series, const Pod& pod, std::size_t modes);
// The same in `series` itself (no copy of the study); returns change(t) (below) over the voxels
// of `changeMask` (null: all).
std::vector<double> reconstructInPlace(FlowSeries& series, const Pod& pod, std::size_t modes,
                                       const std::vector<std::uint8_t>* changeMask = nullptr);

// change(t) of Eq. 11: per frame, sqrt(sum over voxels of |filtered - original|^2), cm/s, over
// the voxels of `mask` (null: all).
std::vector<double> changePerFrame(const FlowSeries& original, const FlowSeries& filtered,
                                   const std::vector<std::uint8_t>* mask = nullptr);

}  // namespace flowlens::analysis
