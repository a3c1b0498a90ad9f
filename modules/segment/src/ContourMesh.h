#pragma once
// Internal: the VTK contouring chain shared by the vessel surface and the vortex isosurfaces.

#include "flowlens/core/Geometry.h"
#include "flowlens/core/TriangleMesh.h"
#include "flowlens/core/VoxelArray.h"
#include "flowlens/segment/VesselSurface.h"

namespace flowlens::segment::detail {

// The surface where `values` crosses `level` (flying edges in voxel-index space, then smoothing
// and decimation as in `options`), mapped to LPS mm, with area-weighted normals pointing from
// values above the level towards values below it (out of the region above the level).
TriangleMesh contourAbove(const VolumeGeometry& grid, const FloatVolume& values, double level,
                          const SurfaceOptions& options);

}  // namespace flowlens::segment::detail
