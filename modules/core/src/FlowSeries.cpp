#include "flowlens/core/FlowSeries.h"

#include <stdexcept>

namespace flowlens {

void FlowSeries::allocate(const VolumeGeometry& grid, std::size_t frames) {
  geometry = grid;
  const std::size_t n = grid.voxelCount();
  triggerTimesMs.assign(frames, 0.0);
  magnitude.assign(frames, std::vector<float>(n, 0.0f));
  velocityCmS.assign(frames, {});
  for (auto& frame : velocityCmS) {
    for (auto& component : frame) {
      component.assign(n, 0.0f);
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
      throw std::logic_error("FlowSeries: magnitude frame " + std::to_string(f) + " has wrong size");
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
