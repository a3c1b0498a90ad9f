#include "flowlens/analysis/EncodingCheck.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "flowlens/analysis/GaussianSmoothing.h"
#include "flowlens/analysis/VelocityGradient.h"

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

// The brightest PCMRA voxels of the whole grid.
std::vector<std::uint8_t> brightVoxels(const FlowSeries& s) {
  const std::size_t n = s.geometry.voxelCount();
  std::vector<float> pcmra(n, 0.0f);
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    const auto& u = s.velocityCmS[f];
    for (std::size_t v = 0; v < n; ++v)
      pcmra[v] +=
          std::sqrt(u[0][v] * u[0][v] + u[1][v] * u[1][v] + u[2][v] * u[2][v]) * s.magnitude[f][v];
  }
  std::vector<float> sorted = pcmra;
  const auto cut =
      sorted.begin() + static_cast<std::ptrdiff_t>((1.0 - kLumenFraction) * static_cast<double>(n));
  std::nth_element(sorted.begin(), cut, sorted.end());
  std::vector<std::uint8_t> bright(n);
  for (std::size_t v = 0; v < n; ++v) bright[v] = pcmra[v] > *cut;
  return bright;
}

// The box of voxels [low, high) that holds every bright voxel and `margin` more on each side,
// within the grid.
struct Box {
  std::array<int, 3> low{0, 0, 0}, high{0, 0, 0};
  int size(int a) const { return high[a] - low[a]; }
};

Box boxAround(const VolumeGeometry& g, const std::vector<std::uint8_t>& bright, int margin) {
  Box box{{g.size[0], g.size[1], g.size[2]}, {0, 0, 0}};
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        if (!bright[g.linearIndex(i, j, k)]) continue;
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
FlowSeries meanVelocityIn(const FlowSeries& s, const Box& box) {
  const auto& g = s.geometry;
  VolumeGeometry crop = g;
  crop.size = {box.size(0), box.size(1), box.size(2)};
  crop.originLps = g.originLps + g.direction * Eigen::Vector3d(box.low[0] * g.spacingMm[0],
                                                               box.low[1] * g.spacingMm[1],
                                                               box.low[2] * g.spacingMm[2]);
  FlowSeries mean;
  mean.allocate(crop, 1);
  const auto frames = static_cast<float>(s.frameCount());
  for (int k = 0; k < crop.size[2]; ++k)
    for (int j = 0; j < crop.size[1]; ++j)
      for (int i = 0; i < crop.size[0]; ++i) {
        const std::size_t from = g.linearIndex(i + box.low[0], j + box.low[1], k + box.low[2]);
        const std::size_t to = crop.linearIndex(i, j, k);
        for (int c = 0; c < 3; ++c) {
          float sum = 0.0f;
          for (std::size_t f = 0; f < s.frameCount(); ++f) sum += s.velocityCmS[f][c][from];
          mean.velocityCmS[0][c][to] = sum / frames;
        }
      }
  return mean;
}

// Voxels of the box deep inside the bright region: every voxel within kErosionVoxels along each
// axis is bright too, so that the smoothed derivatives do not reach across the vessel wall.
std::vector<std::size_t> lumenVoxels(const VolumeGeometry& g,
                                     const std::vector<std::uint8_t>& bright, const Box& box,
                                     const VolumeGeometry& crop) {
  std::vector<std::size_t> inside;
  const int r = kErosionVoxels;
  for (int k = std::max(r, box.low[2]); k + r < std::min(g.size[2], box.high[2] + r); ++k)
    for (int j = std::max(r, box.low[1]); j + r < std::min(g.size[1], box.high[1] + r); ++j)
      for (int i = std::max(r, box.low[0]); i + r < std::min(g.size[0], box.high[0] + r); ++i) {
        if (i >= box.high[0] || j >= box.high[1] || k >= box.high[2]) continue;
        bool deep = true;
        for (int d = -r; d <= r && deep; ++d)
          deep = bright[g.linearIndex(i + d, j, k)] && bright[g.linearIndex(i, j + d, k)] &&
                 bright[g.linearIndex(i, j, k + d)];
        if (deep)
          inside.push_back(crop.linearIndex(i - box.low[0], j - box.low[1], k - box.low[2]));
      }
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
  // Everything after the lumen mask works on the box around it: the whole grid would cost a
  // third of the study's memory again for an answer that only the lumen gives.
  const std::vector<std::uint8_t> bright = brightVoxels(s);
  const Box box = boxAround(
      s.geometry, bright, static_cast<int>(std::ceil(3 * kSmoothingSigmaVoxels)) + kErosionVoxels);
  const FlowSeries mean = meanVelocityIn(s, box);
  const auto inside = lumenVoxels(s.geometry, bright, box, mean.geometry);
  check.lumenVoxels = inside.size();
  check.decidable = inside.size() >= kMinLumenVoxels;
  if (!check.decidable) return check;
  // Smoothed (the score must see the mapping, not the noise), then differenced: J(i, j) =
  // d v_i / d x_j.
  const FlowSeries smooth = gaussianSmooth(mean, kSmoothingSigmaVoxels);
  const GradientField gradient = velocityGradient(mean.geometry, smooth.velocityCmS[0]);
  std::vector<Eigen::Matrix3d> jacobians;
  std::vector<double> norms;
  for (std::size_t v : inside) {
    jacobians.push_back(gradient.at(v));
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
