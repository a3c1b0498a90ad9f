#include "flowlens/phantom/VortexTruth.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "flowlens/core/ParallelFor.h"

namespace flowlens::phantom {
namespace {

constexpr double kStepMm = 1e-3;
constexpr double kPerMmToPerS = 10.0;  // (cm/s) / mm = 10 / s

// The 26 offsets of a voxel's neighbourhood and the voxel itself, visited by `visit(index)`.
template <typename Visit>
void forNeighbourhood(const VolumeGeometry& g, std::size_t v, const Visit& visit) {
  const auto [i, j, k] = g.ijkOf(v);
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int a = i + di, b = j + dj, c = k + dk;
        if (a < 0 || b < 0 || c < 0 || a >= g.size[0] || b >= g.size[1] || c >= g.size[2]) continue;
        visit(g.linearIndex(a, b, c));
      }
}

}  // namespace

Eigen::Matrix3d trueVelocityGradient(const FlowPhantom& phantom, const Eigen::Vector3d& lps,
                                     double phase) {
  Eigen::Matrix3d j;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d h = kStepMm * Eigen::Vector3d::Unit(axis);
    j.col(axis) = (phantom.velocityCmS(lps + h, phase) - phantom.velocityCmS(lps - h, phase)) /
                  (2.0 * kStepMm) * kPerMmToPerS;
  }
  return j;
}

FloatVolume trueLambda2(const FlowPhantom& phantom, const VolumeGeometry& g, double phase) {
  FloatVolume out(g.voxelCount(), 0.0f);
  parallelFor(0, static_cast<std::size_t>(g.size[2]), [&](std::size_t k) {
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const Eigen::Vector3d x = g.lpsFromIjk(Eigen::Vector3d(i, j, static_cast<double>(k)));
        if (!phantom.insideLumen(x)) continue;
        const Eigen::Matrix3d grad = trueVelocityGradient(phantom, x, phase);
        const Eigen::Matrix3d s = 0.5 * (grad + grad.transpose());
        const Eigen::Matrix3d w = 0.5 * (grad - grad.transpose());
        const Eigen::Vector3d eigen =
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s * s + w * w, Eigen::EigenvaluesOnly)
                .eigenvalues();  // ascending
        out[g.linearIndex(i, j, static_cast<int>(k))] = static_cast<float>(eigen[1]);
      }
  });
  return out;
}

std::vector<std::vector<std::uint8_t>> trueVortexMasks(const FlowPhantom& phantom,
                                                       const VolumeGeometry& g, std::size_t frames,
                                                       double fraction) {
  if (!(fraction > 0.0 && fraction < 1.0))
    throw std::invalid_argument("trueVortexMasks: the fraction must lie in (0, 1)");
  std::vector<FloatVolume> lambda2;
  double extreme = 0.0;
  for (std::size_t f = 0; f < frames; ++f) {
    lambda2.push_back(
        trueLambda2(phantom, g, static_cast<double>(f) / static_cast<double>(frames)));
    extreme = std::min(extreme, static_cast<double>(*std::min_element(lambda2.back().begin(),
                                                                      lambda2.back().end())));
  }
  std::vector<std::vector<std::uint8_t>> masks(frames,
                                               std::vector<std::uint8_t>(g.voxelCount(), 0));
  if (extreme >= 0.0) return masks;  // no vortex anywhere in the cycle
  for (std::size_t f = 0; f < frames; ++f)
    for (std::size_t v = 0; v < g.voxelCount(); ++v)
      masks[f][v] = lambda2[f][v] < fraction * extreme;
  return masks;
}

std::vector<std::vector<std::vector<std::uint8_t>>> trueVortexMasksPerVortex(
    const FlowPhantom& phantom, const VolumeGeometry& g, std::size_t frames, double fraction) {
  const auto components = phantom.vortexComponents();
  if (components.empty()) return {trueVortexMasks(phantom, g, frames, fraction)};
  std::vector<std::vector<std::vector<std::uint8_t>>> out;
  for (const auto& c : components) out.push_back(trueVortexMasks(*c, g, frames, fraction));
  return out;
}

VortexDetectionScore scoreVortexDetection(const VolumeGeometry& g,
                                          const std::vector<std::uint8_t>& truth,
                                          const std::vector<std::uint8_t>& detected) {
  if (truth.size() != g.voxelCount() || detected.size() != g.voxelCount())
    throw std::invalid_argument("scoreVortexDetection: masks of another size than the grid");
  VortexDetectionScore score;
  std::vector<std::uint8_t> confirmed(detected.size(), 0);
  for (std::size_t v = 0; v < truth.size(); ++v) {
    score.trueVoxels += truth[v] != 0;
    score.recalled += truth[v] && detected[v];
    if (!detected[v]) continue;
    ++score.detectedVoxels;
    forNeighbourhood(g, v, [&](std::size_t w) { confirmed[v] = confirmed[v] || truth[w]; });
    score.confirmed += confirmed[v];
  }
  // Regions: flood fill over the detected voxels (26-connected).
  std::vector<std::uint8_t> seen(detected.size(), 0);
  std::vector<std::size_t> stack;
  for (std::size_t v = 0; v < detected.size(); ++v) {
    if (!detected[v] || seen[v]) continue;
    bool anyConfirmed = false;
    stack.push_back(v);
    seen[v] = 1;
    while (!stack.empty()) {
      const std::size_t u = stack.back();
      stack.pop_back();
      anyConfirmed = anyConfirmed || confirmed[u];
      forNeighbourhood(g, u, [&](std::size_t w) {
        if (detected[w] && !seen[w]) {
          seen[w] = 1;
          stack.push_back(w);
        }
      });
    }
    score.falseRegions += !anyConfirmed;
  }
  return score;
}

}  // namespace flowlens::phantom
