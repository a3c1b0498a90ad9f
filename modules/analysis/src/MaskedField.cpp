#include "flowlens/analysis/MaskedField.h"

#include <algorithm>

namespace flowlens::analysis {

MaskedField::MaskedField(const std::vector<std::uint8_t>& mask) : gridVoxels_(mask.size()) {
  auto voxels = std::make_shared<std::vector<std::size_t>>();
  for (std::size_t v = 0; v < mask.size(); ++v)
    if (mask[v]) voxels->push_back(v);
  voxels_ = std::move(voxels);
}

void MaskedField::addFrame(const FloatVolume& dense) {
  FloatVolume values(voxels_->size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = dense[(*voxels_)[i]];
  values_.push_back(std::move(values));
}

FloatVolume MaskedField::dense(std::size_t frame) const {
  FloatVolume out(gridVoxels_, 0.0f);
  const FloatVolume& values = values_[frame];
  for (std::size_t i = 0; i < values.size(); ++i) out[(*voxels_)[i]] = values[i];
  return out;
}

std::vector<std::uint8_t> MaskedField::atVoxels(const std::vector<std::uint8_t>& other) const {
  std::vector<std::uint8_t> out(voxels_->size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = other[(*voxels_)[i]];
  return out;
}

float MaskedField::at(std::size_t frame, std::size_t voxel) const {
  if (!voxels_) return 0.0f;
  const auto it = std::lower_bound(voxels_->begin(), voxels_->end(), voxel);
  if (it == voxels_->end() || *it != voxel) return 0.0f;
  return values_[frame][static_cast<std::size_t>(it - voxels_->begin())];
}

}  // namespace flowlens::analysis
