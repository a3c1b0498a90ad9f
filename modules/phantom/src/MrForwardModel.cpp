#include "flowlens/phantom/MrForwardModel.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"

namespace flowlens::phantom {
namespace {

constexpr double kPi = std::numbers::pi;

// Wraps a phase into [-pi, pi).
double wrapPhase(double phi) { return phi - 2.0 * kPi * std::floor((phi + kPi) / (2.0 * kPi)); }

void validate(const AcquisitionParams& p) {
  const auto& s = p.geometry.size;
  if (s[0] < 1 || s[1] < 1 || s[2] < 1) {
    throw InputError("phantom grid size must be positive in every axis");
  }
  if (p.frames < 1) {
    throw InputError("phantom needs at least one frame, got " + std::to_string(p.frames));
  }
  if (p.foldOverRows < 0 || p.foldOverRows > s[1] / 2) {
    throw InputError("fold-over rows must be 0 to half the rows (" + std::to_string(s[1] / 2) +
                     "), got " + std::to_string(p.foldOverRows));
  }
  if (!(p.rrIntervalMs > 0.0)) {
    throw InputError("RR interval must be positive (ms)");
  }
  for (const auto& axis : p.encoding) {
    if (!(axis.vencCmS > 0.0)) {
      throw InputError("VENC must be positive (cm/s), got " + std::to_string(axis.vencCmS));
    }
  }
}

}  // namespace

VolumeGeometry centredGrid(const std::array<int, 3>& size, const Eigen::Vector3d& spacingMm,
                           const Eigen::Matrix3d& direction, const Eigen::Vector3d& centreLps) {
  VolumeGeometry g;
  g.size = size;
  g.spacingMm = spacingMm;
  g.direction = direction;
  const Eigen::Vector3d halfIjk(0.5 * (size[0] - 1), 0.5 * (size[1] - 1), 0.5 * (size[2] - 1));
  g.originLps = centreLps - direction * spacingMm.cwiseProduct(halfIjk);
  return g;
}

std::vector<std::string> standardOrientationNames() { return {"sagittal", "coronal", "axial"}; }

Eigen::Matrix3d standardOrientation(const std::string& name) {
  Eigen::Matrix3d m;
  if (name == "axial") {
    m << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  } else if (name == "coronal") {
    m << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  } else if (name == "sagittal") {
    m << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  } else {
    throw InputError("orientation must be axial, coronal or sagittal, got '" + name + "'");
  }
  return m;
}

Eigen::Vector3d bodySemiAxesFor(const VolumeGeometry& grid, bool fillFieldOfView) {
  const auto [lo, hi] = grid.boundingBoxLps();
  return ((fillFieldOfView ? 1.0 : 0.45) * (hi - lo)).cwiseMax(Eigen::Vector3d::Constant(1.0));
}

SimulatedAcquisition simulateAcquisition(const FlowPhantom& phantom,
                                         const AcquisitionParams& params,
                                         const Progress& progress) {
  validate(params);
  const VolumeGeometry& g = params.geometry;
  const std::size_t n = g.voxelCount();
  const auto frames = static_cast<std::size_t>(params.frames);
  const bool noisy = params.snr > 0.0;
  const double sigma = noisy ? params.bloodSignal / params.snr : 0.0;

  SimulatedAcquisition out;
  out.geometry = g;
  out.encoding = params.encoding;
  out.tissueClass.resize(n);
  out.foldedOver.assign(n, 0);
  for (auto& b : out.backgroundVelocityCmS) b.assign(n, 0.0f);
  // The encoded phase of the folded-over tissue, per encoding axis, where there is some.
  std::vector<std::array<double, 3>> foldedPhase(n);
  std::vector<Eigen::Vector3d> positions(n);
  parallelFor(0, static_cast<std::size_t>(g.size[2]), [&](std::size_t k) {
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t idx = g.linearIndex(i, j, static_cast<int>(k));
        positions[idx] = g.lpsFromIjk(Eigen::Vector3d(i, j, static_cast<double>(k)));
        out.tissueClass[idx] = static_cast<std::uint8_t>(phantom.classify(positions[idx]));
        const Eigen::Vector3d b = params.background.atLps(positions[idx]);
        for (int c = 0; c < 3; ++c) out.backgroundVelocityCmS[c][idx] = static_cast<float>(b[c]);
        if (j < params.foldOverRows) {
          out.foldedOver[idx] = 1;
          const Eigen::Vector3d far = params.background.atLps(
              g.lpsFromIjk(Eigen::Vector3d(i, j + g.size[1], static_cast<double>(k))));
          for (int e = 0; e < 3; ++e)
            foldedPhase[idx][e] =
                kPi * params.encoding[e].directionLps.dot(far) / params.encoding[e].vencCmS;
        }
      }
    }
  });

  out.triggerTimesMs.resize(frames);
  out.magnitude.assign(frames, std::vector<float>(n));
  out.encodedVelocityCmS.resize(frames);
  out.trueVelocityCmS.resize(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    for (int c = 0; c < 3; ++c) {
      out.encodedVelocityCmS[f][c].resize(n);
      out.trueVelocityCmS[f][c].resize(n);
    }
  }

  const std::size_t slices = static_cast<std::size_t>(g.size[2]);
  for (std::size_t f = 0; f < frames; ++f) {
    progress.throwIfCancelled();
    progress.report("simulating MR acquisition",
                    static_cast<double>(f) / static_cast<double>(frames));
    const double phase = static_cast<double>(f) / static_cast<double>(frames);
    out.triggerTimesMs[f] = phase * params.rrIntervalMs;
    // One random stream per (frame, slice): results do not depend on the thread count.
    parallelFor(0, slices, [&](std::size_t k) {
      std::mt19937_64 rng(params.seed * 0x9E3779B97F4A7C15ull + f * 1000003ull + k);
      std::normal_distribution<double> gauss(0.0, sigma > 0.0 ? sigma : 1.0);
      auto noise = [&] { return noisy ? std::complex<double>(gauss(rng), gauss(rng)) : 0.0; };
      const std::size_t sliceBegin = k * static_cast<std::size_t>(g.size[0]) * g.size[1];
      const std::size_t sliceEnd = sliceBegin + static_cast<std::size_t>(g.size[0]) * g.size[1];
      for (std::size_t idx = sliceBegin; idx < sliceEnd; ++idx) {
        const auto tissue = static_cast<TissueClass>(out.tissueClass[idx]);
        const double m = tissue == TissueClass::Blood          ? params.bloodSignal
                         : tissue == TissueClass::StaticTissue ? params.tissueSignal
                                                               : 0.0;
        const Eigen::Vector3d v = tissue == TissueClass::Blood
                                      ? phantom.velocityCmS(positions[idx], phase)
                                      : Eigen::Vector3d::Zero();
        Eigen::Vector3d b;
        for (int c = 0; c < 3; ++c) {
          out.trueVelocityCmS[f][c][idx] = static_cast<float>(v[c]);
          b[c] = out.backgroundVelocityCmS[c][idx];
        }
        const double folded = out.foldedOver[idx] ? params.tissueSignal : 0.0;
        const std::complex<double> reference = m + folded + noise();
        out.magnitude[f][idx] = static_cast<float>(std::abs(reference));
        for (int e = 0; e < 3; ++e) {
          const EncodingAxis& axis = params.encoding[e];
          const double phi = kPi * axis.directionLps.dot(v + b) / axis.vencCmS;
          const std::complex<double> encoded =
              std::polar(m, phi) + std::polar(folded, foldedPhase[idx][e]) + noise();
          const std::complex<double> difference = encoded * std::conj(reference);
          const double measured =
              std::abs(difference) > 0.0 ? wrapPhase(std::arg(difference)) : 0.0;
          out.encodedVelocityCmS[f][e][idx] = static_cast<float>(axis.vencCmS * measured / kPi);
        }
      }
    });
  }
  progress.report("simulating MR acquisition", 1.0);
  return out;
}

}  // namespace flowlens::phantom
