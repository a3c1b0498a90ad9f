#include "flowlens/analysis/FlowFilter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flowlens/analysis/DivergenceFreeProjection.h"
#include "flowlens/analysis/GaussianSmoothing.h"
#include "flowlens/preprocess/EddyCurrentCorrection.h"
#include "flowlens/preprocess/NoiseEstimate.h"

namespace flowlens::analysis {

std::string filterMethodName(FilterMethod method) {
  switch (method) {
    case FilterMethod::Pod:
      return "pod";
    case FilterMethod::Gaussian:
      return "gaussian";
    case FilterMethod::DivergenceFree:
      return "divergence-free";
    case FilterMethod::None:
      break;
  }
  return "none";
}

VelocityNoise measureVelocityNoise(const FlowSeries& s, const std::vector<std::uint8_t>& vessel,
                                   const preprocess::StaticMaskOptions& staticTissue) {
  VelocityNoise out;
  out.floorCmS = s.phaseQuantisationNoiseCmS();
  const auto stats = preprocess::magnitudeStatistics(s);
  if (stats.noiseSigma <= 0.0) return out;
  std::vector<float> magnitude;
  for (std::size_t v = 0; v < vessel.size(); ++v)
    if (vessel[v]) magnitude.push_back(stats.mean[v]);
  if (!magnitude.empty()) {
    const auto middle = magnitude.begin() + static_cast<std::ptrdiff_t>(magnitude.size() / 2);
    std::nth_element(magnitude.begin(), middle, magnitude.end());
    out.measuredCmS = preprocess::velocityNoiseCmS(s, stats.noiseSigma, *middle);
  }
  std::vector<std::uint8_t> tissue = preprocess::staticTissueMask(s, staticTissue);
  for (std::size_t v = 0; v < tissue.size(); ++v) tissue[v] = tissue[v] && !vessel[v];
  out.frameCorrelation = preprocess::frameNoiseCorrelation(s, tissue);
  return out;
}

FilterOutcome noFilter(std::size_t frames) {
  FilterOutcome out;
  out.report = {{"method", filterMethodName(FilterMethod::None)}};
  out.changePerFrameCmS.assign(frames, 0.0);
  return out;
}

FilterOutcome filterFlow(FlowSeries& s, const std::vector<std::uint8_t>& vessel, double sigma,
                         const FilterParameters& f, const Progress& progress) {
  if (f.method == FilterMethod::None) return noFilter(s.frameCount());
  FilterOutcome out;
  out.report = {{"method", filterMethodName(f.method)}};
  progress.report("filtering", 0.0);
  if (f.method == FilterMethod::DivergenceFree) {
    const FlowSeries original = s;
    const auto signal = analysis::signalVoxels(s, vessel);
    projectDivergenceFree(s, signal, vessel, progress.part(0.0, 0.95));
    out.changePerFrameCmS = analysis::changePerFrame(original, s, &vessel);
    // The criteria's noise levels stay those of the unfiltered data: the projection leaves the
    // rotational part of the noise, which the criteria respond to most, as it is.
    out.report["signal_voxels"] = std::count(signal.begin(), signal.end(), 1);
    out.report["total_change_cm_per_s"] = analysis::totalChange(out.changePerFrameCmS);
    progress.report("filtering", 1.0);
    return out;
  }
  const bool needPod = f.method == FilterMethod::Pod || !f.gaussianSigmaVoxels;
  if (needPod) {
    analysis::PodOptions options;
    options.mask = f.podInVesselOnly ? &vessel : nullptr;
    out.pod = analysis::computePod(s, options);
    std::string rule = f.podModes == PodModeRule::Count    ? "count"
                       : f.podModes == PodModeRule::Energy ? "energy"
                                                           : "noise";
    if (f.podModes == PodModeRule::Noise && sigma <= 0.0) rule = "energy (no air to measure noise)";
    if (rule == "noise") {
      out.modesKept = std::max<std::size_t>(1, analysis::modesForNoise(*out.pod, sigma));
      out.report["velocity_noise_cm_per_s"] = sigma;
    } else if (f.podModes == PodModeRule::Count) {
      out.modesKept =
          std::min<std::size_t>(static_cast<std::size_t>(f.podModeCount), s.frameCount());
    } else {
      out.modesKept = analysis::modesForEnergy(*out.pod, f.podEnergyFraction);
    }
    double kept = 0.0;
    for (std::size_t m = 0; m < out.modesKept; ++m) kept += out.pod->energyFraction[m];
    out.report["pod"] = {{"mode_rule", rule},
                         {"modes_kept", out.modesKept},
                         {"energy_kept_fraction", kept},
                         {"in_vessel_only", f.podInVesselOnly},
                         {"decomposed_voxels", out.pod->voxels.size()}};
    progress.throwIfCancelled();
  }
  progress.report("filtering", 0.5);
  if (f.method == FilterMethod::Pod) {
    out.changePerFrameCmS = analysis::reconstructInPlace(s, *out.pod, out.modesKept, &vessel);
    // The cycle's average: a mode concentrated in a few frames keeps more of their noise.
    const auto frames = static_cast<double>(s.frameCount());
    out.noiseFraction =
        std::sqrt(std::min(static_cast<double>(out.modesKept + 1), frames) / frames);
  } else {
    FlowSeries smoothed;
    if (f.gaussianSigmaVoxels) {
      smoothed = analysis::gaussianSmooth(s, *f.gaussianSigmaVoxels);
      out.smoothingSigmaVoxels = *f.gaussianSigmaVoxels;
      out.report["gaussian_sigma_voxels"] = *f.gaussianSigmaVoxels;
    } else {
      const FlowSeries podFiltered = analysis::reconstruct(s, *out.pod, out.modesKept);
      const double target =
          analysis::totalChange(analysis::changePerFrame(s, podFiltered, &vessel));
      auto matched = analysis::gaussianSmoothMatchedTo(s, target, &vessel);
      smoothed = std::move(matched.smoothed);
      out.smoothingSigmaVoxels = matched.sigmaVoxels;
      out.report["gaussian_sigma_voxels"] = matched.sigmaVoxels;
      out.report["gaussian_matched_to_pod_change_cm_per_s"] = target;
    }
    out.changePerFrameCmS = analysis::changePerFrame(s, smoothed, &vessel);
    s = std::move(smoothed);
  }
  out.report["total_change_cm_per_s"] = analysis::totalChange(out.changePerFrameCmS);
  progress.report("filtering", 1.0);
  return out;
}

}  // namespace flowlens::analysis
