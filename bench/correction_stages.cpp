// Correction benchmark: a demo-size aorta phantom (192 x 144 x 26 voxels, 20 frames, 1.7 x 1.7 x
// 2.2 mm) with aliasing and an eddy-current background; times each stage and scores each unwrap
// method against the ground truth. With an output directory it also writes the wrapped phase,
// the true wrap counts and the lumen mask as raw arrays for bench/skimage_unwrap.py.
// Usage: correction_stages [v_peak/VENC (1.5)] [SNR (15)] [export-dir]

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>

#include "DemoStudy.h"
#include "flowlens/phantom/GroundTruth.h"
#include "flowlens/phantom/Phantoms.h"
#include "flowlens/preprocess/CorrectionPipeline.h"

using namespace flowlens;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void writeRaw(const std::filesystem::path& file, const void* data, std::size_t bytes) {
  std::ofstream(file, std::ios::binary)
      .write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
}

}  // namespace

int main(int argc, char** argv) {
  const double ratio = argc > 1 ? std::stod(argv[1]) : 1.5;
  const double snr = argc > 2 ? std::stod(argv[2]) : 15.0;
  const double venc = 100.0;
  auto t = Clock::now();
  const auto acq = bench::demoAorta(20, venc, ratio * venc, snr, 2, 3.0);
  std::printf(
      "study: 192x144x26 voxels x 20 frames, v_peak/VENC %.2f, SNR %.0f, eddy order 2 (3 cm/s); "
      "simulated in %.2f s\n",
      ratio, snr, since(t));

  std::printf("%-14s %10s %12s %14s %12s\n", "unwrap", "time (s)", "wrapped", "corrected (%)",
              "made wrong");
  for (auto method : {preprocess::UnwrapMethod::Temporal, preprocess::UnwrapMethod::Laplacian4D,
                      preprocess::UnwrapMethod::Auto}) {
    FlowSeries s = phantom::measuredSeries(acq);
    preprocess::UnwrapOptions options;
    options.method = method;
    t = Clock::now();
    const auto result = preprocess::unwrapPhase(s, options);
    const double seconds = since(t);
    const auto score = phantom::scoreUnwrap(acq, result.wrapCount);
    std::printf("%-14s %10.2f %12zu %14.3f %12zu\n", preprocess::methodName(method).c_str(),
                seconds, score.wrappedInLumen, 100.0 * score.correctedFraction(), score.madeWrong);
  }

  FlowSeries s = phantom::measuredSeries(acq);
  preprocess::CorrectionOptions options;
  options.eddy = preprocess::EddyOptions{};
  options.eddy->order = 2;
  t = Clock::now();
  const auto report = preprocess::correctStudy(s, options);
  const double total = since(t);
  double sum = 0.0;
  std::size_t n = 0;
  const auto& g = acq.geometry;
  for (int k = 0; k < g.size[2]; ++k) {
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t v = g.linearIndex(i, j, k);
        if (acq.tissueClass[v] != static_cast<std::uint8_t>(phantom::TissueClass::Blood)) continue;
        const Eigen::Vector3d b = report.eddy->backgroundAt(g.lpsFromIjk(Eigen::Vector3d(i, j, k)));
        for (int c = 0; c < 3; ++c) {
          const double d = acq.backgroundVelocityCmS[c][v] - b[c];
          sum += d * d;
          ++n;
        }
      }
    }
  }
  std::printf(
      "whole correction (auto unwrap + order-2 eddy fit and subtraction): %.2f s "
      "(unwrap %.2f s, eddy %.2f s); background RMS in the vessel %.3f cm/s; static %.1f %% of the "
      "FOV\n",
      total, report.unwrapSeconds, report.eddySeconds, std::sqrt(sum / static_cast<double>(n)),
      100.0 * report.eddy->staticFraction);

  if (argc > 3) {
    // For scikit-image: wrapped phase in radians, [component][frame][k][j][i] float32; true
    // counts int8 in the same layout; lumen mask uint8 [k][j][i].
    const std::filesystem::path dir = argv[3];
    std::filesystem::create_directories(dir);
    const auto truth = phantom::trueWrapCounts(acq);
    std::vector<float> phase;
    std::vector<std::int8_t> counts;
    for (int e = 0; e < 3; ++e) {
      for (std::size_t f = 0; f < acq.triggerTimesMs.size(); ++f) {
        for (std::size_t v = 0; v < g.voxelCount(); ++v) {
          phase.push_back(
              static_cast<float>(std::numbers::pi * acq.encodedVelocityCmS[f][e][v] / venc));
          counts.push_back(truth[f][e][v]);
        }
      }
    }
    std::vector<std::uint8_t> lumen(g.voxelCount());
    for (std::size_t v = 0; v < lumen.size(); ++v) lumen[v] = acq.tissueClass[v] == 2;
    writeRaw(dir / "phase.f32", phase.data(), phase.size() * sizeof(float));
    writeRaw(dir / "truth.i8", counts.data(), counts.size());
    writeRaw(dir / "lumen.u8", lumen.data(), lumen.size());
    std::ofstream(dir / "shape.txt") << "3 20 26 144 192\n";
  }
  return 0;
}
