#include "flowlens/analysis/DivergenceFreeProjection.h"

#include <array>

#include "flowlens/core/ParallelFor.h"
#include "flowlens/preprocess/NeumannPoisson.h"
#include "flowlens/preprocess/NoiseEstimate.h"

namespace flowlens::analysis {
namespace {

// The step to a voxel's neighbour along axis d, and whether it has one before and after.
struct AxisNeighbours {
  std::size_t step;
  bool before, after;
};
AxisNeighbours neighbours(const VolumeGeometry& g, const std::array<int, 3>& ijk, int d) {
  const auto axis = static_cast<std::size_t>(d);
  const std::array<std::size_t, 3> steps{1, static_cast<std::size_t>(g.size[0]),
                                         static_cast<std::size_t>(g.size[0]) * g.size[1]};
  return {steps[axis], ijk[axis] > 0, ijk[axis] < g.size[axis] - 1};
}

// Half the difference of a value's neighbours along one axis, a neighbour beyond the grid's face
// being the voxel itself: the central difference times the spacing. It is the divergence
// through the two faces of velocity component f (a face's velocity the mean of its cells'), and
// the gradient of a potential with mirrored faces.
double halfDifference(const std::vector<float>& f, std::size_t i, const AxisNeighbours& n) {
  const double after = n.after ? f[i + n.step] : f[i];
  const double before = n.before ? f[i - n.step] : f[i];
  return 0.5 * (after - before);
}

// The voxels whose divergence is taken away: those of the signal whose neighbours up to
// kWallReachVoxels away along each axis are on the grid, in the signal and on their side of the
// vessel's wall (see the header).
std::vector<std::uint8_t> divergenceVoxels(const VolumeGeometry& g,
                                           const std::vector<std::uint8_t>& signal,
                                           const std::vector<std::uint8_t>& vessel) {
  // Whether every voxel within `reach` steps along each axis is on the grid, in the signal and on
  // the same side of the vessel's wall as voxel i.
  const auto clear = [&](std::size_t i, int reach) {
    const auto ijk = g.ijkOf(i);
    for (int d = 0; d < 3; ++d) {
      const auto n = neighbours(g, ijk, d);
      const auto axis = static_cast<std::size_t>(d);
      if (ijk[axis] < reach || ijk[axis] >= g.size[axis] - reach) return false;
      for (int k = 1; k <= reach; ++k)
        for (const std::size_t j : {i - k * n.step, i + k * n.step})
          if (!signal[j] || vessel[j] != vessel[i]) return false;
    }
    return true;
  };
  std::vector<std::uint8_t> out(g.voxelCount());
  parallelFor(0, out.size(),
              [&](std::size_t i) { out[i] = signal[i] && clear(i, kWallReachVoxels); });
  return out;
}

// One frame's velocity along the grid's axes, 0 outside `signal`.
std::array<std::vector<float>, 3> gridAxisVelocity(const std::array<FloatVolume, 3>& v,
                                                   const Eigen::Matrix3d& axes,
                                                   const std::vector<std::uint8_t>& signal) {
  std::array<std::vector<float>, 3> out;
  for (auto& c : out) c.resize(signal.size());
  parallelFor(0, signal.size(), [&](std::size_t i) {
    const Eigen::Vector3d lps(v[0][i], v[1][i], v[2][i]);
    for (int d = 0; d < 3; ++d)
      out[static_cast<std::size_t>(d)][i] =
          signal[i] ? static_cast<float>(axes.col(d).dot(lps)) : 0.0f;
  });
  return out;
}

// One projection of one frame: the potential of the divergence at `divergenceAt`, its gradient
// taken from the velocity of the `signal` voxels.
void projectOnce(std::array<FloatVolume, 3>& v, const VolumeGeometry& g,
                 const std::vector<std::uint8_t>& signal,
                 const std::vector<std::uint8_t>& divergenceAt) {
  const Eigen::Vector3d& h = g.spacingMm;
  const auto u = gridAxisVelocity(v, g.direction, signal);
  std::vector<float> potential(g.voxelCount());
  parallelFor(0, potential.size(), [&](std::size_t i) {
    if (!divergenceAt[i]) return;  // 0 from the constructor
    const auto ijk = g.ijkOf(i);
    double divergence = 0.0;
    for (int d = 0; d < 3; ++d)
      divergence += halfDifference(u[static_cast<std::size_t>(d)], i, neighbours(g, ijk, d)) / h[d];
    potential[i] = static_cast<float>(divergence);
  });
  preprocess::solveNeumannPoissonInPlace(
      potential.data(),
      {g.size, {1.0 / (h[0] * h[0]), 1.0 / (h[1] * h[1]), 1.0 / (h[2] * h[2])}, 1, 0.0});
  parallelFor(0, potential.size(), [&](std::size_t i) {
    if (!signal[i]) return;
    const auto ijk = g.ijkOf(i);
    Eigen::Vector3d gradientLps = Eigen::Vector3d::Zero();
    for (int d = 0; d < 3; ++d)
      gradientLps +=
          g.direction.col(d) * (halfDifference(potential, i, neighbours(g, ijk, d)) / h[d]);
    for (std::size_t c = 0; c < 3; ++c)
      v[c][i] -= static_cast<float>(gradientLps[static_cast<Eigen::Index>(c)]);
  });
}

}  // namespace

std::vector<std::uint8_t> signalVoxels(const FlowSeries& s,
                                       const std::vector<std::uint8_t>& vessel) {
  const auto stats = preprocess::magnitudeStatistics(s);
  std::vector<std::uint8_t> out(s.geometry.voxelCount(), 1);
  if (stats.noiseSigma <= 0.0) return out;
  const double level = kSignalNoiseRatio * stats.noiseSigma;
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = vessel[v] || stats.mean[v] >= level;
  return out;
}

void projectDivergenceFree(FlowSeries& s, const std::vector<std::uint8_t>& signal,
                           const std::vector<std::uint8_t>& vessel, const Progress& progress) {
  const auto divergenceAt = divergenceVoxels(s.geometry, signal, vessel);
  for (std::size_t f = 0; f < s.frameCount(); ++f) {
    progress.throwIfCancelled();
    progress.report("divergence-free filter", double(f) / double(s.frameCount()));
    for (int pass = 0; pass < kProjectionPasses; ++pass)
      projectOnce(s.velocityCmS[f], s.geometry, signal, divergenceAt);
  }
  progress.report("divergence-free filter", 1.0);
}

}  // namespace flowlens::analysis
