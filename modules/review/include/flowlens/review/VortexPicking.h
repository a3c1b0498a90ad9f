#pragma once
// Picking a vortex in the 3D view, and what a selection lights up: the vortex track a ray first
// meets, that track's voxels in a frame (so a selection follows its vortex through the cycle),
// and the surface around a set of voxels for the 3D view.

#include <Eigen/Dense>

#include "flowlens/analysis/VortexRegions.h"
#include "flowlens/core/Geometry.h"
#include "flowlens/core/TriangleMesh.h"
#include "flowlens/review/DegreeOfInterest.h"

namespace flowlens::review {

// The track (1-based, VortexRegion::track) of the first region voxel, nearest voxel, along the
// ray from `originLps` along `directionLps` (mm), sampled every quarter voxel inside the grid;
// 0 when the ray meets no region.
int pickVortexTrack(const VolumeGeometry& grid, const analysis::FrameVortexRegions& regions,
                    const Eigen::Vector3d& originLps, const Eigen::Vector3d& directionLps);

// The voxels of `track`'s regions in frame `frame` (weight 1); empty when the track is not there.
DegreeOfInterest trackVoxels(const analysis::FrameVortexRegions& regions, std::size_t frame,
                             int track);

// The closed surface around `voxels` (LPS mm, lightly smoothed); empty for no voxels.
TriangleMesh voxelSetSurface(const VolumeGeometry& grid, const std::vector<std::uint32_t>& voxels);

}  // namespace flowlens::review
