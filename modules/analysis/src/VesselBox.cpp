#include "flowlens/analysis/VesselBox.h"

#include <algorithm>

#include "flowlens/core/Error.h"

namespace flowlens::analysis {

VesselBox::VesselBox(const VolumeGeometry& g, const std::vector<std::uint8_t>& vessel,
                     const analysis::GradientOptions& derivative)
    : full_(g) {
  const int reach = analysis::gradientReachVoxels(derivative);
  std::array<int, 3> lo = g.size, hi = {-1, -1, -1};
  for (std::size_t v = 0; v < vessel.size(); ++v) {
    if (!vessel[v]) continue;
    const auto ijk = g.ijkOf(v);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], ijk[a]);
      hi[a] = std::max(hi[a], ijk[a]);
    }
  }
  if (hi[0] < 0) throw InputError("vortex detection: the vessel mask is empty");
  for (int a = 0; a < 3; ++a) {
    lo_[a] = std::max(0, lo[a] - reach);
    box_.size[a] = std::min(g.size[a] - 1, hi[a] + reach) - lo_[a] + 1;
  }
  box_.spacingMm = g.spacingMm;
  box_.direction = g.direction;
  box_.originLps = g.lpsFromIjk(Eigen::Vector3d(lo_[0], lo_[1], lo_[2]));
  vessel_ = crop(vessel);
}

FloatVolume VesselBox::uncrop(const FloatVolume& inBox) const {
  FloatVolume out(full_.voxelCount(), 0.0f);
  for (int k = 0; k < box_.size[2]; ++k)
    for (int j = 0; j < box_.size[1]; ++j)
      for (int i = 0; i < box_.size[0]; ++i)
        out[full_.linearIndex(i + lo_[0], j + lo_[1], k + lo_[2])] =
            inBox[box_.linearIndex(i, j, k)];
  return out;
}

analysis::GradientField VesselBox::gradient(const std::array<FloatVolume, 3>& velocity,
                                            const analysis::GradientOptions& options) const {
  std::array<FloatVolume, 3> inside;
  for (int c = 0; c < 3; ++c) {
    inside[c] = crop(velocity[c]);
    for (std::size_t v = 0; v < vessel_.size(); ++v)
      if (!vessel_[v]) inside[c][v] = 0.0f;
  }
  return analysis::velocityGradient(box_, inside, options, &vessel_);
}

}  // namespace flowlens::analysis
