// The DCT Poisson solver against its own definition: the stencil, applied here to a random
// field, and solved back.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "flowlens/preprocess/NeumannPoisson.h"

using flowlens::preprocess::PoissonGrid;

namespace {

// L f as NeumannPoisson.h defines it: a neighbour beyond a spatial face is the cell itself, time
// is periodic.
std::vector<float> applyLaplacian(const std::vector<double>& f, const PoissonGrid& g) {
  const int nx = g.size[0], ny = g.size[1], nz = g.size[2], nt = g.frames;
  auto at = [&](int x, int y, int z, int t) {
    x = std::clamp(x, 0, nx - 1);
    y = std::clamp(y, 0, ny - 1);
    z = std::clamp(z, 0, nz - 1);
    t = (t + nt) % nt;
    return f[((static_cast<std::size_t>(t) * nz + z) * ny + y) * nx + x];
  };
  std::vector<float> out(f.size());
  for (int t = 0; t < nt; ++t)
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          const double c = at(x, y, z, t);
          const double sum = g.weight[0] * (at(x + 1, y, z, t) + at(x - 1, y, z, t) - 2 * c) +
                             g.weight[1] * (at(x, y + 1, z, t) + at(x, y - 1, z, t) - 2 * c) +
                             g.weight[2] * (at(x, y, z + 1, t) + at(x, y, z - 1, t) - 2 * c) +
                             g.frameWeight * (at(x, y, z, t + 1) + at(x, y, z, t - 1) - 2 * c);
          out[((static_cast<std::size_t>(t) * nz + z) * ny + y) * nx + x] = static_cast<float>(sum);
        }
  return out;
}

}  // namespace

TEST(NeumannPoisson, SolvesItsStencilOnAnAnisotropicGridWithAPeriodicAxis) {
  for (const PoissonGrid grid : {PoissonGrid{{9, 7, 5}, {0.25, 0.2, 0.15}, 1, 0.0},
                                 PoissonGrid{{8, 6, 5}, {1.0, 1.0, 1.0}, 6, 0.4}}) {
    std::vector<double> f(static_cast<std::size_t>(grid.size[0]) * grid.size[1] * grid.size[2] *
                          grid.frames);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    double mean = 0.0;
    for (double& x : f) mean += (x = value(random));
    mean /= double(f.size());
    for (double& x : f) x -= mean;  // the solution has mean 0
    std::vector<float> solved = applyLaplacian(f, grid);
    flowlens::preprocess::solveNeumannPoissonInPlace(solved.data(), grid);
    for (std::size_t i = 0; i < f.size(); ++i) ASSERT_NEAR(solved[i], f[i], 2e-3) << i;
  }
}
