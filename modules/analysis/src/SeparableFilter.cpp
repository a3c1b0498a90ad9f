#include "SeparableFilter.h"

#include <algorithm>
#include <cmath>

#include "flowlens/core/ParallelFor.h"

namespace flowlens::analysis::detail {

void convolveAlongAxis(const VolumeGeometry& g, const FloatVolume& in, int axis,
                       const std::vector<double>& kernel, FloatVolume& out) {
  const int r = static_cast<int>(kernel.size() / 2);
  parallelFor(0, static_cast<std::size_t>(g.size[2]), [&](std::size_t kk) {
    const int k = static_cast<int>(kk);
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        int idx[3] = {i, j, k};
        const int centre = idx[axis];
        double sum = 0.0;
        for (int o = -r; o <= r; ++o) {
          idx[axis] = std::clamp(centre + o, 0, g.size[axis] - 1);
          sum +=
              kernel[static_cast<std::size_t>(o + r)] * in[g.linearIndex(idx[0], idx[1], idx[2])];
        }
        out[g.linearIndex(i, j, k)] = static_cast<float>(sum);
      }
    }
  });
}

std::pair<std::vector<double>, std::vector<double>> gaussianKernels(double sigma) {
  const int r = static_cast<int>(std::ceil(3.0 * sigma));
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

}  // namespace flowlens::analysis::detail
