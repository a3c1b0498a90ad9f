#include "flowlens/preprocess/NeumannPoisson.h"

#include <fftw3.h>

#include <cmath>
#include <mutex>
#include <numbers>
#include <vector>

#include "flowlens/core/ParallelFor.h"

namespace flowlens::preprocess {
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

void solveNeumannPoissonInPlace(float* values, const PoissonGrid& grid) {
  const int nx = grid.size[0], ny = grid.size[1], nz = grid.size[2], nt = grid.frames;
  constexpr double kPi = std::numbers::pi;
  initialiseFftwThreads();
  const int dims[4] = {nt, nz, ny, nx};
  const fftwf_r2r_kind forwardKinds[4] = {FFTW_R2HC, FFTW_REDFT10, FFTW_REDFT10, FFTW_REDFT10};
  const fftwf_r2r_kind inverseKinds[4] = {FFTW_HC2R, FFTW_REDFT01, FFTW_REDFT01, FFTW_REDFT01};
  fftwf_plan forward, inverse;
  {
    std::lock_guard lock(plannerMutex());
    fftwf_plan_with_nthreads(static_cast<int>(defaultThreadCount()));
    forward = fftwf_plan_r2r(4, dims, values, values, forwardKinds, FFTW_ESTIMATE);
    inverse = fftwf_plan_r2r(4, dims, values, values, inverseKinds, FFTW_ESTIMATE);
  }
  fftwf_execute(forward);
  // Divide by the eigenvalues (the constant mode set to zero) and normalise FFTW's unscaled
  // transforms (2N per DCT axis, N for the real DFT).
  const double norm = 1.0 / (static_cast<double>(nt) * 2.0 * nz * 2.0 * ny * 2.0 * nx);
  std::vector<double> ex(nx), ey(ny), ez(nz), et(nt);
  for (int k = 0; k < nx; ++k) ex[k] = grid.weight[0] * (2.0 * std::cos(kPi * k / nx) - 2.0);
  for (int k = 0; k < ny; ++k) ey[k] = grid.weight[1] * (2.0 * std::cos(kPi * k / ny) - 2.0);
  for (int k = 0; k < nz; ++k) ez[k] = grid.weight[2] * (2.0 * std::cos(kPi * k / nz) - 2.0);
  for (int k = 0; k < nt; ++k) {
    const int frequency = k <= nt / 2 ? k : nt - k;  // halfcomplex layout
    et[k] = nt > 1 ? grid.frameWeight * (2.0 * std::cos(2.0 * kPi * frequency / nt) - 2.0) : 0.0;
  }
  parallelFor(0, static_cast<std::size_t>(nt) * nz, [&](std::size_t tz) {
    const std::size_t t = tz / nz, z = tz % nz;
    for (int y = 0; y < ny; ++y) {
      float* row = values + ((t * nz + z) * ny + y) * nx;
      for (int x = 0; x < nx; ++x) {
        const double eigenvalue = ex[x] + ey[y] + ez[z] + et[t];
        row[x] = eigenvalue < -1e-12 ? static_cast<float>(row[x] / eigenvalue * norm) : 0.0f;
      }
    }
  });
  fftwf_execute(inverse);
  std::lock_guard lock(plannerMutex());
  fftwf_destroy_plan(forward);
  fftwf_destroy_plan(inverse);
}

}  // namespace flowlens::preprocess
