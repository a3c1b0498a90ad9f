#pragma once
// The true vortices of a phantom, and how far a detection is from them (issue 12). The truth is
// lambda2 of the phantom's own velocity gradient (central differences of the analytic field over
// 1e-3 mm, so exact to about 1e-6 of it), computed here without the analysis module's code.

#include <cstdint>
#include <vector>

#include "flowlens/core/Geometry.h"
#include "flowlens/core/VoxelArray.h"
#include "flowlens/phantom/FlowPhantom.h"

namespace flowlens::phantom {

// The velocity gradient J_ij = d v_i / d x_j of the phantom at a point (LPS), in 1/s.
Eigen::Matrix3d trueVelocityGradient(const FlowPhantom& phantom, const Eigen::Vector3d& lps,
                                     double phase);

// lambda2 (the middle eigenvalue of S^2 + W^2, 1/s^2) of the true gradient at every voxel centre
// inside the lumen, 0 elsewhere.
FloatVolume trueLambda2(const FlowPhantom& phantom, const VolumeGeometry& grid, double phase);

// Per frame (phases f / frames), the true vortex: lumen voxels whose true lambda2 lies below
// `fraction` of the cycle's most negative lambda2. A frame without a vortex has none (the level is
// the cycle's, not the frame's). `fraction` in (0, 1).
std::vector<std::vector<std::uint8_t>> trueVortexMasks(const FlowPhantom& phantom,
                                                       const VolumeGeometry& grid,
                                                       std::size_t frames, double fraction);

// The truth per vortex (FlowPhantom::vortexComponents): per vortex and frame, the lumen voxels
// whose lambda2 of that vortex alone lies below `fraction` of its own cycle's most negative;
// for a phantom without components, one vortex: trueVortexMasks.
std::vector<std::vector<std::vector<std::uint8_t>>> trueVortexMasksPerVortex(
    const FlowPhantom& phantom, const VolumeGeometry& grid, std::size_t frames, double fraction);

struct VortexDetectionScore {
  std::size_t trueVoxels = 0;
  std::size_t detectedVoxels = 0;
  std::size_t recalled = 0;   // true voxels detected
  std::size_t confirmed = 0;  // detected voxels within one voxel (26-neighbourhood) of a true one
  std::size_t falseRegions = 0;  // 26-connected detected regions with no confirmed voxel
  double recall() const {
    return trueVoxels ? static_cast<double>(recalled) / static_cast<double>(trueVoxels) : 1.0;
  }
  double precision() const {
    return detectedVoxels ? static_cast<double>(confirmed) / static_cast<double>(detectedVoxels)
                          : 1.0;
  }
};

// One frame's detection against its truth (both masks on `grid`).
VortexDetectionScore scoreVortexDetection(const VolumeGeometry& grid,
                                          const std::vector<std::uint8_t>& truth,
                                          const std::vector<std::uint8_t>& detected);

}  // namespace flowlens::phantom
