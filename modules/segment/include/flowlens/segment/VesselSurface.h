#pragma once
// The vessel wall as a triangle mesh in LPS mm: flying edges on the mask at 0.5, windowed-sinc
// smoothing and quadric decimation (VTK).

#include <cstdint>
#include <vector>

#include "flowlens/core/Geometry.h"
#include "flowlens/core/TriangleMesh.h"

namespace flowlens::segment {

struct SurfaceOptions {
  int smoothingIterations = 20;  // windowed sinc; 0 = none
  double passBand = 0.1;         // windowed sinc pass band (0..2, smaller = smoother)
  double decimation = 0.5;       // fraction of triangles removed; 0 = none
};

// Throws InputError when the mask is empty.
TriangleMesh vesselSurface(const VolumeGeometry& grid, const std::vector<std::uint8_t>& mask,
                           const SurfaceOptions& options = {});

}  // namespace flowlens::segment
