#include "flowlens/analysis/WallShearStress.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "flowlens/core/Error.h"
#include "flowlens/core/Geometry.h"
#include "flowlens/core/ParallelFor.h"

namespace flowlens::analysis {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
// The wall is capped where the vessel leaves the grid: no profile within this many voxels of a
// face (the mask's Gaussian and the surface's smoothing reach about that far).
constexpr double kCapVoxels = 1.5;
// How far from the inward normal a voxel may lie and still be part of its profile: with the depth
// of 2 voxels, about 14 voxels a fit.
constexpr double kAcrossVoxels = 1.5;
constexpr double kWallStepsPerVoxel = 8.0;  // the no-slip wall's candidate depths
// A voxel outside the wall is part of the profile with at least this share of the magnitude of
// the lumen's (its median over the profile's voxels inside the wall, each averaged over frames).
constexpr double kSignalShareOutside = 0.25;
// (cm/s)/mm = 10 1/s, and mPa s = 1e-3 Pa s: viscosity (mPa s) x slope ((cm/s)/mm) x this = Pa.
constexpr double kPaPerMPaSTimesSlope = 1e-2;

bool nearGridFace(const VolumeGeometry& g, const Eigen::Vector3d& ijk) {
  for (int a = 0; a < 3; ++a)
    if (ijk[a] < kCapVoxels || ijk[a] > g.size[a] - 1 - kCapVoxels) return true;
  return false;
}

// The voxels of one vertex's profile: within `acrossMm` of its normal line and from `outwardMm`
// outside the wall to `depthMm` inside it; inside the wall only those of the lumen (so that a
// profile stops where it crosses the vessel), outside it any (the slow layer the mask may have
// left out, or the tissue beyond the true wall). Depths along the inward normal, mm.
struct ProfileVoxels {
  std::vector<double> depthMm;
  std::vector<std::size_t> index;
};

// The mean magnitude of a voxel over the frames (0 without magnitude images).
double meanMagnitude(const FlowSeries& series, std::size_t index) {
  double sum = 0.0;
  for (const auto& frame : series.magnitude)
    if (index < frame.size()) sum += frame[index];
  return series.magnitude.empty() ? 0.0 : sum / double(series.magnitude.size());
}

ProfileVoxels profileVoxels(const FlowSeries& series, const std::vector<std::uint8_t>& lumen,
                            const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                            double depthMm, double outwardMm, double acrossMm) {
  const VolumeGeometry& g = series.geometry;
  ProfileVoxels out;
  const Eigen::Vector3d middle = g.ijkFromLps(point - 0.5 * (depthMm - outwardMm) * normal);
  const double reach = 0.5 * (depthMm + outwardMm) + acrossMm;
  std::array<int, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    const double r = reach / g.spacingMm[a];
    lo[a] = std::max(0, int(std::floor(middle[a] - r)));
    hi[a] = std::min(g.size[a] - 1, int(std::ceil(middle[a] + r)));
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const std::size_t index = g.linearIndex(i, j, k);
        const Eigen::Vector3d offset = g.lpsFromIjk(Eigen::Vector3d(i, j, k)) - point;
        const double d = -offset.dot(normal);
        if (d < -outwardMm || d > depthMm || (offset + d * normal).norm() > acrossMm) continue;
        if (d > 0.0 && !lumen[index]) continue;
        out.depthMm.push_back(d);
        out.index.push_back(index);
      }
  // Outside the wall, leave out what has too little signal to be blood or tissue (air, lung):
  // its phase is noise, not a still wall.
  std::vector<double> magnitude(out.index.size()), inside;
  for (std::size_t v = 0; v < out.index.size(); ++v) {
    magnitude[v] = meanMagnitude(series, out.index[v]);
    if (out.depthMm[v] > 0.0) inside.push_back(magnitude[v]);
  }
  if (inside.empty()) return out;
  std::nth_element(inside.begin(), inside.begin() + std::ptrdiff_t(inside.size() / 2),
                   inside.end());
  const double least = kSignalShareOutside * inside[inside.size() / 2];
  ProfileVoxels kept;
  for (std::size_t v = 0; v < out.index.size(); ++v)
    if (out.depthMm[v] > 0.0 || magnitude[v] >= least) {
      kept.depthMm.push_back(out.depthMm[v]);
      kept.index.push_back(out.index[v]);
    }
  return kept;
}

// The least-squares fit of one frame's tangential profile with no slip at depth `wallMm`: deeper
// voxels u = a s + b s^2 (s = d - wallMm), the others u = 0. Its squared residual and its slope a
// at the wall, (cm/s)/mm; not valid with fewer than 3 voxels beyond the wall.
struct NoSlipFit {
  double residual = 0.0;
  Eigen::Vector3d slope = Eigen::Vector3d::Zero();
  bool valid = false;
};

NoSlipFit fitWithWallAt(const std::vector<double>& depthMm,
                        const std::vector<Eigen::Vector3d>& tangential, double wallMm) {
  NoSlipFit fit;
  double s2 = 0, s3 = 0, s4 = 0, squares = 0;
  Eigen::Vector3d su = Eigen::Vector3d::Zero(), s2u = Eigen::Vector3d::Zero();
  int beyond = 0;
  for (std::size_t v = 0; v < depthMm.size(); ++v) {
    const Eigen::Vector3d& u = tangential[v];
    squares += u.squaredNorm();
    const double s = depthMm[v] - wallMm;
    if (s <= 0.0) continue;
    s2 += s * s;
    s3 += s * s * s;
    s4 += s * s * s * s;
    su += s * u;
    s2u += s * s * u;
    ++beyond;
  }
  const double determinant = s2 * s4 - s3 * s3;
  if (beyond < 3 || !(determinant > 1e-12 * s4 * s4)) return fit;
  const Eigen::Vector3d a = (s4 * su - s3 * s2u) / determinant;
  const Eigen::Vector3d b = (s2 * s2u - s3 * su) / determinant;
  // Least squares leaves sum u^2 - (a . sum s u + b . sum s^2 u) unexplained.
  fit.residual = squares - a.dot(su) - b.dot(s2u);
  fit.slope = a;
  fit.valid = true;
  return fit;
}

// The slope at the wall of each of `frames` at one vertex, (cm/s)/mm, NaN without a profile. The
// no-slip wall is where the fit of the frames' mean profile leaves the least residual, among
// depths from `searchMm` outside the segmented wall to half that inside it, an eighth of a voxel
// apart: the segmentation's wall may miss the slow layer by a fraction of a voxel, and no slip at
// a wall placed inside the lumen would steepen the profile.
std::vector<Eigen::Vector3d> wallSlopes(const FlowSeries& series,
                                        const std::vector<std::size_t>& frames,
                                        const std::vector<std::uint8_t>& lumen,
                                        const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                        const WallShearParameters& parameters) {
  const VolumeGeometry& g = series.geometry;
  std::vector<Eigen::Vector3d> slopes(frames.size(), Eigen::Vector3d::Constant(kNaN));
  if (nearGridFace(g, g.ijkFromLps(point))) return slopes;
  const double voxel = g.spacingMm.minCoeff();
  const double searchMm = parameters.wallSearchVoxels * voxel;
  const ProfileVoxels profile =
      profileVoxels(series, lumen, point, normal, parameters.profileDepthVoxels * voxel, searchMm,
                    kAcrossVoxels * voxel);
  std::vector<std::vector<Eigen::Vector3d>> tangential(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (const std::size_t index : profile.index) {
      const auto& v = series.velocityCmS[frames[f]];
      const Eigen::Vector3d u(v[0][index], v[1][index], v[2][index]);
      tangential[f].push_back(u - normal * normal.dot(u));
    }
  // The wall from the frames' mean profile: its noise is the frames' over the root of their
  // number, and a pulsatile flow's mean (its steady part) still has no slip at the wall.
  std::vector<Eigen::Vector3d> mean(profile.index.size(), Eigen::Vector3d::Zero());
  for (const auto& frame : tangential)
    for (std::size_t v = 0; v < mean.size(); ++v) mean[v] += frame[v] / double(frames.size());
  const int steps = int(std::lround(searchMm / (voxel / kWallStepsPerVoxel)));
  double bestResidual = std::numeric_limits<double>::infinity();
  std::optional<double> wallMm;
  for (int step = -steps; step <= steps / 2; ++step) {
    const double candidate = step * voxel / kWallStepsPerVoxel;
    const NoSlipFit fit = fitWithWallAt(profile.depthMm, mean, candidate);
    if (!fit.valid || !(fit.residual < bestResidual)) continue;
    bestResidual = fit.residual;
    wallMm = candidate;
  }
  if (!wallMm) return slopes;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const NoSlipFit fit = fitWithWallAt(profile.depthMm, tangential[f], *wallMm);
    if (fit.valid) slopes[f] = fit.slope;
  }
  return slopes;
}

void checkInputs(const FlowSeries& series, const TriangleMesh& wall,
                 const std::vector<std::uint8_t>& lumen, const WallShearParameters& parameters,
                 const BloodProperties& blood) {
  if (wall.normals.size() != wall.pointsLps.size())
    throw InputError("wall shear stress: the wall needs one normal per point");
  if (!(blood.viscosityMPaS > 0.0))
    throw InputError("wall shear stress: the viscosity must be positive");
  if (!(parameters.profileDepthVoxels >= 0.75))
    throw InputError("wall shear stress: the profile must reach at least 0.75 voxel deep");
  if (!(parameters.wallSearchVoxels >= 0.0 && parameters.wallSearchVoxels <= 3.0))
    throw InputError("wall shear stress: the wall search must be 0 to 3 voxels");
  if (lumen.size() != series.geometry.voxelCount())
    throw InputError("wall shear stress: the lumen mask does not match the grid");
}

// [frame][vertex] of `frames`, Pa.
std::vector<std::vector<Eigen::Vector3f>> wallShearOfFrames(
    const FlowSeries& series, const TriangleMesh& wall, const std::vector<std::uint8_t>& lumen,
    const std::vector<std::size_t>& frames, const WallShearParameters& parameters,
    const BloodProperties& blood, const Progress& progress) {
  checkInputs(series, wall, lumen, parameters, blood);
  const double toPa = blood.viscosityMPaS * kPaPerMPaSTimesSlope;
  std::vector<std::vector<Eigen::Vector3f>> out(
      frames.size(), std::vector<Eigen::Vector3f>(wall.pointsLps.size()));
  constexpr std::size_t kChunk = 2048;  // vertices between progress reports
  for (std::size_t first = 0; first < wall.pointsLps.size(); first += kChunk) {
    progress.throwIfCancelled();
    progress.report("wall shear stress", double(first) / double(wall.pointsLps.size()));
    parallelFor(first, std::min(first + kChunk, wall.pointsLps.size()), [&](std::size_t i) {
      const Eigen::Vector3d n = wall.normals[i].cast<double>().normalized();
      const auto slopes =
          wallSlopes(series, frames, lumen, wall.pointsLps[i].cast<double>(), n, parameters);
      for (std::size_t f = 0; f < frames.size(); ++f) out[f][i] = (toPa * slopes[f]).cast<float>();
    });
  }
  progress.report("wall shear stress", 1.0);
  return out;
}

}  // namespace

std::vector<Eigen::Vector3f> wallShearStressPa(const FlowSeries& series, const TriangleMesh& wall,
                                               const std::vector<std::uint8_t>& lumen,
                                               std::size_t frame,
                                               const WallShearParameters& parameters,
                                               const BloodProperties& blood) {
  if (frame >= series.frameCount())
    throw InputError("wall shear stress: frame " + std::to_string(frame) + " is outside 0 to " +
                     std::to_string(series.frameCount()));
  return wallShearOfFrames(series, wall, lumen, {frame}, parameters, blood, {}).front();
}

WallShear wallShear(const FlowSeries& series, const TriangleMesh& wall,
                    const std::vector<std::uint8_t>& lumen, const WallShearParameters& parameters,
                    const BloodProperties& blood, const Progress& progress) {
  WallShear out;
  const std::size_t frames = series.frameCount();
  std::vector<std::size_t> all(frames);
  for (std::size_t f = 0; f < frames; ++f) all[f] = f;
  out.perFramePa = wallShearOfFrames(series, wall, lumen, all, parameters, blood, progress);
  const std::size_t vertices = wall.pointsLps.size();
  out.timeAveragedPa.assign(vertices, kNaN);
  out.oscillatoryShearIndex.assign(vertices, kNaN);
  for (std::size_t i = 0; i < vertices && frames > 0; ++i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double sumOfLengths = 0.0;
    for (const auto& frame : out.perFramePa) {
      sum += frame[i].cast<double>();
      sumOfLengths += frame[i].cast<double>().norm();
    }
    if (!std::isfinite(sumOfLengths)) continue;
    out.timeAveragedPa[i] = float(sumOfLengths / double(frames));
    out.oscillatoryShearIndex[i] =
        sumOfLengths > 0.0 ? float(0.5 * (1.0 - sum.norm() / sumOfLengths)) : 0.0f;
  }
  return out;
}

}  // namespace flowlens::analysis
