// Correction scored the way issue 11 compares FlowLens with slicerheart_4dflow: on chest-like
// phantoms (96 x 96 x 40 voxels of 2 mm, 20 frames, VENC 100 cm/s, an order-2 background of
// 3.6 cm/s, aliasing at 1.6 VENC, optionally a fold-over band of 12 rows), for smooth, plug and
// jet profiles, Womersley flow and a stenosis, with and without noise. Per case: right wrap counts
// in the lumen (every lumen voxel component of every frame), background offset error in the lumen
// (fitted minus true, RMS and max), and the velocity error in the lumen after correction (RMS). The
// peer's figures are quoted from the issue (its own phantoms, same scores): the peer is not run
// here, and its code is not part of this project. Usage: correction_table

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "flowlens/dicom/VendorStyle.h"
#include "flowlens/phantom/GroundTruth.h"
#include "flowlens/phantom/MrForwardModel.h"
#include "flowlens/phantom/Phantoms.h"
#include "flowlens/preprocess/CorrectionPipeline.h"

using namespace flowlens;

namespace {

constexpr double kVencCmS = 100.0;

phantom::SimulatedAcquisition chestPhantom(const std::string& shape, double snr, int foldOverRows) {
  const Eigen::Vector3d centre(4.0, -12.0, 20.0);
  phantom::AcquisitionParams params;
  params.geometry = phantom::centredGrid({96, 96, 40}, {2.0, 2.0, 2.0},
                                         phantom::standardOrientation("sagittal"), centre);
  params.frames = 20;
  params.snr = snr;
  params.foldOverRows = foldOverRows;
  params.encoding = dicom::encodingAxesFor(dicom::VendorStyle::Siemens, params.geometry, kVencCmS);
  params.background = phantom::EddyCurrentField::random(2, 3.6, params.geometry, 5);
  auto flow = phantom::makePhantom(shape, 1.6 * kVencCmS);
  flow->setCentre(centre);
  flow->setBodySemiAxes(phantom::bodySemiAxesFor(params.geometry));
  return phantom::simulateAcquisition(*flow, params);
}

struct Scores {
  double rightWrapPercent = 0.0;
  double offsetRms = 0.0, offsetMax = 0.0, velocityRms = 0.0;
  double seconds = 0.0;
};

Scores correctAndScore(const phantom::SimulatedAcquisition& acq) {
  FlowSeries s = phantom::measuredSeries(acq);
  preprocess::CorrectionOptions options;  // the defaults, with the background's order
  options.eddy = preprocess::EddyOptions{};
  options.eddy->order = 2;
  const auto start = std::chrono::steady_clock::now();
  const auto report = preprocess::correctStudy(s, options);
  Scores out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto truth = phantom::trueWrapCounts(acq);
  const auto& g = acq.geometry;
  std::size_t lumen = 0, right = 0, offsets = 0, velocities = 0;
  double offsetSum = 0.0, velocitySum = 0.0;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t v = g.linearIndex(i, j, k);
        if (acq.tissueClass[v] != static_cast<std::uint8_t>(phantom::TissueClass::Blood)) continue;
        const Eigen::Vector3d fitted =
            report.eddy->backgroundAt(g.lpsFromIjk(Eigen::Vector3d(i, j, k)));
        for (int c = 0; c < 3; ++c) {
          const double d = fitted[c] - acq.backgroundVelocityCmS[c][v];
          offsetSum += d * d;
          out.offsetMax = std::max(out.offsetMax, std::abs(d));
          ++offsets;
        }
        for (std::size_t f = 0; f < acq.triggerTimesMs.size(); ++f)
          for (int c = 0; c < 3; ++c) {
            ++lumen;
            right += report.unwrap.wrapCount[f][c][v] == truth[f][c][v];
            const double d = s.velocityCmS[f][c][v] - acq.trueVelocityCmS[f][c][v];
            velocitySum += d * d;
            ++velocities;
          }
      }
  out.rightWrapPercent = 100.0 * static_cast<double>(right) / static_cast<double>(lumen);
  out.offsetRms = std::sqrt(offsetSum / static_cast<double>(offsets));
  out.velocityRms = std::sqrt(velocitySum / static_cast<double>(velocities));
  return out;
}

}  // namespace

int main() {
  struct Case {
    const char* label;
    const char* shape;
    double snr;
    int foldOverRows;
    const char* peer;  // the figures for the peer's default on its phantom of this kind
  };
  const Case cases[] = {
      {"smooth, noiseless", "aorta", 0.0, 12, "100 %, 0.012 / 0.05, 0.011"},
      {"smooth, SNR 15", "aorta", 15.0, 12, "100 %, 0.019 / 0.07, 1.005"},
      {"plug, noiseless", "aorta-plug", 0.0, 12, "100 %, 0.016 / 0.09, 0.010"},
      {"plug, SNR 15", "aorta-plug", 15.0, 12, "(not given)"},
      {"plug, SNR 10", "aorta-plug", 10.0, 12, "(not given)"},
      {"plug, SNR 30", "aorta-plug", 30.0, 12, "(not given)"},
      {"jet, SNR 15", "aorta-jet", 15.0, 12, "(not given)"},
      {"Womersley tube, SNR 15", "tube-womersley", 15.0, 12, "(not given)"},
      {"stenosis, SNR 15", "stenosis", 15.0, 12, "(not given)"},
      {"smooth, SNR 15, no fold-over", "aorta", 15.0, 0, "(not given)"},
      {"plug, SNR 15, no fold-over", "aorta-plug", 15.0, 0, "(not given)"},
  };
  std::printf(
      "96x96x40 voxels of 2 mm x 20 frames, VENC %.0f cm/s, v_peak 1.6 VENC, order-2 "
      "background 3.6 cm/s; FlowLens defaults (auto unwrap, robust order-2 fit)\n",
      kVencCmS);
  std::printf("%-30s %14s %22s %14s %9s %9s   %s\n", "phantom (fold-over 12 rows)", "right wraps",
              "offset RMS / max cm/s", "vel. RMS cm/s", "sigma_v", "time s",
              "peer (issue 11, quoted)");
  for (const auto& c : cases) {
    const auto acq = chestPhantom(c.shape, c.snr, c.foldOverRows);
    const Scores s = correctAndScore(acq);
    // The velocity noise of the phase difference at this SNR (of each complex image, blood 1).
    const double sigmaV = c.snr > 0 ? std::sqrt(2.0) * kVencCmS / (std::numbers::pi * c.snr) : 0.0;
    std::printf("%-30s %13.3f%% %12.3f / %7.3f %14.3f %9.3f %9.2f   %s\n", c.label,
                s.rightWrapPercent, s.offsetRms, s.offsetMax, s.velocityRms, sigmaV, s.seconds,
                c.peer);
  }
  return 0;
}
