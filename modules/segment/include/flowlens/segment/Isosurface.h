#pragma once
// Isosurfaces of a scalar field (a vortex criterion) around the region on one side of a level,
// restricted to a mask, as triangle meshes in LPS mm.

#include <cstdint>
#include <vector>

#include "flowlens/core/Geometry.h"
#include "flowlens/core/TriangleMesh.h"
#include "flowlens/core/VoxelArray.h"
#include "flowlens/segment/VesselSurface.h"

namespace flowlens::segment {

// Light smoothing and no decimation: vortex surfaces are small and their shape is the result.
inline SurfaceOptions isosurfaceDefaults() { return {10, 0.1, 0.0}; }

// The closed surface around the voxels of `mask` (null: all) where `values` < `level`
// (`regionBelowLevel`, as for lambda2) or > `level` (residual vorticity, Q). Outside the mask the
// field counts as outside the region, so surfaces close at the vessel wall. Normals point out of
// the region. Empty mesh when no voxel qualifies. Throws InputError on mismatched sizes.
TriangleMesh isosurface(const VolumeGeometry& grid, const FloatVolume& values, double level,
                        bool regionBelowLevel, const std::vector<std::uint8_t>* mask = nullptr,
                        const SurfaceOptions& options = isosurfaceDefaults());

}  // namespace flowlens::segment
