#pragma once
// Vortex regions: the connected voxel sets where a vortex criterion passes a level, within the
// vessel mask, per frame; their volume and strength, and their persistence over the cycle.

#include <cstdint>
#include <string>
#include <vector>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::analysis {

// Which side of the level is a vortex: lambda2 below a negative level, residual vorticity (or Q,
// vorticity magnitude) above a positive one.
enum class VortexSide { Below, Above };

struct VortexRegion {
  int label = 0;  // 1-based within its frame; the label volume holds it
  int track = 0;  // 1-based over the study: regions linked by overlap in consecutive frames
  std::size_t voxels = 0;
  double volumeMl = 0.0;
  double meanValue = 0.0;     // mean criterion in the region (1/s^2 for lambda2, 1/s for RV)
  double extremeValue = 0.0;  // the strongest (lowest for Below, highest for Above)
  Eigen::Vector3d centroidLps = Eigen::Vector3d::Zero();  // mm
};

// The region label of each voxel in a region, the others 0. Sparse (the voxels of the regions,
// ascending): a label per voxel and frame would cost as much memory as a velocity component.
class RegionLabels {
 public:
  // Appends a voxel's label; voxels must come in ascending order.
  void add(std::size_t voxel, std::int32_t label);
  std::int32_t at(std::size_t voxel) const;  // 0: in no region
  // 1 where a voxel is in a region, for a grid of `voxelCount` voxels.
  std::vector<std::uint8_t> mask(std::size_t voxelCount) const;
  const std::vector<std::size_t>& voxels() const { return voxels_; }
  const std::vector<std::int32_t>& labels() const { return labels_; }

 private:
  std::vector<std::size_t> voxels_;
  std::vector<std::int32_t> labels_;
};

struct FrameVortexRegions {
  RegionLabels labels;
  std::vector<VortexRegion> regions;  // by decreasing volume
  double vortexVolumeMl = 0.0;        // all regions together
};

// The voxels of `mask` where `values` is on `side` of `level`, split into 26-connected regions;
// regions smaller than `minVoxels` are dropped. Throws InputError on mismatched sizes.
FrameVortexRegions vortexRegions(const VolumeGeometry& grid, const FloatVolume& values,
                                 const std::vector<std::uint8_t>& mask, double level,
                                 VortexSide side, std::size_t minVoxels = 1);

struct VortexTrack {
  int track = 0;
  std::vector<int> frames;  // the frames the track appears in, ascending
  double maxVolumeMl = 0.0;
};

// Links regions of consecutive frames (and the last with the first: the cardiac cycle is
// periodic) that share at least one voxel; a track is a connected group of linked regions, so a
// split or a merge keeps one track. Sets VortexRegion::track and returns the tracks by
// decreasing persistence (number of frames), then volume.
std::vector<VortexTrack> trackVortexRegions(std::vector<FrameVortexRegions>& frames,
                                            bool periodic = true);

}  // namespace flowlens::analysis
