#pragma once
// The vessel wall as a triangle mesh in LPS mm: the mask's indicator smoothed by a Gaussian (so
// that the slices' steps, single-voxel spikes and pits do not make the wall), flying edges at 0.5,
// windowed-sinc smoothing and quadric decimation (VTK). docs/methods/vessel-surface.md has the
// accuracy on analytic tubes.

#include <cstdint>
#include <vector>

#include "flowlens/core/Geometry.h"
#include "flowlens/core/TriangleMesh.h"

namespace flowlens::segment {

struct SurfaceOptions {
  int smoothingIterations = 20;  // windowed sinc; 0 = none
  double passBand = 0.1;         // windowed sinc pass band (0..2, smaller = smoother)
  double decimation = 0.5;       // fraction of triangles removed; 0 = none
  // Sigma of the Gaussian over the mask's indicator, in voxels along each axis; 0 = none
  // (vesselSurface only: isosurfaces of a field are contoured as they are).
  double maskSmoothingVoxels = 1.0;
};

// Throws InputError when the mask is empty.
TriangleMesh vesselSurface(const VolumeGeometry& grid, const std::vector<std::uint8_t>& mask,
                           const SurfaceOptions& options = {});

}  // namespace flowlens::segment
