#include "flowlens/analysis/ProperOrthogonalDecomposition.h"

#include <cmath>
#include <numeric>

#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"

namespace flowlens::analysis {
namespace {

// Snapshot value of frame f, component c, decomposed voxel index k (mean removed if asked).
double snapshot(const FlowSeries& s, const Pod& pod, std::size_t f, int c, std::size_t k) {
  const double v = s.velocityCmS[f][c][pod.voxels[k]];
  return pod.meanSubtracted ? v - pod.mean[c][k] : v;
}

}  // namespace

Pod computePod(const FlowSeries& s, const PodOptions& options) {
  s.checkConsistent();
  const std::size_t frames = s.frameCount();
  if (frames < 2) throw InputError("POD needs at least 2 frames");
  Pod pod;
  pod.meanSubtracted = options.subtractMean;
  for (std::size_t v = 0; v < s.geometry.voxelCount(); ++v) {
    if (!options.mask || (*options.mask)[v]) pod.voxels.push_back(v);
  }
  if (pod.voxels.empty()) throw InputError("POD mask selects no voxel");
  const std::size_t l = pod.voxels.size();
  for (int c = 0; c < 3; ++c) {
    pod.mean[c].assign(l, 0.0f);
    if (!options.subtractMean) continue;
    parallelFor(0, l, [&](std::size_t k) {
      double sum = 0.0;
      for (std::size_t f = 0; f < frames; ++f) sum += s.velocityCmS[f][c][pod.voxels[k]];
      pod.mean[c][k] = static_cast<float>(sum / static_cast<double>(frames));
    });
  }
  // Gram matrix C_ab = sum over voxels and components of x_a x_b, in double.
  Eigen::MatrixXd gram =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(frames), static_cast<Eigen::Index>(frames));
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t a = 0; a < frames; ++a) {
    for (std::size_t b = a; b < frames; ++b) pairs.emplace_back(a, b);
  }
  std::vector<double> values(pairs.size());
  parallelFor(0, pairs.size(), [&](std::size_t p) {
    const auto [a, b] = pairs[p];
    double sum = 0.0;
    for (int c = 0; c < 3; ++c) {
      for (std::size_t k = 0; k < l; ++k)
        sum += snapshot(s, pod, a, c, k) * snapshot(s, pod, b, c, k);
    }
    values[p] = sum;
  });
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto [a, b] = pairs[p];
    gram(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = values[p];
    gram(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(a)) = values[p];
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  const Eigen::Index n = static_cast<Eigen::Index>(frames);
  pod.rightVectors.resize(n, n);
  double total = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) total += std::max(eigen.eigenvalues()[i], 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index k = n - 1 - i;  // descending
    const double lambda = std::max(eigen.eigenvalues()[k], 0.0);
    pod.singularValues.push_back(std::sqrt(lambda));
    pod.energyFraction.push_back(total > 0.0 ? lambda / total : 0.0);
    pod.rightVectors.col(i) = eigen.eigenvectors().col(k);
  }
  return pod;
}

std::size_t modesForEnergy(const Pod& pod, double fraction) {
  if (!(fraction > 0.0 && fraction <= 1.0))
    throw InputError("POD energy fraction must be in (0, 1]");
  double sum = 0.0;
  for (std::size_t i = 0; i < pod.energyFraction.size(); ++i) {
    sum += pod.energyFraction[i];
    if (sum >= fraction - 1e-12) return i + 1;
  }
  return pod.energyFraction.size();
}

std::size_t modesForNoise(const Pod& pod, double noiseSigmaCmS) {
  const double rows = 3.0 * static_cast<double>(pod.voxels.size());
  const double beta = std::min(1.0, static_cast<double>(pod.singularValues.size()) / rows);
  const double lambdaStar =
      std::sqrt(2.0 * (beta + 1.0) +
                8.0 * beta / ((beta + 1.0) + std::sqrt(beta * beta + 14.0 * beta + 1.0)));
  const double threshold = lambdaStar * std::sqrt(rows) * noiseSigmaCmS;
  std::size_t kept = 0;
  while (kept < pod.singularValues.size() && pod.singularValues[kept] > threshold) ++kept;
  return kept;
}

std::vector<double> reconstructInPlace(FlowSeries& s, const Pod& pod, std::size_t modes,
                                       const std::vector<std::uint8_t>* changeMask) {
  const std::size_t frames = s.frameCount();
  modes = std::min(modes, frames);
  // X_hat = X V_M V_M^T: frame n of the result mixes the snapshots with weights P(m, n). Each
  // voxel's course is read into a buffer before it is overwritten, so no copy of the study.
  const Eigen::MatrixXd vm = pod.rightVectors.leftCols(static_cast<Eigen::Index>(modes));
  const Eigen::MatrixXd p = vm * vm.transpose();
  const std::size_t chunks = std::max<std::size_t>(1, std::min<std::size_t>(64, pod.voxels.size()));
  std::vector<std::vector<double>> changeSquared(chunks, std::vector<double>(frames, 0.0));
  parallelFor(0, chunks, [&](std::size_t chunk) {
    std::vector<double> course(frames);
    auto& change = changeSquared[chunk];
    const std::size_t begin = chunk * pod.voxels.size() / chunks;
    const std::size_t end = (chunk + 1) * pod.voxels.size() / chunks;
    for (std::size_t k = begin; k < end; ++k) {
      const bool counted = !changeMask || (*changeMask)[pod.voxels[k]];
      for (int c = 0; c < 3; ++c) {
        for (std::size_t f = 0; f < frames; ++f) course[f] = snapshot(s, pod, f, c, k);
        for (std::size_t f = 0; f < frames; ++f) {
          double value = pod.meanSubtracted ? pod.mean[c][k] : 0.0;
          for (std::size_t m = 0; m < frames; ++m)
            value += p(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(f)) * course[m];
          float& stored = s.velocityCmS[f][c][pod.voxels[k]];
          const double d = static_cast<float>(value) - stored;
          if (counted) change[f] += d * d;
          stored = static_cast<float>(value);
        }
      }
    }
  });
  s.provenance.notes.push_back("POD reconstruction from " + std::to_string(modes) + " modes" +
                               (pod.meanSubtracted ? " and the temporal mean" : ""));
  std::vector<double> change(frames, 0.0);
  for (std::size_t f = 0; f < frames; ++f) {
    for (const auto& part : changeSquared) change[f] += part[f];
    change[f] = std::sqrt(change[f]);
  }
  return change;
}

FlowSeries reconstruct(const FlowSeries& s, const Pod& pod, std::size_t modes) {
  FlowSeries out = s;
  reconstructInPlace(out, pod, modes);
  return out;
}

std::vector<double> changePerFrame(const FlowSeries& original, const FlowSeries& filtered,
                                   const std::vector<std::uint8_t>* mask) {
  std::vector<double> change(original.frameCount(), 0.0);
  for (std::size_t f = 0; f < change.size(); ++f) {
    double sum = 0.0;
    for (int c = 0; c < 3; ++c) {
      for (std::size_t v = 0; v < original.geometry.voxelCount(); ++v) {
        if (mask && !(*mask)[v]) continue;
        const double d = filtered.velocityCmS[f][c][v] - original.velocityCmS[f][c][v];
        sum += d * d;
      }
    }
    change[f] = std::sqrt(sum);
  }
  return change;
}

}  // namespace flowlens::analysis
