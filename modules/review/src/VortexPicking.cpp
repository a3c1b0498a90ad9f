#include "flowlens/review/VortexPicking.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "flowlens/segment/Isosurface.h"

namespace flowlens::review {

int pickVortexTrack(const VolumeGeometry& grid, const analysis::FrameVortexRegions& regions,
                    const Eigen::Vector3d& originLps, const Eigen::Vector3d& directionLps) {
  // In index space the ray is o + t d; the grid's voxels span -0.5 .. size - 0.5 on each axis.
  const Eigen::Vector3d o = grid.ijkFromLps(originLps);
  const Eigen::Vector3d d = grid.ijkFromLps(originLps + directionLps) - o;
  double enter = 0.0, leave = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double low = -0.5, high = grid.size[a] - 0.5;
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < low || o[a] > high) return 0;
      continue;
    }
    const double t0 = (low - o[a]) / d[a], t1 = (high - o[a]) / d[a];
    enter = std::max(enter, std::min(t0, t1));
    leave = std::min(leave, std::max(t0, t1));
  }
  const double step = 0.25 / d.cwiseAbs().maxCoeff();  // a quarter voxel along the longest axis
  for (double t = enter; t <= leave; t += step) {
    const Eigen::Vector3d p = o + t * d;
    std::array<int, 3> ijk{};
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      ijk[a] = static_cast<int>(std::lround(p[a]));
      inside = inside && ijk[a] >= 0 && ijk[a] < grid.size[a];
    }
    if (!inside) continue;
    const int label = regions.labels.at(grid.linearIndex(ijk[0], ijk[1], ijk[2]));
    if (label == 0) continue;
    for (const auto& r : regions.regions)
      if (r.label == label) return r.track;
  }
  return 0;
}

DegreeOfInterest trackVoxels(const analysis::FrameVortexRegions& regions, std::size_t frame,
                             int track) {
  DegreeOfInterest doi;
  doi.frame = frame;
  std::vector<int> labels;
  for (const auto& r : regions.regions)
    if (r.track == track) labels.push_back(r.label);
  const auto& voxels = regions.labels.voxels();
  const auto& of = regions.labels.labels();
  for (std::size_t i = 0; i < voxels.size(); ++i)
    if (std::find(labels.begin(), labels.end(), of[i]) != labels.end())
      doi.voxels.push_back(static_cast<std::uint32_t>(voxels[i]));
  doi.weights.assign(doi.voxels.size(), 1.0f);
  return doi;
}

TriangleMesh voxelSetSurface(const VolumeGeometry& grid, const std::vector<std::uint32_t>& voxels) {
  if (voxels.empty()) return {};
  FloatVolume inside(grid.voxelCount(), 0.0f);
  for (auto v : voxels) inside[v] = 1.0f;
  return segment::isosurface(grid, inside, 0.5, false);
}

}  // namespace flowlens::review
