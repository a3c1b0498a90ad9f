#include "flowlens/segment/VesselSurface.h"

#include <algorithm>

#include "ContourMesh.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/SeparableFilter.h"

namespace flowlens::segment {

TriangleMesh vesselSurface(const VolumeGeometry& g, const std::vector<std::uint8_t>& mask,
                           const SurfaceOptions& options) {
  if (std::count(mask.begin(), mask.end(), 1) == 0)
    throw InputError("vessel surface of an empty mask");
  FloatVolume values(mask.size());
  std::transform(mask.begin(), mask.end(), values.begin(),
                 [](std::uint8_t m) { return m ? 1.0f : 0.0f; });
  // At 0.5 a smoothed indicator keeps a flat wall where it is and moves a curved one inwards by
  // about sigma^2 / (2 R): 0.1 voxel for a radius of 5 voxels.
  if (options.maskSmoothingVoxels > 0.0) gaussianBlur(g, values, options.maskSmoothingVoxels);
  return detail::contourAbove(g, values, 0.5, options);
}

}  // namespace flowlens::segment
