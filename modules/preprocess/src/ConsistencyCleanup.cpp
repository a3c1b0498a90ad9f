// Clean-up passes of the auto mode: single-frame spikes in time, voxels that disagree with their
// spatial neighbours by more than one VENC, and the undoing of such disagreements made by a pass.
// Both only touch voxels in the signal mask and compare against values from before the pass, so
// results do not depend on the thread count.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "flowlens/core/ParallelFor.h"
#include "flowlens/preprocess/PhaseUnwrapping.h"

namespace flowlens::preprocess::detail {

void removeTemporalSpikes(const Component4D& c, const std::vector<std::uint8_t>& mask) {
  const std::size_t voxels = c.grid->voxelCount();
  const std::size_t frames = c.frames;
  if (frames < 3) return;
  const auto& p = *c.p;
  auto& n = *c.n;
  parallelFor(0, voxels, [&](std::size_t v) {
    if (!mask[v]) return;
    std::vector<double> u(frames);
    for (std::size_t t = 0; t < frames; ++t) u[t] = p[t * voxels + v] + 2.0 * n[t * voxels + v];
    for (std::size_t t = 0; t < frames; ++t) {
      const double before = u[(t + frames - 1) % frames], after = u[(t + 1) % frames];
      const double up = std::min(u[t] - before, u[t] - after);
      const double down = std::max(u[t] - before, u[t] - after);
      // A frame that sticks out from both neighbours, the same way, by more than one VENC.
      if (up > 1.0 || down < -1.0) {
        const auto k = static_cast<int>(std::lround((u[t] - 0.5 * (before + after)) / 2.0));
        n[t * voxels + v] = static_cast<std::int8_t>(n[t * voxels + v] - k);
      }
    }
  });
}

namespace {

// The in-mask 6-neighbours' values at one frame: their median, the range they span and how many
// there are (nullopt with fewer than 3). With an even count, the median is the middle value
// nearer `own`: at a vessel wall half the neighbours may be faster by more than one VENC (a plug
// profile), and the wall voxel must then keep its value.
struct Neighbourhood {
  double median;
  double spread;
  std::size_t count;
  std::array<double, 6> sorted;  // the first `count` are the values, ascending

  // How many neighbours lie within one VENC of `value`.
  std::size_t supporters(double value) const {
    std::size_t near = 0;
    for (std::size_t i = 0; i < count; ++i) near += std::abs(sorted[i] - value) <= 1.0;
    return near;
  }
};

template <typename Value>
std::optional<Neighbourhood> neighbourMedian(const VolumeGeometry& g,
                                             const std::vector<std::uint8_t>& mask, int x, int y,
                                             int z, double own, const Value& value) {
  std::array<double, 6> neighbours{};
  std::size_t count = 0;
  const int offsets[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  for (const auto& o : offsets) {
    const int xi = x + o[0], yi = y + o[1], zi = z + o[2];
    if (xi < 0 || yi < 0 || zi < 0 || xi >= g.size[0] || yi >= g.size[1] || zi >= g.size[2])
      continue;
    const std::size_t w = g.linearIndex(xi, yi, zi);
    if (mask[w]) neighbours[count++] = value(w);
  }
  if (count < 3) return std::nullopt;
  for (std::size_t i = 1; i < count; ++i)  // insertion sort: at most six values
    for (std::size_t j = i; j > 0 && neighbours[j - 1] > neighbours[j]; --j)
      std::swap(neighbours[j - 1], neighbours[j]);
  double median = neighbours[count / 2];
  if (count % 2 == 0 && std::abs(neighbours[count / 2 - 1] - own) < std::abs(median - own))
    median = neighbours[count / 2 - 1];
  return Neighbourhood{median, neighbours[count - 1] - neighbours[0], count, neighbours};
}

// Calls visit(index, own value, the neighbourhood) for every masked voxel of every frame that
// `consider(index)` accepts, that has at least 3 masked neighbours and at least one of them more
// than one VENC away (otherwise no pass can change it: the median lies within the neighbours'
// range). Frame by frame, the values p + 2 n in a buffer of one frame, slices in parallel.
template <typename Consider, typename Visit>
void forEachNeighbourMedian(const Component4D& c, const std::vector<std::uint8_t>& mask,
                            const Consider& consider, const Visit& visit) {
  const auto& g = *c.grid;
  const std::size_t voxels = g.voxelCount();
  const auto slices = static_cast<std::size_t>(g.size[2]);
  const std::size_t plane = voxels / slices;
  const auto& p = *c.p;
  const auto& n = *c.n;
  std::vector<float> u(voxels);
  auto value = [&](std::size_t v) { return static_cast<double>(u[v]); };
  for (std::size_t t = 0; t < c.frames; ++t) {
    const std::size_t base = t * voxels;
    parallelFor(0, slices, [&](std::size_t z) {
      for (std::size_t v = z * plane; v < (z + 1) * plane; ++v)
        u[v] = p[base + v] + 2.0f * static_cast<float>(n[base + v]);
    });
    parallelFor(0, slices, [&](std::size_t zz) {
      const int z = static_cast<int>(zz);
      for (int y = 0; y < g.size[1]; ++y) {
        for (int x = 0; x < g.size[0]; ++x) {
          const std::size_t v = g.linearIndex(x, y, z);
          if (!mask[v] || !consider(base + v)) continue;
          const float own = u[v];
          const bool edge = (x > 0 && std::abs(u[v - 1] - own) > 1.0f) ||
                            (x + 1 < g.size[0] && std::abs(u[v + 1] - own) > 1.0f) ||
                            (y > 0 && std::abs(u[v - g.size[0]] - own) > 1.0f) ||
                            (y + 1 < g.size[1] && std::abs(u[v + g.size[0]] - own) > 1.0f) ||
                            (z > 0 && std::abs(u[v - plane] - own) > 1.0f) ||
                            (z + 1 < g.size[2] && std::abs(u[v + plane] - own) > 1.0f);
          if (!edge) continue;
          if (const auto around = neighbourMedian(g, mask, x, y, z, own, value))
            visit(base + v, static_cast<double>(own), *around);
        }
      }
    });
  }
}

}  // namespace

void spatialConsistency(const Component4D& c, const std::vector<std::uint8_t>& mask,
                        bool unanimousOnly) {
  const auto& p = *c.p;
  auto& n = *c.n;
  const std::size_t voxels = c.grid->voxelCount();
  const std::size_t frames = c.frames;
  // Whether the voxel's course is smooth at sample i: both frames next to it within half a VENC.
  // A slow voxel at the wall of a fast, flat core (Womersley) has a neighbourhood mostly of the
  // core in systole; moving it by 2 VENC for those frames breaks a course time shows is right.
  auto smoothInTime = [&](std::size_t i, double own) {
    if (frames < 3) return false;
    const std::size_t t = i / voxels, v = i % voxels;
    const std::size_t before = ((t + frames - 1) % frames) * voxels + v;
    const std::size_t after = ((t + 1) % frames) * voxels + v;
    return std::abs(own - (p[before] + 2.0 * n[before])) < 0.5 &&
           std::abs(own - (p[after] + 2.0 * n[after])) < 0.5;
  };
  std::vector<std::int8_t> delta(n.size(), 0);
  auto everyVoxel = [](std::size_t) { return true; };
  forEachNeighbourMedian(
      c, mask, everyVoxel, [&](std::size_t i, double own, const Neighbourhood& a) {
        if (unanimousOnly && (a.count < 6 || a.spread > 1.0)) return;
        const double difference = own - a.median;
        // The unanimous pass trusts a neighbourhood that agrees over the course: a run of
        // frames a wrap off together is smooth inside.
        if (std::abs(difference) > 1.0 && (unanimousOnly || !smoothInTime(i, own)))
          delta[i] = static_cast<std::int8_t>(-std::lround(difference / 2.0));
      });
  parallelFor(0, n.size(),
              [&](std::size_t i) { n[i] = static_cast<std::int8_t>(n[i] + delta[i]); });
}

void revertSpatialOutliers(const Component4D& c, const std::vector<std::int8_t>& before,
                           const std::vector<std::uint8_t>& mask) {
  const auto& p = *c.p;
  auto& n = *c.n;
  std::vector<std::uint8_t> revert(n.size(), 0);
  auto changed = [&](std::size_t i) { return n[i] != before[i]; };
  // Reverted only where fewer than two neighbours support the new value: at a plug profile's
  // wall the lumen neighbours support the new value and the tissue the old, and time then has
  // the last word.
  forEachNeighbourMedian(c, mask, changed, [&](std::size_t i, double own, const Neighbourhood& a) {
    const double earlier = p[i] + 2.0 * before[i];
    revert[i] = std::abs(own - a.median) > 1.0 &&
                std::abs(earlier - a.median) < std::abs(own - a.median) && a.supporters(own) < 2;
  });
  parallelFor(0, n.size(), [&](std::size_t i) {
    if (revert[i]) n[i] = before[i];
  });
}

}  // namespace flowlens::preprocess::detail
