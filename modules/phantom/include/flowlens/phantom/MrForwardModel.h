#pragma once
// The MR forward model: turns a phantom into the magnitude and phase-difference images a 4D flow
// scan would measure, with noise, phase wrapping and an eddy-current background.

#include <cstdint>
#include <string>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Progress.h"
#include "flowlens/phantom/EddyCurrentField.h"
#include "flowlens/phantom/FlowPhantom.h"

namespace flowlens::phantom {

struct AcquisitionParams {
  VolumeGeometry geometry;
  int frames = 20;
  double rrIntervalMs = 1000.0;
  // Encoding directions (unit, LPS) and VENC (cm/s); default: along L, P, S at 150 cm/s.
  std::array<EncodingAxis, 3> encoding{EncodingAxis{Eigen::Vector3d::UnitX(), 150.0},
                                       EncodingAxis{Eigen::Vector3d::UnitY(), 150.0},
                                       EncodingAxis{Eigen::Vector3d::UnitZ(), 150.0}};
  // Blood signal / noise standard deviation of each complex image; <= 0 means noiseless.
  double snr = 15.0;
  std::uint64_t seed = 1;
  EddyCurrentField background;  // added to the velocity before encoding; disabled by default
  double bloodSignal = 1.0;
  double tissueSignal = 0.5;
  // Wrap-around (fold-over) in the phase-encoding direction j: the first foldOverRows rows also
  // hold the signal of static tissue one field of view further along j (beyond the far edge),
  // magnitude tissueSignal, with the background phase of where that tissue really is. 0: none.
  int foldOverRows = 0;
};

// What the scanner measured plus the ground truth it was made from.
struct SimulatedAcquisition {
  VolumeGeometry geometry;
  std::vector<double> triggerTimesMs;
  std::array<EncodingAxis, 3> encoding;
  // Measured: magnitude (blood about 1, Rician in air) and the phase-difference velocity per
  // encoding axis, v_e = VENC phi_e / pi with phi_e wrapped to [-pi, pi).
  std::vector<std::vector<float>> magnitude;                          // [frame][voxel]
  std::vector<std::array<std::vector<float>, 3>> encodedVelocityCmS;  // [frame][axis][voxel]
  // Ground truth.
  std::vector<std::array<std::vector<float>, 3>> trueVelocityCmS;  // [frame][L,P,S][voxel]
  std::array<std::vector<float>, 3> backgroundVelocityCmS;         // [L,P,S][voxel]
  std::vector<std::uint8_t> tissueClass;                           // TissueClass per voxel
  std::vector<std::uint8_t> foldedOver;  // 1 where folded-over signal was added (truth)
};

// Simulates the acquisition. Per voxel and frame: true velocity v (voxel centre, phase f/frames),
// background b, encoded phase phi_e = pi d_e.(v + b) / VENC_e; complex images R = m + n_0 and
// E_e = m exp(i phi_e) + n_e with n ~ CN(0, 2 sigma^2), sigma = bloodSignal / snr; the measured
// phase is arg(E_e conj(R)) (so sigma_v = sqrt(2) VENC / (pi SNR) in blood) and the magnitude |R|.
// Deterministic for a given seed whatever the thread count. Throws InputError on bad parameters.
SimulatedAcquisition simulateAcquisition(const FlowPhantom& phantom,
                                         const AcquisitionParams& params,
                                         const Progress& progress = {});

// The imaging grid of `size` voxels and `spacingMm`, with voxel axes `direction` (columns, LPS),
// whose centre lies at `centreLps`.
VolumeGeometry centredGrid(const std::array<int, 3>& size, const Eigen::Vector3d& spacingMm,
                           const Eigen::Matrix3d& direction, const Eigen::Vector3d& centreLps);

// Voxel axes (columns, LPS, right-handed) of the standard slice orientations: "axial" (rows
// along L, columns along P, slices towards S), "coronal" (L, towards I, towards P) and
// "sagittal" (P, towards I, towards R). Throws InputError for another name.
Eigen::Matrix3d standardOrientation(const std::string& name);
std::vector<std::string> standardOrientationNames();  // "sagittal", "coronal", "axial"

// The ellipsoid used as the static body: 90 % of the grid's LPS bounding box across (air around
// it), or, with `fillFieldOfView`, twice the box (tissue everywhere: no air to measure noise in).
Eigen::Vector3d bodySemiAxesFor(const VolumeGeometry& grid, bool fillFieldOfView = false);

}  // namespace flowlens::phantom
