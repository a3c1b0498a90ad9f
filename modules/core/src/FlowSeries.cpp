#include "flowlens/core/FlowSeries.h"

#include <stdexcept>

namespace flowlens {

void FlowSeries::allocate(const VolumeGeometry& grid, std::size_t frames, bool zeroed) {
  geometry = grid;
  const std::size_t n = grid.voxelCount();
  triggerTimesMs.assign(frames, 0.0);
  magnitude.assign(frames, {});
  velocityCmS.assign(frames, {});
  for (std::size_t f = 0; f < frames; ++f) {
    for (FloatVolume* volume :
         {&magnitude[f], &velocityCmS[f][0], &velocityCmS[f][1], &velocityCmS[f][2]}) {
      if (zeroed) {
        volume->assign(n, 0.0f);
      } else {
        volume->resize(n);
      }
    }
  }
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
