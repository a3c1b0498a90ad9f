#include "flowlens/preprocess/PhaseUnwrapping.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flowlens/core/EncodingTransform.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"
#include "flowlens/preprocess/NoiseEstimate.h"

namespace flowlens::preprocess {
namespace {

// Where auto may change wrap counts, and where its temporal pass may follow a voxel through time.
struct AutoMasks {
  std::vector<std::uint8_t> signal;  // time-averaged magnitude above the signal threshold
  std::vector<std::uint8_t> quiet;   // signal voxels whose phase noise is far below one VENC
};

// Signal: time-averaged magnitude above `fraction` of its 99th percentile and above three times
// the noise floor (air stays out even at low SNR). Quiet: the frame-to-frame change of the
// velocity phase has a noise sigma of 2 sigma / (pi m) VENC at magnitude m (two phase
// differences, each sqrt(2) sigma / m): a temporal jump of one VENC must be kTemporalNoiseMargin
// of those, or noise alone would make wraps and shift the rest of the cycle. Without air to
// measure sigma, every signal voxel counts as quiet.
constexpr double kTemporalNoiseMargin = 5.0;
// Auto's temporal pass takes any frame-to-frame jump beyond one VENC (pi) as a wrap (Itoh's
// condition): on the quiet voxels noise stays well below it.
constexpr double kAutoTemporalJumpVenc = 1.0;

AutoMasks autoMasks(const FlowSeries& s, double fraction) {
  const MagnitudeStatistics m = magnitudeStatistics(s);
  const double threshold = std::max(fraction * m.percentile99, 3.0 * m.noiseSigma);
  const double quietMagnitude = kTemporalNoiseMargin * 2.0 * m.noiseSigma / std::numbers::pi;
  AutoMasks masks;
  masks.signal.resize(m.mean.size());
  masks.quiet.resize(m.mean.size());
  for (std::size_t v = 0; v < m.mean.size(); ++v) {
    masks.signal[v] = m.mean[v] > threshold;
    masks.quiet[v] = masks.signal[v] && m.mean[v] > quietMagnitude;
  }
  return masks;
}

// The auto method on one component: the Laplacian, then clean-up passes (docs/methods/
// phase-unwrapping.md, `auto`).
void autoUnwrap(const detail::Component4D& c, const AutoMasks& masks,
                const UnwrapOptions& options) {
  const std::vector<std::uint8_t>& mask = masks.signal;
  auto& n = *c.n;
  const std::size_t voxels = c.grid->voxelCount();
  detail::laplacianUnwrap(c, options.temporalWeight);
  for (std::size_t t = 0; t < c.frames; ++t) {
    for (std::size_t v = 0; v < voxels; ++v) {
      if (!mask[v]) n[t * voxels + v] = 0;  // noise: leave as measured
    }
  }
  detail::removeTemporalSpikes(c, mask);
  for (int pass = 0; pass < options.spatialPasses; ++pass) detail::spatialConsistency(c, mask);
  // A plug profile or a jet can jump by more than one VENC from voxel to voxel, which the
  // Laplacian takes the short way round; time, from the calmest frame, tells the truth wherever
  // the change from frame to frame stays below one VENC. Its changes must agree with the
  // neighbours: where frames change by about one VENC (a steep systolic upstroke), noise can tip
  // a voxel the wrong way.
  const std::vector<std::int8_t> beforeTemporal = n;
  detail::temporalUnwrap(c, kAutoTemporalJumpVenc, &masks.quiet);
  detail::revertSpatialOutliers(c, beforeTemporal, mask);
  // Where the true change between two frames reached one VENC, time cannot tell either: a voxel
  // whose whole neighbourhood agrees on another value follows it.
  detail::spatialConsistency(c, mask, true);
}

}  // namespace

std::string methodName(UnwrapMethod method) {
  switch (method) {
    case UnwrapMethod::None:
      return "none";
    case UnwrapMethod::Temporal:
      return "temporal";
    case UnwrapMethod::Laplacian4D:
      return "laplacian4d";
    case UnwrapMethod::Auto:
      return "auto";
  }
  return "";
}

UnwrapMethod parseUnwrapMethod(const std::string& name) {
  for (auto m : {UnwrapMethod::None, UnwrapMethod::Temporal, UnwrapMethod::Laplacian4D,
                 UnwrapMethod::Auto}) {
    if (methodName(m) == name) return m;
  }
  throw InputError("unknown unwrap method '" + name +
                   "' (known: none, temporal, laplacian4d, auto)");
}

UnwrapResult unwrapPhase(FlowSeries& series, const UnwrapOptions& options,
                         const Progress& progress) {
  series.checkConsistent();
  if (!(options.temporalJumpVenc > 1.0 && options.temporalJumpVenc < 2.0)) {
    throw InputError("temporal jump threshold must be between 1 and 2 VENC");
  }
  const std::size_t voxels = series.geometry.voxelCount();
  const std::size_t frames = series.frameCount();
  UnwrapResult result;
  result.method = options.method;
  result.wrapCount.assign(frames, {});
  for (auto& f : result.wrapCount) {
    for (auto& c : f) c.assign(voxels, 0);
  }
  result.changedPerFrame.assign(frames, 0);
  if (options.method == UnwrapMethod::None) return result;

  AutoMasks masks;
  if (options.method == UnwrapMethod::Auto) {
    masks = autoMasks(series, options.signalFraction);
    result.signalVoxels =
        static_cast<std::size_t>(std::count(masks.signal.begin(), masks.signal.end(), 1));
  }
  const Eigen::Matrix3d d = encodingMatrix(series.encoding);
  const Eigen::Matrix3d toLps = d.inverse();
  FloatVolume p(voxels * frames);
  std::vector<std::int8_t> n(voxels * frames);
  for (int e = 0; e < 3; ++e) {
    progress.throwIfCancelled();
    progress.report("unwrapping phase", e / 3.0);
    const double venc = series.encoding[e].vencCmS;
    const Eigen::Vector3d axis = d.row(e).transpose();
    // The encoded component in units of VENC, frame-major.
    parallelFor(0, frames, [&](std::size_t t) {
      const auto& v = series.velocityCmS[t];
      for (std::size_t i = 0; i < voxels; ++i) {
        p[t * voxels + i] =
            static_cast<float>((axis[0] * v[0][i] + axis[1] * v[1][i] + axis[2] * v[2][i]) / venc);
      }
    });
    std::fill(n.begin(), n.end(), std::int8_t{0});
    const detail::Component4D component{&series.geometry, frames, &p, &n};
    switch (options.method) {
      case UnwrapMethod::Temporal:
        detail::temporalUnwrap(component, options.temporalJumpVenc, nullptr);
        break;
      case UnwrapMethod::Laplacian4D:
        detail::laplacianUnwrap(component, options.temporalWeight);
        break;
      case UnwrapMethod::Auto:
        autoUnwrap(component, masks, options);
        break;
      case UnwrapMethod::None:
        break;
    }
    // Add 2 n VENC along this axis, in LPS; voxels with n = 0 keep their exact values.
    const Eigen::Vector3d step = toLps.col(e) * (2.0 * venc);
    for (std::size_t t = 0; t < frames; ++t) {
      auto& v = series.velocityCmS[t];
      auto& counts = result.wrapCount[t][e];
      for (std::size_t i = 0; i < voxels; ++i) {
        const std::int8_t k = n[t * voxels + i];
        counts[i] = k;
        if (k == 0) continue;
        ++result.changedPerFrame[t];
        for (int c = 0; c < 3; ++c) v[c][i] += static_cast<float>(k * step[c]);
      }
    }
  }
  progress.report("unwrapping phase", 1.0);
  return result;
}

}  // namespace flowlens::preprocess
