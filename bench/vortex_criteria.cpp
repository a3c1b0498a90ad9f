// Vortex-criteria benchmark on one demo-size frame (192 x 144 x 26 voxels) of the aorta phantom:
// velocity gradients (central differences, Gaussian sigma 1), lambda2, Q, and residual
// vorticity (fast on every voxel of the vessel, brute force on a sample), in voxels per second,
// with the 2D evaluations per voxel next to the thesis' 189.9 (random gradients) and 43.4 / 40.6
// (aorta datasets). Writes the gradients as raw float64 for bench/numpy_lambda2.py when given a
// path. Usage: vortex_criteria [gradients.f64]

#include <chrono>
#include <cstdio>
#include <fstream>

#include "DemoStudy.h"
#include "flowlens/analysis/VortexCriteria.h"
#include "flowlens/phantom/GroundTruth.h"
#include "flowlens/phantom/Phantoms.h"

using namespace flowlens;
using Clock = std::chrono::steady_clock;

namespace {
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && argv[1][0] == '-') {
    std::fprintf(stderr,
                 "usage: %s [output-file]  (writes the benchmark's data there for the peer)\n",
                 argv[0]);
    return 2;
  }
  const auto acq = bench::demoAorta(1, 150.0, 120.0, 15.0);
  const FlowSeries s = phantom::measuredSeries(acq);
  const std::size_t n = s.geometry.voxelCount();
  std::printf("one frame of 192x144x26 = %zu voxels\n", n);
  std::printf("%-40s %10s %16s\n", "stage", "time (s)", "voxels / s");
  auto row = [&](const char* name, double seconds, std::size_t voxels) {
    std::printf("%-40s %10.3f %16.3g\n", name, seconds, static_cast<double>(voxels) / seconds);
  };

  auto t = Clock::now();
  const auto central = analysis::velocityGradient(s.geometry, s.velocityCmS[0]);
  row("gradient, central differences", since(t), n);
  analysis::GradientOptions gaussian;
  gaussian.method = analysis::DerivativeMethod::GaussianDerivative;
  t = Clock::now();
  analysis::velocityGradient(s.geometry, s.velocityCmS[0], gaussian);
  row("gradient, Gaussian derivative sigma 1", since(t), n);
  t = Clock::now();
  analysis::lambda2Field(central);
  row("lambda2 (closed-form eigenvalues)", since(t), n);
  t = Clock::now();
  analysis::qField(central);
  row("Q", since(t), n);

  std::vector<std::size_t> lumen;
  for (std::size_t v = 0; v < n; ++v) {
    if (acq.tissueClass[v] == static_cast<std::uint8_t>(phantom::TissueClass::Blood))
      lumen.push_back(v);
  }
  std::size_t evaluations = 0;
  t = Clock::now();
  for (std::size_t v : lumen)
    evaluations +=
        static_cast<std::size_t>(analysis::residualVorticityFast(central.at(v)).evaluations);
  row("residual vorticity, fast (vessel voxels)", since(t), lumen.size());
  const std::size_t sample = std::min<std::size_t>(2000, lumen.size());
  t = Clock::now();
  for (std::size_t k = 0; k < sample; ++k)
    analysis::residualVorticityBruteForce(central.at(lumen[k * lumen.size() / sample]));
  row("residual vorticity, brute force (sample)", since(t), sample);
  std::printf(
      "2D evaluations per voxel: fast %.1f (vessel, %zu voxels), brute force 32401; thesis "
      "local optimisation 189.9 (random gradients), 43.4 / 40.6 (aorta datasets)\n",
      static_cast<double>(evaluations) / static_cast<double>(lumen.size()), lumen.size());

  if (argc > 1) {
    std::ofstream out(argv[1], std::ios::binary);
    for (std::size_t v = 0; v < n; ++v) {
      const Eigen::Matrix3d j = central.at(v);
      out.write(reinterpret_cast<const char*>(j.data()), sizeof(double) * 9);  // column-major
    }
  }
  return 0;
}
