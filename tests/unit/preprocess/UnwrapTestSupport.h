#pragma once
// Scoring phase unwrapping against a phantom's ground truth.

#include <cmath>
#include <string>

#include "TestSupport.h"
#include "flowlens/preprocess/PhaseUnwrapping.h"

namespace flowlens::test {

// A phantom at about 2 mm voxels (enough for the vessel's velocity profile: below one VENC of
// change per voxel at v_peak = 2 VENC), 16 frames, sized to hold the whole vessel.
inline SmallStudySpec unwrapSpec(const std::string& shape, double ratio, double snr) {
  SmallStudySpec spec;
  spec.shape = shape;
  spec.frames = 16;
  spec.snr = snr;
  spec.peakCmS = ratio * spec.vencCmS;
  spec.spacingMm = {2.0, 2.0, 2.2};
  spec.size = shape == "aorta" ? std::array<int, 3>{52, 72, 14} : std::array<int, 3>{36, 64, 14};
  spec.seed = 11;
  return spec;
}

struct UnwrapScore {
  std::size_t wrappedInLumen = 0;    // voxel components whose true wrap count is not 0
  std::size_t correctedInLumen = 0;  // ... and whose estimated count equals it
  std::size_t madeWrong = 0;         // anywhere: true count 0, estimated count not 0
  double correctedFraction() const {
    return wrappedInLumen ? static_cast<double>(correctedInLumen) / static_cast<double>(wrappedInLumen) : 1.0;
  }
};

// True wrap count per voxel component: the measured phase plus 2 pi n is nearest to the
// noiseless encoded phase.
inline UnwrapScore scoreUnwrap(const phantom::SimulatedAcquisition& acq,
                               const preprocess::UnwrapResult& result) {
  UnwrapScore score;
  for (std::size_t f = 0; f < acq.triggerTimesMs.size(); ++f) {
    for (int e = 0; e < 3; ++e) {
      const auto& axis = acq.encoding[e];
      for (std::size_t v = 0; v < acq.geometry.voxelCount(); ++v) {
        const Eigen::Vector3d truth(acq.trueVelocityCmS[f][0][v] + acq.backgroundVelocityCmS[0][v],
                                    acq.trueVelocityCmS[f][1][v] + acq.backgroundVelocityCmS[1][v],
                                    acq.trueVelocityCmS[f][2][v] + acq.backgroundVelocityCmS[2][v]);
        const double measured = acq.encodedVelocityCmS[f][e][v] / axis.vencCmS;
        const long trueCount = std::lround((axis.directionLps.dot(truth) / axis.vencCmS - measured) / 2.0);
        const long estimated = result.wrapCount[f][e][v];
        const bool lumen = acq.tissueClass[v] == static_cast<std::uint8_t>(phantom::TissueClass::Blood);
        if (trueCount != 0 && lumen) {
          ++score.wrappedInLumen;
          score.correctedInLumen += estimated == trueCount;
        }
        score.madeWrong += trueCount == 0 && estimated != 0;
      }
    }
  }
  return score;
}

}  // namespace flowlens::test
