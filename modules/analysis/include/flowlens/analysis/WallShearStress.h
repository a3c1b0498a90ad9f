#pragma once
// Wall shear stress on a vessel wall from the velocity profile along the wall's inward normal,
// with no slip at the wall, and what a cycle of it adds up to: the time-averaged WSS and the
// oscillatory shear index. docs/methods/wall-shear-stress.md has the method, its sources and its
// accuracy on analytic tubes.

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "flowlens/analysis/BloodProperties.h"
#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Progress.h"
#include "flowlens/core/TriangleMesh.h"

namespace flowlens::analysis {

struct WallShearParameters {
  // How deep into the lumen the velocity profile is fitted, in the grid's smallest voxel spacing:
  // u(d) = a d + b d^2 (d: depth from the wall, no slip at d = 0) is fitted to the tangential
  // velocity of the lumen's voxels up to this depth along the inward normal (and a voxel and a
  // half across it). Deeper is steadier against noise and against a wall placed a little inside
  // the lumen, shallower follows a thin boundary layer (docs/methods/wall-shear-stress.md).
  double profileDepthVoxels = 2.0;
  // How far outside the segmented wall the no-slip wall may lie, in voxels (and half as far
  // inside): where the profile averaged over the frames fits best, the voxels beyond it counted
  // as still. A mask that left out the slow layer at the wall puts the wall inside the lumen; 0
  // keeps no slip at the segmented wall.
  double wallSearchVoxels = 1.0;
  bool operator==(const WallShearParameters&) const = default;
};

// At each vertex of `wall` (its normals pointing out of the lumen), the wall shear stress of one
// frame: blood's viscosity times the slope at the wall of the fitted profile, a vector tangent to
// the wall along the near-wall flow, Pa, LPS. NaN where there is no profile to fit: within a voxel
// and a half of the grid's faces (where the wall is capped), or with fewer than 3 samples in the
// grid and the lumen (`lumen`, one byte per voxel, stops the profile where it leaves the vessel;
// null: the profile goes to its full depth). Throws InputError for a frame out of range, a mesh
// without a normal per point or parameters out of range.
std::vector<Eigen::Vector3f> wallShearStressPa(const FlowSeries& series, const TriangleMesh& wall,
                                               const std::vector<std::uint8_t>& lumen,
                                               std::size_t frame,
                                               const WallShearParameters& parameters = {},
                                               const BloodProperties& blood = {});

// The wall shear stress of every frame and its cycle summaries at each vertex (NaN where any
// frame has none). The frames must cover one cycle evenly (as a 4D flow scan's do).
struct WallShear {
  std::vector<std::vector<Eigen::Vector3f>> perFramePa;  // [frame][vertex]
  std::vector<float> timeAveragedPa;  // TAWSS: the mean over the frames of |WSS|, Pa
  // OSI: (1 - |mean of WSS| / mean of |WSS|) / 2, from 0 (one direction all cycle) to 0.5 (as
  // long forwards as backwards); 0 where the wall has no shear at all.
  std::vector<float> oscillatoryShearIndex;
};
WallShear wallShear(const FlowSeries& series, const TriangleMesh& wall,
                    const std::vector<std::uint8_t>& lumen,
                    const WallShearParameters& parameters = {}, const BloodProperties& blood = {},
                    const Progress& progress = {});

}  // namespace flowlens::analysis
