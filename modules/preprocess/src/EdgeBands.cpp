#include "EdgeBands.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace flowlens::preprocess::detail {
namespace {

// A step counts at this many noise sigmas (of the layer pair's median difference against its
// neighbours'): far beyond what noise reaches over the thousands of layers a study tests.
constexpr double kStepSigmas = 8.0;
// And at least this large, cm/s: a band whose offset steps by less pulls the fit by less than
// the 0.15 cm/s it may err, and on (nearly) noiseless data sigma alone sees steps everywhere.
constexpr double kMinStepCmS = 0.05;
constexpr int kTrendReach = 3;             // neighbouring layer pairs on each side for the trend
constexpr std::size_t kMinPairs = 50;      // layer pairs with fewer static pairs are not judged
constexpr double kTrendNoiseFactor = 1.2;  // the trend's own noise, as an allowance on sigma

// The median difference between consecutive layers along one axis, per component: pair p
// compares layer p with p + 1. A median, because steady flow in a few static voxels (a vein)
// moves a mean as much as a band does; a band moves every pair of the layer.
struct LayerSteps {
  std::vector<Eigen::Vector3d> medianDifference;
  std::vector<double> variance;  // of each component of the median difference
  std::vector<std::size_t> pairs;
};

LayerSteps layerSteps(const VolumeGeometry& g, int axis, const std::vector<std::int32_t>& rowOf,
                      const Eigen::MatrixXd& means, const std::vector<double>& meanVariance) {
  const auto pairCount = static_cast<std::size_t>(std::max(g.size[axis] - 1, 0));
  std::vector<std::array<std::vector<float>, 3>> differences(pairCount);
  LayerSteps s;
  s.medianDifference.assign(pairCount, Eigen::Vector3d::Zero());
  s.variance.assign(pairCount, 0.0);
  s.pairs.assign(pairCount, 0);
  const std::size_t stride = axis == 0   ? 1
                             : axis == 1 ? static_cast<std::size_t>(g.size[0])
                                         : static_cast<std::size_t>(g.size[0]) * g.size[1];
  for (std::size_t v = 0; v < rowOf.size(); ++v) {
    if (rowOf[v] < 0) continue;
    const auto p = (v / stride) % static_cast<std::size_t>(g.size[axis]);
    if (p >= pairCount || rowOf[v + stride] < 0) continue;
    const Eigen::Index r = rowOf[v], next = rowOf[v + stride];
    for (int c = 0; c < 3; ++c)
      differences[p][c].push_back(static_cast<float>(means(r, c) - means(next, c)));
    s.variance[p] +=
        meanVariance[static_cast<std::size_t>(r)] + meanVariance[static_cast<std::size_t>(next)];
    ++s.pairs[p];
  }
  // A median's variance for Gaussian noise: pi / 2 times the mean's.
  constexpr double kMedianVarianceFactor = 1.5707963267948966;
  for (std::size_t p = 0; p < pairCount; ++p) {
    if (s.pairs[p] == 0) continue;
    const auto n = static_cast<double>(s.pairs[p]);
    for (int c = 0; c < 3; ++c) {
      auto& d = differences[p][c];
      std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
      s.medianDifference[p][c] = d[d.size() / 2];
    }
    s.variance[p] *= kMedianVarianceFactor / (n * n);
  }
  return s;
}

struct Step {
  double sigmas = 0.0;  // in noise sigmas
  double cmS = 0.0;     // its size
};

// How far pair p's median difference departs from the trend of its neighbours: the mean of the
// medians of the judged pairs on each side (up to kTrendReach each; a linear trend cancels, and
// one odd pair on a side does not move its median), or the one side's median at a face.
Step stepAt(const LayerSteps& s, int p) {
  if (s.pairs[static_cast<std::size_t>(p)] < kMinPairs) return {};
  Eigen::Vector3d trend;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> sides;
    for (const int direction : {-1, 1}) {
      std::vector<double> near;
      for (int q = p + direction; std::abs(q - p) <= kTrendReach; q += direction)
        if (q >= 0 && q < static_cast<int>(s.pairs.size()) &&
            s.pairs[static_cast<std::size_t>(q)] >= kMinPairs)
          near.push_back(s.medianDifference[static_cast<std::size_t>(q)][c]);
      if (near.empty()) continue;
      std::nth_element(near.begin(), near.begin() + near.size() / 2, near.end());
      sides.push_back(near[near.size() / 2]);
    }
    if (sides.empty()) return {};
    trend[c] = sides.size() == 2 ? 0.5 * (sides[0] + sides[1]) : sides[0];
  }
  const double sigma = kTrendNoiseFactor * std::sqrt(s.variance[static_cast<std::size_t>(p)]);
  const double size = (s.medianDifference[static_cast<std::size_t>(p)] - trend).norm();
  return {size / std::max(sigma, 1e-12), size};
}

}  // namespace

std::vector<EdgeBand> findEdgeBands(const VolumeGeometry& g, const std::vector<std::size_t>& voxels,
                                    const Eigen::MatrixXd& means,
                                    const std::vector<double>& meanVariance) {
  std::vector<std::int32_t> rowOf(g.voxelCount(), -1);
  for (std::size_t r = 0; r < voxels.size(); ++r) rowOf[voxels[r]] = static_cast<std::int32_t>(r);
  std::vector<EdgeBand> bands;
  for (int axis = 0; axis < 3; ++axis) {
    const int third = g.size[axis] / 3;
    if (third < 1) continue;
    const LayerSteps s = layerSteps(g, axis, rowOf, means, meanVariance);
    for (const bool highEnd : {false, true}) {
      // The farthest significant step within the outer third: an irregular inner edge makes
      // several, and the band reaches the last.
      EdgeBand band{axis, highEnd, 0, 0.0};
      for (int width = 1; width <= third; ++width) {
        const int p = highEnd ? g.size[axis] - 1 - width : width - 1;
        const Step step = stepAt(s, p);
        if (step.sigmas >= kStepSigmas && step.cmS >= kMinStepCmS) {
          band.layers = width;
          band.stepSigmas = std::max(band.stepSigmas, step.sigmas);
        }
      }
      if (band.layers > 0) bands.push_back(band);
    }
  }
  return bands;
}

bool inBand(const EdgeBand& band, const std::array<int, 3>& size, const std::array<int, 3>& ijk) {
  const int at = ijk[static_cast<std::size_t>(band.axis)];
  return band.highEnd ? at >= size[static_cast<std::size_t>(band.axis)] - band.layers
                      : at < band.layers;
}

}  // namespace flowlens::preprocess::detail
