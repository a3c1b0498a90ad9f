#include "flowlens/core/FlowSeries.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flowlens/core/ParallelFor.h"

namespace flowlens {

void FlowSeries::allocate(const VolumeGeometry& grid, std::size_t frames, bool zeroed) {
  geometry = grid;
  const std::size_t n = grid.voxelCount();
  triggerTimesMs.assign(frames, 0.0);
  magnitude.assign(frames, {});
  velocityCmS.assign(frames, {});
  std::vector<FloatVolume*> volumes;
  for (std::size_t f = 0; f < frames; ++f) {
    for (FloatVolume* volume :
         {&magnitude[f], &velocityCmS[f][0], &velocityCmS[f][1], &velocityCmS[f][2]}) {
      volume->resize(n);  // default-initialised: nothing touched yet
      volumes.push_back(volume);
    }
  }
  // The first touch, in parallel: hundreds of MB for a whole study.
  parallelFor(0, volumes.size(), [&](std::size_t i) {
    FloatVolume& v = *volumes[i];
    if (zeroed) {
      std::fill(v.begin(), v.end(), 0.0f);
    } else {
      prefaultVoxelMemory(v.data(), v.size() * sizeof(float));
    }
  });
}

double FlowSeries::phaseQuantisationStepCmS() const {
  double smallestVenc = 1e300;
  for (const auto& axis : encoding) smallestVenc = std::min(smallestVenc, axis.vencCmS);
  return smallestVenc / 2048.0;
}

double FlowSeries::phaseQuantisationNoiseCmS() const {
  return phaseQuantisationStepCmS() / std::sqrt(12.0);
}

void FlowSeries::checkConsistent() const {
  const std::size_t n = geometry.voxelCount();
  if (magnitude.size() != frameCount() || velocityCmS.size() != frameCount()) {
    throw std::logic_error("FlowSeries: frame count differs between trigger times and data");
  }
  for (std::size_t f = 0; f < frameCount(); ++f) {
    if (magnitude[f].size() != n) {
      throw std::logic_error("FlowSeries: magnitude frame " + std::to_string(f) +
                             " has wrong size");
    }
    for (const auto& component : velocityCmS[f]) {
      if (component.size() != n) {
        throw std::logic_error("FlowSeries: velocity frame " + std::to_string(f) +
                               " has wrong size");
      }
    }
  }
}

}  // namespace flowlens
