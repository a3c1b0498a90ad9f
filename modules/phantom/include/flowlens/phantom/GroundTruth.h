#pragma once
// What a perfect importer would return for a simulated acquisition, and how far a phase
// unwrapping result is from the truth.

#include <array>
#include <cstdint>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/phantom/MrForwardModel.h"

namespace flowlens::phantom {

// Measured magnitude and velocity (cm/s along LPS) of the acquisition, without DICOM
// quantisation.
FlowSeries measuredSeries(const SimulatedAcquisition& acquisition);

// The true wrap count of a voxel component: the measured phase plus 2 pi n is nearest to the
// noiseless encoded phase (velocity plus background). [frame][encoding axis][voxel].
std::vector<std::array<std::vector<std::int8_t>, 3>> trueWrapCounts(
    const SimulatedAcquisition& acquisition);

struct UnwrapScore {
  std::size_t wrappedInLumen = 0;    // voxel components with a true wrap count other than 0
  std::size_t correctedInLumen = 0;  // ... whose estimated count equals it
  std::size_t madeWrong = 0;         // anywhere: true count 0, estimated count not 0
  double correctedFraction() const {
    return wrappedInLumen
               ? static_cast<double>(correctedInLumen) / static_cast<double>(wrappedInLumen)
               : 1.0;
  }
};

UnwrapScore scoreUnwrap(
    const SimulatedAcquisition& acquisition,
    const std::vector<std::array<std::vector<std::int8_t>, 3>>& estimatedCounts);

}  // namespace flowlens::phantom
