// Pathlines as particles with tails: of a particle moving along L at 50 cm/s (0.5 mm/ms),
// released at 100 ms and traced for a cycle of 1000 ms, and of one that stopped at the wall at
// 400 ms, what is drawn at a time of the cycle.

#include <gtest/gtest.h>

#include "flowlens/review/PathlineParticles.h"

using namespace flowlens;

namespace {

constexpr double kCycleMs = 1000.0, kMmPerMs = 0.5;

// A line from `fromMs` to `toMs`, a point every 10 ms, at x = 0.5 mm/ms x t along L.
void addLine(analysis::TracePolylines& t, double fromMs, double toMs, float seed) {
  std::vector<std::uint32_t> line;
  for (double time = fromMs; time <= toMs + 1e-9; time += 10.0) {
    line.push_back(static_cast<std::uint32_t>(t.lines.pointsLps.size()));
    t.lines.pointsLps.emplace_back(float(kMmPerMs * time), 1.0f, 2.0f);
    t.timesMs.push_back(float(time));
    t.speedsCmS.push_back(50.0f);
    t.seeds.push_back(seed);
  }
  t.lines.lines.push_back(line);
}

analysis::TracePolylines twoParticles() {
  analysis::TracePolylines t;
  addLine(t, 100.0, 1100.0, 0.0f);
  addLine(t, 100.0, 400.0, 1.0f);
  return t;
}

// The x of a drawn line's first and last point.
std::pair<float, float> ends(const analysis::TracePolylines& t, std::size_t line) {
  const auto& l = t.lines.lines.at(line);
  return {t.lines.pointsLps[l.front()].x(), t.lines.pointsLps[l.back()].x()};
}

}  // namespace

TEST(PathlineParticles, EachParticleWhereItIsWithItsTail) {
  const auto drawn = review::particleTails(twoParticles(), 305.0, 30.0, kCycleMs);
  ASSERT_EQ(drawn.lines.lines.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto [tail, head] = ends(drawn, i);
    EXPECT_NEAR(head, kMmPerMs * 305.0, 1e-3);  // interpolated between the points at 300, 310
    EXPECT_NEAR(tail, kMmPerMs * 275.0, 1e-3);
  }
  EXPECT_EQ(drawn.seeds[drawn.lines.lines[1].front()], 1.0f);
  EXPECT_EQ(drawn.speedsCmS.size(), drawn.lines.pointsLps.size());
}

TEST(PathlineParticles, JustReleasedStoppedAndAcrossTheCyclesEnd) {
  // Just after its release the tail is as long as the particle has moved.
  auto drawn = review::particleTails(twoParticles(), 105.0, 30.0, kCycleMs);
  ASSERT_EQ(drawn.lines.lines.size(), 2u);
  EXPECT_NEAR(ends(drawn, 0).first, kMmPerMs * 100.0, 1e-3);
  // At 50 ms of the next cycle the first particle is at 1050 ms of its trace; the second
  // stopped at 400 ms and is gone.
  drawn = review::particleTails(twoParticles(), 50.0, 30.0, kCycleMs);
  ASSERT_EQ(drawn.lines.lines.size(), 1u);
  EXPECT_NEAR(ends(drawn, 0).second, kMmPerMs * 1050.0, 1e-3);
  EXPECT_NEAR(ends(drawn, 0).first, kMmPerMs * 1020.0, 1e-3);
  // One released at 600 ms: at 500 of the looping cycle it is where it got to by 1500 ms; one
  // released at 600 that stopped at 900 is not there at 500.
  analysis::TracePolylines later;
  addLine(later, 600.0, 1600.0, 2.0f);
  drawn = review::particleTails(later, 500.0, 30.0, kCycleMs);
  ASSERT_EQ(drawn.lines.lines.size(), 1u);
  EXPECT_NEAR(ends(drawn, 0).second, kMmPerMs * 1500.0, 1e-3);
  analysis::TracePolylines stopped;
  addLine(stopped, 600.0, 900.0, 3.0f);
  EXPECT_TRUE(review::particleTails(stopped, 500.0, 30.0, kCycleMs).lines.lines.empty());
}
