// Temporal unwrapping: follow each voxel through the periodic cardiac cycle from the calmest
// frame and undo frame-to-frame jumps larger than the threshold.

#include <cmath>

#include "flowlens/core/ParallelFor.h"
#include "flowlens/preprocess/PhaseUnwrapping.h"

namespace flowlens::preprocess::detail {

void temporalUnwrap(const Component4D& c, double jumpVenc, const std::vector<std::uint8_t>* mask) {
  const std::size_t voxels = c.grid->voxelCount();
  const std::size_t frames = c.frames;
  if (frames < 2) return;
  const auto& p = *c.p;
  auto& n = *c.n;
  // The anchor is the frame with the smallest mean |v| (diastole): least likely to be aliased.
  std::size_t anchor = 0;
  double calmest = 1e300;
  for (std::size_t t = 0; t < frames; ++t) {
    double sum = 0.0;
    for (std::size_t v = 0; v < voxels; ++v)
      sum += std::abs(p[t * voxels + v] + 2.0 * n[t * voxels + v]);
    if (sum < calmest) {
      calmest = sum;
      anchor = t;
    }
  }
  parallelFor(0, voxels, [&](std::size_t v) {
    if (mask && !(*mask)[v]) return;
    double previous = p[anchor * voxels + v] + 2.0 * n[anchor * voxels + v];
    for (std::size_t step = 1; step < frames; ++step) {
      const std::size_t i = ((anchor + step) % frames) * voxels + v;
      const double current = p[i] + 2.0 * n[i];
      const double jump = current - previous;
      if (std::abs(jump) > jumpVenc) {
        const auto k = static_cast<int>(std::lround(jump / 2.0));
        n[i] = static_cast<std::int8_t>(n[i] - k);
      }
      previous = p[i] + 2.0 * n[i];
    }
  });
}

}  // namespace flowlens::preprocess::detail
