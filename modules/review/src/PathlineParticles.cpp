#include "flowlens/review/PathlineParticles.h"

#include <algorithm>

namespace flowlens::review {
namespace {

// A point of a line at a time between two of its points (linear in time).
struct Sample {
  Eigen::Vector3f lps;
  float timeMs, speedCmS, seed;
};

Sample between(const analysis::TracePolylines& t, std::uint32_t a, std::uint32_t b, double time) {
  const float span = t.timesMs[b] - t.timesMs[a];
  const float w = span > 0.0f ? float((time - t.timesMs[a]) / span) : 0.0f;
  return {t.lines.pointsLps[a] + w * (t.lines.pointsLps[b] - t.lines.pointsLps[a]), float(time),
          t.speedsCmS[a] + w * (t.speedsCmS[b] - t.speedsCmS[a]), t.seeds[a]};
}

void append(analysis::TracePolylines& out, std::vector<std::uint32_t>& line, const Sample& s) {
  line.push_back(static_cast<std::uint32_t>(out.lines.pointsLps.size()));
  out.lines.pointsLps.push_back(s.lps);
  out.timesMs.push_back(s.timeMs);
  out.speedsCmS.push_back(s.speedCmS);
  out.seeds.push_back(s.seed);
}

}  // namespace

analysis::TracePolylines particleTails(const analysis::TracePolylines& traces, double timeMs,
                                       double tailMs, double cycleMs) {
  analysis::TracePolylines out;
  for (const auto& line : traces.lines.lines) {
    if (line.size() < 2) continue;
    const double first = traces.timesMs[line.front()], last = traces.timesMs[line.back()];
    // The head's time: the time of the cycle, or a period or two on, within the line.
    for (int period = 0; period <= 2; ++period) {
      const double head = timeMs + period * cycleMs;
      if (head < first || head > last) continue;
      const double tail = std::max(first, head - tailMs);
      std::vector<std::uint32_t> piece;
      for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const std::uint32_t a = line[i], b = line[i + 1];
        const double ta = traces.timesMs[a], tb = traces.timesMs[b];
        if (tb < tail || ta > head) continue;
        if (piece.empty()) append(out, piece, between(traces, a, b, std::max(ta, tail)));
        if (tb <= head) {
          append(out, piece, between(traces, a, b, tb));
        } else {
          append(out, piece, between(traces, a, b, head));
          break;
        }
      }
      if (piece.size() >= 2) out.lines.lines.push_back(std::move(piece));
      break;  // one particle per line
    }
  }
  return out;
}

}  // namespace flowlens::review
