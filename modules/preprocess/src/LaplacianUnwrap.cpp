// 4D Laplacian phase unwrapping (Loecher et al., JMRI 2016): the Laplacian of the true phase is
// known from the wrapped one, lap(phi) = cos(phi_w) L(sin phi_w) - sin(phi_w) L(cos phi_w);
// inverting L on lap(phi) - L(phi_w) gives phi - phi_w = 2 pi n up to a constant.
//
// L is the discrete Laplacian with mirrored (Neumann) borders in x, y, z and a periodic time
// axis weighted by ts / 2 per neighbour. It is diagonal in the basis of a DCT-II on the spatial
// axes and a real DFT (FFTW's R2HC) in time, with eigenvalues
//   sum_axes (2 cos(pi k / N) - 2) + ts (cos(2 pi k_t / N_t) - 1),
// so one forward transform, a division and one inverse transform solve it exactly.

#include <fftw3.h>

#include <cmath>
#include <mutex>
#include <numbers>

#include "flowlens/core/ParallelFor.h"
#include "flowlens/preprocess/PhaseUnwrapping.h"

namespace flowlens::preprocess::detail {
namespace {

std::mutex& plannerMutex() {
  static std::mutex m;  // FFTW's planner is not thread-safe
  return m;
}

void initialiseFftwThreads() {
  static std::once_flag once;
  std::call_once(once, [] { fftwf_init_threads(); });
}

}  // namespace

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

  initialiseFftwThreads();
  const int dims[4] = {nt, nz, ny, nx};
  const fftwf_r2r_kind forwardKinds[4] = {FFTW_R2HC, FFTW_REDFT10, FFTW_REDFT10, FFTW_REDFT10};
  const fftwf_r2r_kind inverseKinds[4] = {FFTW_HC2R, FFTW_REDFT01, FFTW_REDFT01, FFTW_REDFT01};
  fftwf_plan forward, inverse;
  {
    std::lock_guard lock(plannerMutex());
    fftwf_plan_with_nthreads(static_cast<int>(defaultThreadCount()));
    forward = fftwf_plan_r2r(4, dims, rhs.data(), rhs.data(), forwardKinds, FFTW_ESTIMATE);
    inverse = fftwf_plan_r2r(4, dims, rhs.data(), rhs.data(), inverseKinds, FFTW_ESTIMATE);
  }
  fftwf_execute(forward);
  // Divide by the eigenvalues (the constant mode is undetermined: set to zero) and normalise
  // FFTW's unscaled transforms (2N per DCT axis, N for the real DFT).
  const double norm = 1.0 / (static_cast<double>(nt) * 2.0 * nz * 2.0 * ny * 2.0 * nx);
  std::vector<double> ex(nx), ey(ny), ez(nz), et(nt);
  for (int k = 0; k < nx; ++k) ex[k] = 2.0 * std::cos(kPi * k / nx) - 2.0;
  for (int k = 0; k < ny; ++k) ey[k] = 2.0 * std::cos(kPi * k / ny) - 2.0;
  for (int k = 0; k < nz; ++k) ez[k] = 2.0 * std::cos(kPi * k / nz) - 2.0;
  for (int k = 0; k < nt; ++k) {
    const int frequency = k <= nt / 2 ? k : nt - k;  // halfcomplex layout
    et[k] = nt > 1 ? temporalWeight * (std::cos(2.0 * kPi * frequency / nt) - 1.0) : 0.0;
  }
  parallelFor(0, static_cast<std::size_t>(nt) * nz, [&](std::size_t tz) {
    const std::size_t t = tz / nz, z = tz % nz;
    for (int y = 0; y < ny; ++y) {
      float* row = rhs.data() + ((t * nz + z) * ny + y) * nx;
      for (int x = 0; x < nx; ++x) {
        const double eigenvalue = ex[x] + ey[y] + ez[z] + et[t];
        row[x] = eigenvalue < -1e-12 ? static_cast<float>(row[x] / eigenvalue * norm) : 0.0f;
      }
    }
  });
  fftwf_execute(inverse);
  {
    std::lock_guard lock(plannerMutex());
    fftwf_destroy_plan(forward);
    fftwf_destroy_plan(inverse);
  }
  auto& n = *c.n;
  parallelFor(0, total, [&](std::size_t i) {
    n[i] = static_cast<std::int8_t>(n[i] + std::lround(rhs[i] / (2.0 * kPi)));
  });
}

}  // namespace flowlens::preprocess::detail
