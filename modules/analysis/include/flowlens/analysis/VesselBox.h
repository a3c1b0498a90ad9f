#pragma once
// The box around the vessel, widened by the derivative's reach, where the vortex
// criteria are computed (on the demo study a fifth of the grid). Velocity outside the vessel is
// taken as 0 (the no-slip wall: the Gaussian derivative reaches a few voxels past the mask, and
// there air's random phase, up to a VENC, or any other junk would enter the criteria), so the
// box's border changes nothing.

#include <array>
#include <cstdint>
#include <vector>

#include "flowlens/analysis/VelocityGradient.h"

namespace flowlens::analysis {

class VesselBox {
 public:
  // Throws InputError when the vessel mask is empty.
  VesselBox(const VolumeGeometry& grid, const std::vector<std::uint8_t>& vessel,
            const analysis::GradientOptions& derivative);
  const VolumeGeometry& grid() const { return box_; }
  const std::vector<std::uint8_t>& vessel() const { return vessel_; }  // on the box

  // A whole-grid volume cut to the box, and a box volume put back (0 outside the box).
  template <typename Volume>
  Volume crop(const Volume& full) const {
    Volume out(box_.voxelCount());
    for (int k = 0; k < box_.size[2]; ++k)
      for (int j = 0; j < box_.size[1]; ++j)
        for (int i = 0; i < box_.size[0]; ++i)
          out[box_.linearIndex(i, j, k)] =
              full[full_.linearIndex(i + lo_[0], j + lo_[1], k + lo_[2])];
    return out;
  }
  FloatVolume uncrop(const FloatVolume& inBox) const;

  // The velocity gradient (1/s) of one frame in the box, the velocity 0 outside the vessel.
  analysis::GradientField gradient(const std::array<FloatVolume, 3>& velocity,
                                   const analysis::GradientOptions& options) const;

 private:
  VolumeGeometry full_, box_;
  std::array<int, 3> lo_{};
  std::vector<std::uint8_t> vessel_;
};

}  // namespace flowlens::analysis
