#include "flowlens/analysis/VortexRegions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

#include "flowlens/core/Error.h"

namespace flowlens::analysis {
namespace {

bool onVortexSide(double value, double level, VortexSide side) {
  return side == VortexSide::Below ? value < level : value > level;
}

// Union-find over integer ids.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  }
  std::size_t find(std::size_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace

void RegionLabels::add(std::size_t voxel, std::int32_t label) {
  if (!voxels_.empty() && voxel <= voxels_.back())
    throw std::logic_error("RegionLabels: voxels must be added in ascending order");
  voxels_.push_back(voxel);
  labels_.push_back(label);
}

std::int32_t RegionLabels::at(std::size_t voxel) const {
  const auto it = std::lower_bound(voxels_.begin(), voxels_.end(), voxel);
  return it != voxels_.end() && *it == voxel
             ? labels_[static_cast<std::size_t>(it - voxels_.begin())]
             : 0;
}

std::vector<std::uint8_t> RegionLabels::mask(std::size_t voxelCount) const {
  std::vector<std::uint8_t> out(voxelCount, 0);
  for (std::size_t v : voxels_) out[v] = 1;
  return out;
}

FrameVortexRegions vortexRegions(const VolumeGeometry& g, const FloatVolume& values,
                                 const std::vector<std::uint8_t>& mask, double level,
                                 VortexSide side, std::size_t minVoxels) {
  const std::size_t n = g.voxelCount();
  if (values.size() != n || mask.size() != n)
    throw InputError("vortex regions: field, mask and grid sizes differ");
  // Two-pass 26-connected labelling: join each candidate voxel with its already visited
  // neighbours (the 13 with a smaller linear index), then number the sets.
  DisjointSets sets(n);
  std::vector<std::uint8_t> candidate(n);
  for (std::size_t v = 0; v < n; ++v)
    candidate[v] = mask[v] && onVortexSide(values[v], level, side);
  for (int k = 0; k < g.size[2]; ++k) {
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t v = g.linearIndex(i, j, k);
        if (!candidate[v]) continue;
        for (int dk = -1; dk <= 0; ++dk) {
          for (int dj = -1; dj <= 1; ++dj) {
            for (int di = -1; di <= 1; ++di) {
              if (dk == 0 && (dj > 0 || (dj == 0 && di >= 0))) continue;  // not yet visited
              const int ni = i + di, nj = j + dj, nk = k + dk;
              if (ni < 0 || nj < 0 || nk < 0 || ni >= g.size[0] || nj >= g.size[1]) continue;
              const std::size_t w = g.linearIndex(ni, nj, nk);
              if (candidate[w]) sets.join(v, w);
            }
          }
        }
      }
    }
  }
  struct Accumulator {
    std::size_t voxels = 0;
    double sum = 0.0, extreme = 0.0;
    Eigen::Vector3d ijkSum = Eigen::Vector3d::Zero();
  };
  std::map<std::size_t, Accumulator> byRoot;
  for (int k = 0; k < g.size[2]; ++k) {
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t v = g.linearIndex(i, j, k);
        if (!candidate[v]) continue;
        auto& a = byRoot[sets.find(v)];
        const double x = values[v];
        a.extreme = a.voxels == 0               ? x
                    : side == VortexSide::Below ? std::min(a.extreme, x)
                                                : std::max(a.extreme, x);
        ++a.voxels;
        a.sum += x;
        a.ijkSum += Eigen::Vector3d(i, j, k);
      }
    }
  }
  FrameVortexRegions out;
  std::vector<std::pair<std::size_t, Accumulator>> kept;
  for (const auto& [root, a] : byRoot) {
    if (a.voxels >= std::max<std::size_t>(minVoxels, 1)) kept.emplace_back(root, a);
  }
  std::stable_sort(kept.begin(), kept.end(),
                   [](const auto& x, const auto& y) { return x.second.voxels > y.second.voxels; });
  const double voxelMl = g.spacingMm.prod() / 1000.0;
  std::map<std::size_t, int> labelOfRoot;
  for (const auto& [root, a] : kept) {
    VortexRegion r;
    r.label = static_cast<int>(out.regions.size()) + 1;
    r.voxels = a.voxels;
    r.volumeMl = static_cast<double>(a.voxels) * voxelMl;
    r.meanValue = a.sum / static_cast<double>(a.voxels);
    r.extremeValue = a.extreme;
    r.centroidLps = g.lpsFromIjk(a.ijkSum / static_cast<double>(a.voxels));
    out.vortexVolumeMl += r.volumeMl;
    labelOfRoot[root] = r.label;
    out.regions.push_back(r);
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (!candidate[v]) continue;
    const auto it = labelOfRoot.find(sets.find(v));
    if (it != labelOfRoot.end()) out.labels.add(v, it->second);
  }
  return out;
}

std::vector<VortexTrack> trackVortexRegions(std::vector<FrameVortexRegions>& frames,
                                            bool periodic) {
  if (frames.empty()) return {};
  // One node per (frame, region); nodes of frame f start at offset[f].
  std::vector<std::size_t> offset(frames.size() + 1, 0);
  for (std::size_t f = 0; f < frames.size(); ++f)
    offset[f + 1] = offset[f] + frames[f].regions.size();
  DisjointSets sets(offset.back());
  const std::size_t links = periodic && frames.size() > 2 ? frames.size() : frames.size() - 1;
  for (std::size_t f = 0; f < links; ++f) {
    const std::size_t g = (f + 1) % frames.size();
    const auto& a = frames[f].labels;
    const auto& b = frames[g].labels;
    for (std::size_t r = 0; r < a.voxels().size(); ++r) {
      const std::int32_t other = b.at(a.voxels()[r]);
      if (other > 0)
        sets.join(offset[f] + static_cast<std::size_t>(a.labels()[r] - 1),
                  offset[g] + static_cast<std::size_t>(other - 1));
    }
  }
  std::map<std::size_t, VortexTrack> byRoot;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (std::size_t r = 0; r < frames[f].regions.size(); ++r) {
      auto& t = byRoot[sets.find(offset[f] + r)];
      if (t.frames.empty() || t.frames.back() != static_cast<int>(f))
        t.frames.push_back(static_cast<int>(f));
      t.maxVolumeMl = std::max(t.maxVolumeMl, frames[f].regions[r].volumeMl);
    }
  }
  std::vector<std::pair<std::size_t, VortexTrack>> sorted(byRoot.begin(), byRoot.end());
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& x, const auto& y) {
    if (x.second.frames.size() != y.second.frames.size())
      return x.second.frames.size() > y.second.frames.size();
    return x.second.maxVolumeMl > y.second.maxVolumeMl;
  });
  std::map<std::size_t, int> idOfRoot;
  std::vector<VortexTrack> tracks;
  for (auto& [root, t] : sorted) {
    t.track = static_cast<int>(tracks.size()) + 1;
    idOfRoot[root] = t.track;
    tracks.push_back(t);
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (std::size_t r = 0; r < frames[f].regions.size(); ++r)
      frames[f].regions[r].track = idOfRoot[sets.find(offset[f] + r)];
  }
  return tracks;
}

}  // namespace flowlens::analysis
