#include "flowlens/preprocess/EddyCurrentCorrection.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "EdgeBands.h"
#include "RobustFit.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"

namespace flowlens::preprocess {
namespace {

constexpr std::size_t kVoxelsPerCoefficient = 50;
constexpr double kMaxCondition = 1e10;  // of the Gram matrix; double precision keeps ~6 digits

// Static voxels that follow another background (a fold-over band: tissue from beyond the field
// of view, with that place's background phase; steady flow the temporal test let through) are
// too noisy one by one (about 2 cm/s at tissue SNR 7.5 and 20 frames) to tell from the rest,
// but their offset is spatially coherent. So after the edge bands are out (src/EdgeBands.h), the
// rows are averaged over blocks of kBlockVoxels^3 voxels, the blocks are fitted robustly
// (src/RobustFit.h: MSAC, then bisquare weights), and every voxel of a block the fit rejects is
// left out of the final least-squares fit.
constexpr int kBlockVoxels = 4;
constexpr std::size_t kMinVoxelsPerBlock = 8;  // blocks with fewer are kept unjudged
constexpr int kFringePasses = 2;
constexpr double kVoxelOutlierSigmas = 5.0;

bool wellConditioned(const Eigen::MatrixXd& gram) {
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(gram, Eigen::EigenvaluesOnly).eigenvalues();
  return eigenvalues.minCoeff() > eigenvalues.maxCoeff() / kMaxCondition;
}

// Rows of `keep` already 0 (edge bands) take no part; the blocks' rejections are added to it.
void rejectBlocksThatDisagree(const VolumeGeometry& g, const std::vector<std::size_t>& voxels,
                              const std::vector<double>& meanVariance, const Eigen::MatrixXd& a,
                              const Eigen::MatrixXd& b, Eigen::VectorXd& keep) {
  const std::array<int, 3> blocks = {(g.size[0] + kBlockVoxels - 1) / kBlockVoxels,
                                     (g.size[1] + kBlockVoxels - 1) / kBlockVoxels,
                                     (g.size[2] + kBlockVoxels - 1) / kBlockVoxels};
  auto blockOf = [&](std::size_t v) {
    const auto [i, j, k] = g.ijkOf(v);
    return static_cast<std::size_t>((k / kBlockVoxels * blocks[1] + j / kBlockVoxels) * blocks[0] +
                                    i / kBlockVoxels);
  };
  const std::size_t blockCount = static_cast<std::size_t>(blocks[0]) * blocks[1] * blocks[2];
  std::vector<std::size_t> members(blockCount, 0);
  std::vector<double> summedVariance(blockCount, 0.0);
  for (std::size_t r = 0; r < voxels.size(); ++r) {
    if (keep[static_cast<Eigen::Index>(r)] == 0.0) continue;
    ++members[blockOf(voxels[r])];
    summedVariance[blockOf(voxels[r])] += meanVariance[r];
  }
  std::vector<Eigen::Index> row(blockCount, -1);  // block -> row of the block system
  Eigen::Index rows = 0;
  for (std::size_t q = 0; q < blockCount; ++q)
    if (members[q] >= kMinVoxelsPerBlock) row[q] = rows++;
  if (rows < 2 * a.cols()) return;  // too few blocks to judge: nothing is left out
  Eigen::MatrixXd blockA = Eigen::MatrixXd::Zero(rows, a.cols());
  Eigen::MatrixXd blockB = Eigen::MatrixXd::Zero(rows, b.cols());
  for (std::size_t r = 0; r < voxels.size(); ++r) {
    const std::size_t q = blockOf(voxels[r]);
    if (row[q] < 0 || keep[static_cast<Eigen::Index>(r)] == 0.0) continue;
    const auto weight = 1.0 / static_cast<double>(members[q]);
    blockA.row(row[q]) += weight * a.row(static_cast<Eigen::Index>(r));
    blockB.row(row[q]) += weight * b.row(static_cast<Eigen::Index>(r));
  }
  // Scaled to unit noise: the robust fit's MSAC cost and cut-off assume rows of equal noise.
  // Unscaled, it would favour the quiet rows: large blocks, bright tissue, and a band whose
  // folded signal adds to the tissue's (half the phase noise), which then pulls the fit.
  for (std::size_t q = 0; q < blockCount; ++q) {
    if (row[q] < 0) continue;
    const auto count = static_cast<double>(members[q]);
    const double scale = count / std::sqrt(std::max(summedVariance[q], 1e-12));
    blockA.row(row[q]) *= scale;
    blockB.row(row[q]) *= scale;
  }
  // Blocks of a thin slab (one block deep) cannot tell the terms along it apart: not judged.
  if (!wellConditioned(blockA.transpose() * blockA)) return;
  const detail::RobustFitResult robust = detail::robustLeastSquares(blockA, blockB);
  std::vector<std::uint8_t> rejected(blockCount, 0);
  for (std::size_t q = 0; q < blockCount; ++q)
    rejected[q] = row[q] >= 0 && robust.weights[row[q]] == 0.0;
  // A band's offset fades towards its inner edge, where single blocks pass the test: a judged
  // block next to two or more rejected ones goes too (kFringePasses times). Isolated rejections
  // (noise) spread no further.
  for (int pass = 0; pass < kFringePasses; ++pass) {
    std::vector<std::uint8_t> grown = rejected;
    for (int k = 0; k < blocks[2]; ++k)
      for (int j = 0; j < blocks[1]; ++j)
        for (int i = 0; i < blocks[0]; ++i) {
          const auto q = static_cast<std::size_t>((k * blocks[1] + j) * blocks[0] + i);
          if (rejected[q] || row[q] < 0) continue;
          int near = 0;
          const int steps[6][3] = {{-1, 0, 0}, {1, 0, 0},  {0, -1, 0},
                                   {0, 1, 0},  {0, 0, -1}, {0, 0, 1}};
          for (const auto& d : steps) {
            const int x = i + d[0], y = j + d[1], z = k + d[2];
            if (x < 0 || y < 0 || z < 0 || x >= blocks[0] || y >= blocks[1] || z >= blocks[2])
              continue;
            near += rejected[static_cast<std::size_t>((z * blocks[1] + y) * blocks[0] + x)];
          }
          grown[q] = near >= 2;
        }
    rejected.swap(grown);
  }
  for (std::size_t r = 0; r < voxels.size(); ++r)
    if (rejected[blockOf(voxels[r])]) keep[static_cast<Eigen::Index>(r)] = 0.0;
}

// Leaves out the edge bands' voxels (keep = 0) and lists the bands with their voxel counts.
std::vector<EdgeBand> rejectEdgeBands(const VolumeGeometry& g,
                                      const std::vector<std::size_t>& voxels,
                                      const std::vector<double>& meanVariance,
                                      const Eigen::MatrixXd& b, Eigen::VectorXd& keep) {
  std::vector<EdgeBand> bands = detail::findEdgeBands(g, voxels, b, meanVariance);
  for (std::size_t r = 0; r < voxels.size(); ++r) {
    const std::array<int, 3> ijk = g.ijkOf(voxels[r]);
    for (EdgeBand& band : bands) {  // a voxel in two bands (a corner) counts in the first
      if (!detail::inBand(band, g.size, ijk)) continue;
      ++band.voxels;
      keep[static_cast<Eigen::Index>(r)] = 0.0;
      break;
    }
  }
  return bands;
}

// Whether the rows of `a` with weight 1 in `keep` determine every coefficient: at least
// kVoxelsPerCoefficient per coefficient, and a Gram matrix with a condition number below
// kMaxCondition.
bool determines(const Eigen::MatrixXd& a, const Eigen::VectorXd& keep) {
  if (keep.sum() < static_cast<double>(kVoxelsPerCoefficient * static_cast<std::size_t>(a.cols())))
    return false;
  return wellConditioned(a.transpose() * keep.asDiagonal() * a);
}

}  // namespace

Eigen::Vector3d EddyFit::backgroundAt(const Eigen::Vector3d& lps) const {
  std::array<double, 20> m{};
  evaluateMonomials(exponents, frame.normalise(lps), m.data());
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int c = 0; c < 3; ++c) {
    for (std::size_t k = 0; k < exponents.size(); ++k) b[c] += coefficientsCmS[c][k] * m[k];
  }
  return b;
}

EddyFit fitEddyCurrents(const FlowSeries& s, const EddyOptions& o, const Progress& progress) {
  if (o.order < 0 || o.order > 3) {
    throw InputError("eddy-current order must be 0 to 3, got " + std::to_string(o.order));
  }
  progress.report("fitting eddy currents", 0.0);
  const auto& g = s.geometry;
  EddyFit fit;
  fit.order = o.order;
  fit.frame = normalisedFrameOf(g);
  fit.exponents = monomialExponents(o.order);
  fit.staticMask = staticTissueMask(s, o.mask);
  const std::size_t terms = fit.exponents.size();

  std::vector<std::size_t> voxels;
  for (std::size_t v = 0; v < fit.staticMask.size(); ++v) {
    if (fit.staticMask[v]) voxels.push_back(v);
  }
  fit.staticVoxels = voxels.size();
  fit.staticFraction = static_cast<double>(voxels.size()) / static_cast<double>(g.voxelCount());
  std::ostringstream percent;
  percent.precision(1);
  percent << std::fixed << 100.0 * fit.staticFraction;
  if (voxels.size() < kVoxelsPerCoefficient * terms) {
    throw EddyFitRefused("eddy-current fit of order " + std::to_string(o.order) +
                         " refused: the static "
                         "tissue mask has " +
                         std::to_string(voxels.size()) + " voxels (" + percent.str() +
                         " % of the field of view), fewer than " +
                         std::to_string(kVoxelsPerCoefficient) + " per coefficient (" +
                         std::to_string(terms) +
                         " coefficients); use a lower "
                         "--eddy-order or relax the static-tissue thresholds");
  }

  // Design matrix over the static voxels and their time-averaged velocity (double).
  const std::size_t n = voxels.size();
  Eigen::MatrixXd a(n, static_cast<Eigen::Index>(terms));
  Eigen::MatrixXd b(n, 3);
  std::vector<double> meanVariance(n);  // noise variance of each row of b, cm^2/s^2
  const double quantisationStep = s.phaseQuantisationStepCmS();
  const auto frames = static_cast<double>(s.frameCount());
  const double quantisationVariance = quantisationStep * quantisationStep / 12.0 / frames;
  parallelFor(0, n, [&](std::size_t r) {
    const std::size_t v = voxels[r];
    const auto [i, j, k] = g.ijkOf(v);
    std::array<double, 20> m{};
    evaluateMonomials(fit.exponents, fit.frame.normalise(g.lpsFromIjk(Eigen::Vector3d(i, j, k))),
                      m.data());
    for (std::size_t t = 0; t < terms; ++t)
      a(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t)) = m[t];
    double spread = 0.0;
    for (int c = 0; c < 3; ++c) {
      double sum = 0.0, squares = 0.0;
      for (std::size_t f = 0; f < s.frameCount(); ++f) {
        const double x = s.velocityCmS[f][c][v];
        sum += x;
        squares += x * x;
      }
      const double mean = sum / frames;
      b(static_cast<Eigen::Index>(r), c) = mean;
      spread += std::max(squares / frames - mean * mean, 0.0);
    }
    // Of the time average: the frame-to-frame variance / frames, averaged over the components,
    // and at least a 12-bit quantisation step's (noiseless or single-frame data).
    meanVariance[r] = std::max(spread / 3.0 / std::max(frames - 1.0, 1.0), quantisationVariance);
  });
  if (!determines(a, Eigen::VectorXd::Ones(static_cast<Eigen::Index>(n)))) {
    throw EddyFitRefused("eddy-current fit of order " + std::to_string(o.order) +
                         " refused: the static "
                         "tissue (" +
                         percent.str() +
                         " % of the field of view) does not spread far enough "
                         "to determine all " +
                         std::to_string(terms) + " coefficients; use a lower --eddy-order");
  }

  progress.throwIfCancelled();
  progress.report("fitting eddy currents", 0.5);
  Eigen::VectorXd keep = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(n));
  Eigen::MatrixXd coefficients;
  if (o.robust) {
    fit.edgeBands = rejectEdgeBands(g, voxels, meanVariance, b, keep);
    rejectBlocksThatDisagree(g, voxels, meanVariance, a, b, keep);
    // Then single voxels far off the fit (steady flow that the temporal test took for static
    // tissue, at the edge of blocks the block test kept), at a cut-off no noise reaches.
    coefficients = detail::rejectOutlierRows(a, b, keep, kVoxelOutlierSigmas);
    fit.rejectedVoxels = static_cast<std::size_t>((keep.array() == 0.0).count());
    if (!determines(a, keep)) {  // what is left cannot carry the order: fit every static voxel
      keep.setOnes();
      fit.edgeBands.clear();
      fit.rejectedVoxels = 0;
      fit.robustFitFellBack = true;
      coefficients = detail::weightedLeastSquares(a, b, keep);
    }
  } else {
    coefficients = detail::weightedLeastSquares(a, b, keep);
  }
  const double kept = std::max(keep.sum(), 1.0);
  for (int c = 0; c < 3; ++c) {
    const Eigen::VectorXd column = coefficients.col(c);
    fit.coefficientsCmS[c].assign(column.data(), column.data() + column.size());
    fit.residualRmsCmS[c] =
        std::sqrt((b.col(c) - a * column).cwiseProduct(keep).squaredNorm() / kept);
  }
  // The mask says what the fit used.
  for (std::size_t r = 0; r < n; ++r)
    if (keep[static_cast<Eigen::Index>(r)] == 0.0) fit.staticMask[voxels[r]] = 0;
  fit.staticVoxels -= fit.rejectedVoxels;
  fit.staticFraction = static_cast<double>(fit.staticVoxels) / static_cast<double>(g.voxelCount());
  progress.report("fitting eddy currents", 1.0);
  return fit;
}

void subtractEddyCurrents(FlowSeries& s, const EddyFit& fit) {
  const auto& g = s.geometry;
  const std::size_t n = g.voxelCount();
  std::array<std::vector<float>, 3> background;
  for (auto& b : background) b.resize(n);
  parallelFor(0, static_cast<std::size_t>(g.size[2]), [&](std::size_t k) {
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t v = g.linearIndex(i, j, static_cast<int>(k));
        const Eigen::Vector3d b =
            fit.backgroundAt(g.lpsFromIjk(Eigen::Vector3d(i, j, static_cast<double>(k))));
        for (int c = 0; c < 3; ++c) background[c][v] = static_cast<float>(b[c]);
      }
    }
  });
  for (auto& frame : s.velocityCmS) {
    parallelFor(0, n, [&](std::size_t v) {
      for (int c = 0; c < 3; ++c) frame[c][v] -= background[c][v];
    });
  }
}

}  // namespace flowlens::preprocess
