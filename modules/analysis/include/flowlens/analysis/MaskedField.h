#pragma once
// A scalar field per frame that is 0 outside a mask, stored at the mask's voxels only.
// A vortex criterion lives in the vessel, a few per cent of the field of view: dense, the two
// criteria would cost half as much memory as the study's velocity.

#include <cstdint>
#include <memory>
#include <vector>

#include "flowlens/core/VoxelArray.h"

namespace flowlens::analysis {

class MaskedField {
 public:
  MaskedField() = default;
  explicit MaskedField(const std::vector<std::uint8_t>& mask);

  // Appends a frame: its values at the mask's voxels.
  void addFrame(const FloatVolume& dense);
  std::size_t frameCount() const { return values_.size(); }
  // The frame on the whole grid, 0 outside the mask.
  FloatVolume dense(std::size_t frame) const;
  // The frame's values at the mask's voxels, in ascending voxel order.
  const FloatVolume& values(std::size_t frame) const { return values_[frame]; }
  // The value at one voxel of the grid (0 outside the mask).
  float at(std::size_t frame, std::size_t voxel) const;
  // `other` (a mask on the whole grid) at this field's voxels, in the order of values().
  std::vector<std::uint8_t> atVoxels(const std::vector<std::uint8_t>& other) const;

 private:
  std::shared_ptr<const std::vector<std::size_t>> voxels_;
  std::size_t gridVoxels_ = 0;
  std::vector<FloatVolume> values_;
};

}  // namespace flowlens::analysis
