// 4D Laplacian phase unwrapping (Loecher et al., JMRI 2016): the Laplacian of the true phase is
// known from the wrapped one, lap(phi) = cos(phi_w) L(sin phi_w) - sin(phi_w) L(cos phi_w);
// inverting L on lap(phi) - L(phi_w) gives phi - phi_w = 2 pi n up to a constant.
//
// L is the discrete Laplacian with mirrored (Neumann) borders in x, y, z and a periodic time
// axis weighted by ts / 2 per neighbour, inverted exactly (solveNeumannPoissonInPlace).

#include <cmath>
#include <numbers>

#include "flowlens/core/ParallelFor.h"
#include "flowlens/preprocess/NeumannPoisson.h"
#include "flowlens/preprocess/PhaseUnwrapping.h"

namespace flowlens::preprocess::detail {

void laplacianUnwrap(const Component4D& c, double temporalWeight) {
  const auto& g = *c.grid;
  const int nx = g.size[0], ny = g.size[1], nz = g.size[2];
  const auto nt = static_cast<int>(c.frames);
  const std::size_t voxels = g.voxelCount();
  const std::size_t total = voxels * c.frames;
  const auto& p = *c.p;
  constexpr double kPi = std::numbers::pi;

  // Every element is written before it is read: FloatVolume does not zero-fill.
  FloatVolume rhs(total);
  // sin and cos of the phase for three frames at a time (t - 1, t, t + 1; periodic in t), in a
  // ring of frame slots: 4D arrays of them would double the unwrap's memory.
  const std::size_t slots = std::min<std::size_t>(3, c.frames);
  FloatVolume sine(slots * voxels), cosine(slots * voxels);
  std::vector<int> slotFrame(slots, -1);
  // The slot holding frame t, filled on first use in a slot holding neither of `keep`.
  auto trigOf = [&](int t, int keepA, int keepB) {
    std::size_t slot = 0;
    while (slot < slots && slotFrame[slot] != t) ++slot;
    if (slot == slots) {
      slot = 0;
      while (slotFrame[slot] == keepA || slotFrame[slot] == keepB) ++slot;
      parallelFor(0, voxels, [&](std::size_t v) {
        const float phi = static_cast<float>(kPi) * p[static_cast<std::size_t>(t) * voxels + v];
        sine[slot * voxels + v] = std::sin(phi);  // float is ample: n is rounded from 2 pi
        cosine[slot * voxels + v] = std::cos(phi);
      });
      slotFrame[slot] = t;
    }
    return slot * voxels;
  };
  // rhs = cos L(sin) - sin L(cos) - L(phi_w), frame by frame, one z plane per task.
  const double halfWeight = 0.5 * temporalWeight;
  for (int t = 0; t < nt; ++t) {
    // With fewer than 3 frames the neighbours coincide, and so do their slots.
    const int previous = (t + nt - 1) % nt, next = (t + 1) % nt;
    const std::size_t tPrevSlot = trigOf(previous, t, next);
    const std::size_t tSlot = trigOf(t, previous, next);
    const std::size_t tNextSlot = trigOf(next, previous, t);
    const std::size_t tPrev = static_cast<std::size_t>((t + nt - 1) % nt) * voxels;
    const std::size_t tNext = static_cast<std::size_t>((t + 1) % nt) * voxels;
    const std::size_t base = static_cast<std::size_t>(t) * voxels;
    parallelFor(0, static_cast<std::size_t>(nz), [&](std::size_t zz) {
      const int z = static_cast<int>(zz);
      for (int y = 0; y < ny; ++y) {
        for (int x = 0; x < nx; ++x) {
          const std::size_t v = g.linearIndex(x, y, z);
          const std::size_t nb[6] = {
              g.linearIndex(x > 0 ? x - 1 : 0, y, z), g.linearIndex(x < nx - 1 ? x + 1 : x, y, z),
              g.linearIndex(x, y > 0 ? y - 1 : 0, z), g.linearIndex(x, y < ny - 1 ? y + 1 : y, z),
              g.linearIndex(x, y, z > 0 ? z - 1 : 0), g.linearIndex(x, y, z < nz - 1 ? z + 1 : z)};
          // The discrete Laplacian of f at v; `now`, `before`, `after`: frame t, t - 1 and t + 1.
          auto laplacian = [&](const float* f, std::size_t now, std::size_t before,
                               std::size_t after) {
            double sum = 0.0;
            for (std::size_t k : nb) sum += f[now + k];
            sum -= 6.0 * f[now + v];
            if (nt > 1) sum += halfWeight * (f[before + v] + f[after + v] - 2.0 * f[now + v]);
            return sum;
          };
          rhs[base + v] = static_cast<float>(
              cosine[tSlot + v] * laplacian(sine.data(), tSlot, tPrevSlot, tNextSlot) -
              sine[tSlot + v] * laplacian(cosine.data(), tSlot, tPrevSlot, tNextSlot) -
              kPi * laplacian(p.data(), base, tPrev, tNext));
        }
      }
    });
  }

  // The time axis' weight is per neighbour: ts / 2.
  solveNeumannPoissonInPlace(rhs.data(), {{nx, ny, nz}, {1.0, 1.0, 1.0}, nt, 0.5 * temporalWeight});
  auto& n = *c.n;
  parallelFor(0, total, [&](std::size_t i) {
    n[i] = static_cast<std::int8_t>(n[i] + std::lround(rhs[i] / (2.0 * kPi)));
  });
}

}  // namespace flowlens::preprocess::detail
