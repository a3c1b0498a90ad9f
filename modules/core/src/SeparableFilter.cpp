#include "flowlens/core/SeparableFilter.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "flowlens/core/ParallelFor.h"

namespace flowlens {

void convolveAlongAxis(const VolumeGeometry& g, const FloatVolume& in, int axis,
                       const std::vector<double>& kernel, FloatVolume& out) {
  const int r = static_cast<int>(kernel.size() / 2);
  const int n = g.size[axis];
  const std::array<std::size_t, 3> stride = {1, static_cast<std::size_t>(g.size[0]),
                                             static_cast<std::size_t>(g.size[0]) * g.size[1]};
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  const std::vector<float> taps(kernel.begin(), kernel.end());
  // Line by line: gather the line once with its clamped border into a contiguous buffer, then
  // run the kernel over it (one strided read per voxel instead of one per tap).
  parallelFor(0, static_cast<std::size_t>(g.size[c]), [&](std::size_t cc) {
    std::vector<float> line(static_cast<std::size_t>(n + 2 * r));
    for (int bb = 0; bb < g.size[b]; ++bb) {
      const std::size_t base = static_cast<std::size_t>(bb) * stride[b] + cc * stride[c];
      for (int t = -r; t < n + r; ++t)
        line[static_cast<std::size_t>(t + r)] =
            in[base + static_cast<std::size_t>(std::clamp(t, 0, n - 1)) * stride[axis]];
      for (int t = 0; t < n; ++t) {
        const float* window = line.data() + t;
        float sum = 0.0f;
        for (std::size_t o = 0; o < taps.size(); ++o) sum += taps[o] * window[o];
        out[base + static_cast<std::size_t>(t) * stride[axis]] = sum;
      }
    }
  });
}

std::pair<std::vector<double>, std::vector<double>> gaussianKernels(double sigma) {
  const int r = gaussianKernelRadiusVoxels(sigma);
  std::vector<double> g(2 * static_cast<std::size_t>(r) + 1), d(g.size());
  double sum = 0.0, moment = 0.0;
  for (int x = -r; x <= r; ++x) {
    const double w = std::exp(-0.5 * x * x / (sigma * sigma));
    g[static_cast<std::size_t>(x + r)] = w;
    d[static_cast<std::size_t>(x + r)] = -x * w;  // derivative of the Gaussian, up to a constant
    sum += w;
  }
  for (int x = -r; x <= r; ++x) moment += x * d[static_cast<std::size_t>(x + r)];
  for (auto& w : g) w /= sum;
  for (auto& w : d) w /= moment;
  return {g, d};
}

int gaussianKernelRadiusVoxels(double sigmaVoxels) {
  return static_cast<int>(std::ceil(3.0 * sigmaVoxels));
}

void gaussianBlur(const VolumeGeometry& g, FloatVolume& volume, double sigmaVoxels) {
  const auto kernel = gaussianKernels(sigmaVoxels).first;
  FloatVolume tmp(g.voxelCount());
  // x into tmp, y back into the volume, z into tmp, then swap.
  convolveAlongAxis(g, volume, 0, kernel, tmp);
  convolveAlongAxis(g, tmp, 1, kernel, volume);
  convolveAlongAxis(g, volume, 2, kernel, tmp);
  volume.swap(tmp);
}

}  // namespace flowlens
