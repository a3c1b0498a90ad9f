#include "flowlens/analysis/EncodingCheck.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "flowlens/analysis/GaussianSmoothing.h"
#include "flowlens/analysis/VelocityGradient.h"
#include "flowlens/core/ParallelFor.h"

namespace flowlens::analysis {
namespace {

constexpr std::size_t kMinLumenVoxels = 50;
// The lumen: the voxels of the largest PCMRA (mean magnitude x mean speed), the top fraction.
constexpr double kLumenFraction = 0.10;
constexpr double kSmoothingSigmaVoxels = 1.5;
constexpr int kErosionVoxels = 1;

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// What one pass over the study gives, per voxel of the grid: the PCMRA (speed x magnitude summed
// over frames) and the time-averaged velocity (L, P, S).
struct StudyAverages {
  std::vector<float> pcmra;
  std::array<FloatVolume, 3> meanVelocity;
};

StudyAverages averagesOf(const FlowSeries& s) {
  const std::size_t n = s.geometry.voxelCount();
  const std::size_t plane = static_cast<std::size_t>(s.geometry.size[0]) * s.geometry.size[1];
  StudyAverages out;
  out.pcmra.assign(n, 0.0f);
  for (auto& c : out.meanVelocity) c.assign(n, 0.0f);
  const auto frames = static_cast<float>(s.frameCount());
  // One slice per task and the frames streamed through it: the pass reads the whole study once.
  parallelFor(0, static_cast<std::size_t>(s.geometry.size[2]), [&](std::size_t k) {
    for (std::size_t f = 0; f < s.frameCount(); ++f) {
      const auto& u = s.velocityCmS[f];
      for (std::size_t v = k * plane; v < (k + 1) * plane; ++v) {
        out.pcmra[v] += std::sqrt(u[0][v] * u[0][v] + u[1][v] * u[1][v] + u[2][v] * u[2][v]) *
                        s.magnitude[f][v];
        for (int c = 0; c < 3; ++c) out.meanVelocity[c][v] += u[c][v];
      }
    }
    for (int c = 0; c < 3; ++c)
      for (std::size_t v = k * plane; v < (k + 1) * plane; ++v) out.meanVelocity[c][v] /= frames;
  });
  return out;
}

// The brightest PCMRA voxels of the whole grid.
std::vector<std::uint8_t> brightVoxels(const std::vector<float>& pcmra) {
  const std::size_t n = pcmra.size();
  std::vector<float> sorted = pcmra;
  const auto cut =
      sorted.begin() + static_cast<std::ptrdiff_t>((1.0 - kLumenFraction) * static_cast<double>(n));
  std::nth_element(sorted.begin(), cut, sorted.end());
  std::vector<std::uint8_t> bright(n);
  for (std::size_t v = 0; v < n; ++v) bright[v] = pcmra[v] > *cut;
  return bright;
}

// The box of voxels [low, high) that holds every voxel of `mask` and `margin` more on each side,
// within the grid.
struct Box {
  std::array<int, 3> low{0, 0, 0}, high{0, 0, 0};
  int size(int a) const { return high[a] - low[a]; }
};

Box boxAround(const VolumeGeometry& g, const std::vector<std::uint8_t>& mask, int margin) {
  Box box{{g.size[0], g.size[1], g.size[2]}, {0, 0, 0}};
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        if (!mask[g.linearIndex(i, j, k)]) continue;
        const int idx[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          box.low[a] = std::min(box.low[a], idx[a]);
          box.high[a] = std::max(box.high[a], idx[a] + 1);
        }
      }
  for (int a = 0; a < 3; ++a) {
    box.low[a] = std::max(0, box.low[a] - margin);
    box.high[a] = std::min(g.size[a], std::max(box.high[a] + margin, box.low[a]));
  }
  return box;
}

// The time-averaged velocity inside the box, as a one-frame series on the box's own grid.
FlowSeries meanVelocityIn(const VolumeGeometry& g, const std::array<FloatVolume, 3>& mean,
                          const Box& box) {
  VolumeGeometry crop = g;
  crop.size = {box.size(0), box.size(1), box.size(2)};
  crop.originLps = g.originLps + g.direction * Eigen::Vector3d(box.low[0] * g.spacingMm[0],
                                                               box.low[1] * g.spacingMm[1],
                                                               box.low[2] * g.spacingMm[2]);
  FlowSeries out;
  out.allocate(crop, 1, false);
  for (int k = 0; k < crop.size[2]; ++k)
    for (int j = 0; j < crop.size[1]; ++j)
      for (int c = 0; c < 3; ++c) {
        const float* from = &mean[c][g.linearIndex(box.low[0], j + box.low[1], k + box.low[2])];
        std::copy(from, from + crop.size[0], &out.velocityCmS[0][c][crop.linearIndex(0, j, k)]);
      }
  return out;
}

// The bright voxels deep inside the bright region: every voxel within kErosionVoxels along each
// axis is bright too, so that the smoothed derivatives do not reach across the vessel wall.
std::vector<std::uint8_t> deepVoxels(const VolumeGeometry& g,
                                     const std::vector<std::uint8_t>& bright) {
  std::vector<std::uint8_t> deep(bright.size(), 0);
  const int r = kErosionVoxels;
  for (int k = r; k + r < g.size[2]; ++k)
    for (int j = r; j + r < g.size[1]; ++j)
      for (int i = r; i + r < g.size[0]; ++i) {
        bool all = true;
        for (int d = -r; d <= r && all; ++d)
          all = bright[g.linearIndex(i + d, j, k)] && bright[g.linearIndex(i, j + d, k)] &&
                bright[g.linearIndex(i, j, k + d)];
        deep[g.linearIndex(i, j, k)] = all;
      }
  return deep;
}

// The voxels of `mask` as (i, j, k) in the box's own grid.
std::vector<std::array<int, 3>> voxelsInBox(const VolumeGeometry& g,
                                            const std::vector<std::uint8_t>& mask, const Box& box) {
  std::vector<std::array<int, 3>> inside;
  for (int k = box.low[2]; k < box.high[2]; ++k)
    for (int j = box.low[1]; j < box.high[1]; ++j)
      for (int i = box.low[0]; i < box.high[0]; ++i)
        if (mask[g.linearIndex(i, j, k)])
          inside.push_back({i - box.low[0], j - box.low[1], k - box.low[2]});
  return inside;
}

// All 48 signed permutation matrices.
std::vector<Eigen::Matrix3i> signedPermutations() {
  std::vector<Eigen::Matrix3i> out;
  std::array<int, 3> p = {0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3i m = Eigen::Matrix3i::Zero();
      for (int r = 0; r < 3; ++r) m(r, p[r]) = (signs >> r & 1) ? -1 : 1;
      out.push_back(m);
    }
  } while (std::next_permutation(p.begin(), p.end()));
  return out;
}

int negativeCount(const Eigen::Matrix3i& m) { return static_cast<int>((m.array() < 0).count()); }

}  // namespace

std::string EncodingMapping::options() const {
  static const char* kAxis[3] = {"L", "P", "S"};
  std::string permute, flip;
  bool reordered = false;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      if (matrix(r, c) == 0) continue;
      permute += std::string(r ? "," : "") + kAxis[c];
      reordered = reordered || r != c;
      if (matrix(r, c) < 0) flip += std::string(flip.empty() ? "" : ",") + kAxis[r];
    }
  std::string out;
  if (reordered) out += "--permute " + permute;
  if (!flip.empty()) out += std::string(out.empty() ? "" : " ") + "--flip " + flip;
  return out;
}

EncodingCheck checkEncoding(const FlowSeries& s) {
  EncodingCheck check;
  // Everything after the lumen mask works on the box around it (with room for the smoothing):
  // the whole grid would cost a third of the study's memory and time again for an answer that
  // only the lumen gives. The box is the deep voxels' since stray bright noise voxels would
  // stretch it over the whole grid.
  const StudyAverages averages = averagesOf(s);
  const std::vector<std::uint8_t> deep = deepVoxels(s.geometry, brightVoxels(averages.pcmra));
  const Box box = boxAround(
      s.geometry, deep, static_cast<int>(std::ceil(3 * kSmoothingSigmaVoxels)) + kErosionVoxels);
  const FlowSeries mean = meanVelocityIn(s.geometry, averages.meanVelocity, box);
  const auto inside = voxelsInBox(s.geometry, deep, box);
  check.lumenVoxels = inside.size();
  check.decidable = inside.size() >= kMinLumenVoxels;
  if (!check.decidable) return check;
  // Smoothed (the score must see the mapping, not the noise), then differenced at the lumen
  // voxels only: J(i, j) = d v_i / d x_j.
  const FlowSeries smooth = gaussianSmooth(mean, kSmoothingSigmaVoxels);
  std::vector<Eigen::Matrix3d> jacobians;
  std::vector<double> norms;
  jacobians.reserve(inside.size());
  norms.reserve(inside.size());
  for (const auto& ijk : inside) {
    jacobians.push_back(centralDifferenceGradientAt(mean.geometry, smooth.velocityCmS[0], ijk));
    norms.push_back(jacobians.back().norm());
  }
  const double scale = std::max(median(norms), 1e-12);
  // div of M v is trace(M J).
  auto score = [&](const Eigen::Matrix3i& m) {
    std::vector<double> divergence;
    divergence.reserve(jacobians.size());
    for (const auto& j : jacobians) divergence.push_back(std::abs((m.cast<double>() * j).trace()));
    return median(divergence) / scale;
  };
  check.importedScore = score(Eigen::Matrix3i::Identity());
  check.bestScore = INFINITY;
  for (const auto& m : signedPermutations()) {
    if (m == Eigen::Matrix3i::Identity() || m == -Eigen::Matrix3i::Identity()) continue;
    const double sc = score(m);
    // m and -m score the same: keep the one with fewer negations (the smaller fix).
    const bool better =
        sc < check.bestScore - 1e-12 || (std::abs(sc - check.bestScore) <= 1e-12 &&
                                         negativeCount(m) < negativeCount(check.best.matrix));
    if (better) {
      check.bestScore = sc;
      check.best.matrix = m;
    }
  }
  if (negativeCount(-check.best.matrix) < negativeCount(check.best.matrix))
    check.best.matrix = -check.best.matrix;
  check.anotherIsBetter = check.bestScore < kClearlyBetter * check.importedScore;
  check.importConfirmed = check.importedScore < kClearlyBetter * check.bestScore;
  return check;
}

std::string EncodingCheck::verdict() const {
  if (!decidable) return "undecided";
  if (anotherIsBetter) return "another mapping is better";
  return importConfirmed ? "consistent" : "inconclusive";
}

std::string EncodingCheck::summary() const {
  std::ostringstream out;
  out.precision(3);
  if (!decidable) {
    out << "encoding-direction check: undecided (" << lumenVoxels << " lumen voxels, fewer than "
        << kMinLumenVoxels << ")";
    return out.str();
  }
  out << "encoding-direction check: divergence score " << importedScore
      << " for the imported mapping, " << bestScore << " for the best other (" << best.options()
      << ") over " << lumenVoxels << " lumen voxels";
  if (anotherIsBetter)
    out << ": ANOTHER MAPPING IS CLEARLY BETTER; the encoding directions or signs are probably "
           "wrong: the data fit better after "
        << best.options() << " applied to this import";
  else if (importConfirmed)
    out << ": the imported mapping is consistent";
  else
    out << ": inconclusive (the data cannot tell these mappings apart)";
  out << " (the global sign cannot be checked this way)";
  return out.str();
}

nlohmann::json EncodingCheck::toJson() const {
  return {{"method",
           "median |divergence| of the time-averaged velocity in the lumen over median "
           "|gradient|, for every signed permutation of the components"},
          {"lumen_voxels", lumenVoxels},
          {"decidable", decidable},
          {"imported_score", importedScore},
          {"best_other_score", decidable ? bestScore : 0.0},
          {"best_other_options", decidable ? best.options() : ""},
          {"verdict", verdict()},
          {"another_mapping_is_better", anotherIsBetter},
          {"global_sign_checked", false}};
}

}  // namespace flowlens::analysis
