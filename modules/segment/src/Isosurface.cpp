#include "flowlens/segment/Isosurface.h"

#include <cmath>

#include "ContourMesh.h"
#include "flowlens/core/Error.h"

namespace flowlens::segment {

TriangleMesh isosurface(const VolumeGeometry& g, const FloatVolume& values, double level,
                        bool regionBelowLevel, const std::vector<std::uint8_t>* mask,
                        const SurfaceOptions& options) {
  if (values.size() != g.voxelCount() || (mask && mask->size() != g.voxelCount()))
    throw InputError("isosurface: field, mask and grid sizes differ");
  // Contour s = +-(value - level) at 0 with the region on the positive side; outside the mask s
  // is -|level| (not a vortex), so the surface closes between the last voxel in the mask and the
  // first one outside.
  const float sign = regionBelowLevel ? -1.0f : 1.0f;
  const float outside = -static_cast<float>(std::max(std::abs(level), 1e-6));
  FloatVolume s(values.size());
  bool any = false;
  for (std::size_t v = 0; v < values.size(); ++v) {
    const bool inMask = !mask || (*mask)[v];
    s[v] = inMask ? sign * (values[v] - static_cast<float>(level)) : outside;
    if (inMask && !std::isfinite(s[v])) s[v] = outside;
    any = any || s[v] > 0.0f;
  }
  if (!any) return {};
  return detail::contourAbove(g, s, 0.0, options);
}

}  // namespace flowlens::segment
