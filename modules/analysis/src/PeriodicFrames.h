#pragma once
// The frames on either side of one over the periodic cardiac cycle, for central differences in
// time: the frame before the first is the last, the one after the last is the first.

#include <cstddef>
#include <vector>

namespace flowlens::analysis::detail {

struct FrameNeighbours {
  std::size_t before, after;
  double spanMs;  // from `before`'s trigger time to `after`'s, across the cycle's end if need be
};

inline FrameNeighbours frameNeighbours(const std::vector<double>& triggerTimesMs,
                                       double rrIntervalMs, std::size_t frame) {
  const std::size_t frames = triggerTimesMs.size();
  const std::size_t before = (frame + frames - 1) % frames, after = (frame + 1) % frames;
  double span = triggerTimesMs[after] - triggerTimesMs[before];
  if (after < before) span += rrIntervalMs;
  return {before, after, span};
}

}  // namespace flowlens::analysis::detail
