// The cutaway optimiser on objectives with known optima: the move set, the placed primitives,
// annealing against the test's own exhaustive search, reproducibility, cancellation, and hill
// climbing that follows a moving optimum one step at a time.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "flowlens/core/Error.h"
#include "flowlens/cutaway/Annealing.h"
#include "flowlens/cutaway/CutawayFile.h"

using namespace flowlens;
using namespace flowlens::cutaway;

namespace {

constexpr int kCells = 6;
constexpr double kBeta = 0.001;

CutGrid unitCells(int cells = kCells) {
  CutGrid g;
  g.lowLps = {-30.0, -30.0, -30.0};
  g.highLps = {-30.0 + 2.0 * cells, -30.0 + 2.0 * cells, -30.0 + 2.0 * cells};  // 2 mm cells
  g.cells = cells;
  return g;
}

// A weight per cell: +1 in a target box, +0.8 in a smaller decoy far from it, -0.5 elsewhere;
// a cuboid's value is the sum over the cells it covers, less Eq. 1's volume penalty. The best
// cuboid is the target box.
struct Box {
  std::array<int, 3> low, high;
  bool holds(int i, int j, int k) const {
    return i >= low[0] && i < high[0] && j >= low[1] && j < high[1] && k >= low[2] && k < high[2];
  }
};

double cellWeight(const Box& target, int i, int j, int k) {
  const Box decoy{{4, 0, 3}, {6, 2, 6}};
  if (target.holds(i, j, k)) return 1.0;
  if (decoy.holds(i, j, k)) return 0.8;
  return -0.5;
}

double covered(const Box& target, const std::array<int, 3>& low, const std::array<int, 3>& high) {
  double sum = 0.0;
  for (int i = low[0]; i < high[0]; ++i)
    for (int j = low[1]; j < high[1]; ++j)
      for (int k = low[2]; k < high[2]; ++k) sum += cellWeight(target, i, j, k);
  return sum;
}

CutObjective cuboidObjective(const Box& target, const CutGrid& grid) {
  return [target, grid](const CutConfiguration& c) {
    return covered(target, c[0].low, c[0].high) - volumePenalty(c, grid, kBeta);
  };
}

// The test's own exhaustive search over every cuboid of the grid.
double exhaustiveBest(const Box& target, int cells) {
  double best = -1e300;
  for (int x0 = 0; x0 < cells; ++x0)
    for (int x1 = x0 + 1; x1 <= cells; ++x1)
      for (int y0 = 0; y0 < cells; ++y0)
        for (int y1 = y0 + 1; y1 <= cells; ++y1)
          for (int z0 = 0; z0 < cells; ++z0)
            for (int z1 = z0 + 1; z1 <= cells; ++z1) {
              // Eq. 1's V: thousandths of the grid's box.
              const double v = 1000.0 * (x1 - x0) * (y1 - y0) * (z1 - z0) / (cells * cells * cells);
              best = std::max(best, covered(target, {x0, y0, z0}, {x1, y1, z1}) - kBeta * v);
            }
  return best;
}

int facesApart(const CutConfiguration& a, const CutConfiguration& b) {
  int steps = 0;
  for (std::size_t p = 0; p < a.size(); ++p)
    for (int axis = 0; axis < 3; ++axis)
      steps +=
          std::abs(a[p].low[axis] - b[p].low[axis]) + std::abs(a[p].high[axis] - b[p].high[axis]);
  return steps;
}

}  // namespace

TEST(CutConfiguration, AMoveShiftsOneFaceByOneCellAndKeepsTheBoxOnTheGrid) {
  const CutGrid grid = unitCells();
  const CutConfiguration inside{{CutShape::Cuboid, {1, 2, 1}, {3, 4, 4}}};
  const auto moves = neighbours(inside, grid);
  EXPECT_EQ(moves.size(), 12u);
  for (const auto& m : moves) EXPECT_EQ(facesApart(m, inside), 1) << describe(m);
  // A one-cell box in the corner can only grow: one face per axis.
  EXPECT_EQ(neighbours({{CutShape::Sphere, {0, 0, 0}, {1, 1, 1}}}, grid).size(), 3u);
  // Two primitives: each moves on its own.
  CutConfiguration two = inside;
  two.push_back({CutShape::Cylinder, {0, 0, 0}, {kCells, kCells, kCells}});
  EXPECT_EQ(neighbours(two, grid).size(), 12u + 6u);
  // Every box once: 21 intervals [low, high) per axis on 6 cells.
  const auto boxes = everyBox(CutShape::Sphere, grid);
  EXPECT_EQ(boxes.size(), 21u * 21u * 21u);
  for (std::size_t b = 1; b < boxes.size(); ++b) EXPECT_FALSE(boxes[b] == boxes[b - 1]);
}

TEST(CutConfiguration, WhatACutOpensIsSaidInMillimetresAndPatientDirections) {
  const CutGrid grid = unitCells();  // 2 mm cells from -30 mm
  const CutConfiguration cuts{{CutShape::Cuboid, {0, 1, 2}, {4, 3, 5}},
                              {CutShape::Sphere, {0, 0, 0}, {2, 2, 2}},
                              {CutShape::Cylinder, {0, 0, 0}, {2, 4, 6}}};
  EXPECT_EQ(describeInWords(cuts, grid),
            "a box 8 x 4 x 6 mm (L x P x S) about L -26, P -26, S -23 mm and "
            "a ball of 2 mm radius about L -28, P -28, S -28 mm and "
            "a cylinder along S of 2 mm radius and 12 mm long about L -28, P -26, S -24 mm");
}

TEST(CutConfiguration, PrimitivesAreInscribedInTheirBoxes) {
  const CutGrid grid = unitCells();  // 2 mm cells from -30 mm
  const auto ball = place({CutShape::Sphere, {0, 1, 2}, {4, 3, 5}}, grid);
  EXPECT_TRUE(ball.centreLps.isApprox(Eigen::Vector3d(-26.0, -26.0, -23.0)));
  EXPECT_DOUBLE_EQ(ball.halfSizeMm.x(), 2.0);  // the box's smallest half size
  const auto drum = place({CutShape::Cylinder, {0, 0, 0}, {2, 4, 6}}, grid);
  EXPECT_DOUBLE_EQ(drum.halfSizeMm.x(), 2.0);  // radius: the smaller of L and P
  EXPECT_DOUBLE_EQ(drum.halfSizeMm.z(), 6.0);  // half length along S
  // 2 mm cells: 8 mm^3 each.
  EXPECT_NEAR(volumeMm3({CutShape::Cylinder, {0, 0, 0}, {2, 4, 6}}, grid),
              8.0 * std::numbers::pi * 1.0 * 6.0, 1e-9);
  EXPECT_NEAR(volumeMm3({CutShape::Sphere, {0, 0, 0}, {2, 2, 2}}, grid),
              8.0 * 4.0 / 3.0 * std::numbers::pi, 1e-9);
  EXPECT_DOUBLE_EQ(volumeMm3({CutShape::Cuboid, {1, 1, 1}, {3, 4, 5}}, grid), 8.0 * 24.0);
  // Eq. 1's penalty in thousandths of the grid's box, the same on a finer grid.
  const CutConfiguration half{{CutShape::Cuboid, {0, 0, 0}, {3, 6, 6}}};
  EXPECT_DOUBLE_EQ(volumePenalty(half, grid, 0.001), 0.5);
  EXPECT_DOUBLE_EQ(volumePenalty(refined(half, 4), refined(grid, 4), 0.001), 0.5);
  // A finer grid holds the same boxes.
  const GridPrimitive box{CutShape::Cuboid, {1, 2, 3}, {4, 5, 6}};
  const auto fine = place(refined(CutConfiguration{box}, 3)[0], refined(grid, 3));
  EXPECT_TRUE(fine.centreLps.isApprox(place(box, grid).centreLps));
  EXPECT_TRUE(fine.halfSizeMm.isApprox(place(box, grid).halfSizeMm));
  EXPECT_THROW(volumeMm3({CutShape::HalfSpace, {0, 0, 0}, {1, 1, 1}}, grid), InputError);
}

TEST(Annealing, ReachesTheExhaustiveOptimumIn95PercentOfSeededRuns) {
  const CutGrid grid = unitCells();
  const Box target{{1, 2, 0}, {4, 5, 3}};
  const double optimum = exhaustiveBest(target, kCells);
  ASSERT_NEAR(optimum, 27.0 - kBeta * 1000.0 * 27.0 / 216.0, 1e-12);  // the target box itself
  const CutConfiguration start{{CutShape::Cuboid, {5, 5, 5}, {6, 6, 6}}};
  int reached = 0;
  long evaluations = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    AnnealingParameters p;
    p.seed = seed;
    const auto r = anneal(start, grid, cuboidObjective(target, grid), p);
    if (std::abs(r.bestValue - optimum) < 1e-9) ++reached;
    EXPECT_NEAR(r.bestValue, cuboidObjective(target, grid)(r.best), 1e-12);
    evaluations += r.evaluations;
  }
  EXPECT_GE(reached, 48) << "of 50";
  // Far fewer distinct evaluations than the 9261 cuboids of an exhaustive search (a random walk
  // that keeps the best it met would reach the optimum too, by visiting nearly all): a blind
  // draw of as many distinct boxes would find the target in at most 60 % of the runs. About
  // 5000 with the defaults' four chains, 1150 with one chain of Table 2; the share falls as the
  // grid grows (16 % at n = 10, docs/cutaways.md).
  EXPECT_LT(evaluations / 50, 9261 * 6 / 10);
}

TEST(Annealing, MoreChainsFindTheOptimumMoreOftenAndShareTheirValues) {
  // The decoy scene made rugged: a fixed pseudo-random term per box (FNV-1a of its faces) adds
  // local optima, and Table 2's fast cooling from the thesis' heating stops on some of them.
  const CutGrid grid = unitCells();
  const Box target{{1, 2, 0}, {4, 5, 3}};
  const auto smooth = cuboidObjective(target, grid);
  constexpr double kAmplitude = 100.0;  // one chain then misses in 6 of 50 runs (2026-12-22)
  const CutObjective rugged = [&](const CutConfiguration& c) {
    std::uint64_t h = 1469598103934665603ull;
    for (int a = 0; a < 3; ++a)
      for (int v : {c[0].low[a], c[0].high[a]}) h = (h ^ std::uint64_t(v)) * 1099511628211ull;
    return smooth(c) + kAmplitude * double(h >> 11) / double(1ull << 53);
  };
  double optimum = -1e300;
  for (const auto& box : everyBox(CutShape::Cuboid, grid))
    optimum = std::max(optimum, rugged({box}));
  const CutConfiguration start{{CutShape::Cuboid, {5, 5, 5}, {6, 6, 6}}};
  const auto reached = [&](int chains, long& evaluations) {
    int hits = 0;
    evaluations = 0;
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      AnnealingParameters p;
      p.seed = seed;
      p.chains = chains;
      p.cooling = 0.9;
      p.heatedAcceptance = 0.8;
      p.finalClimb = false;
      const auto r = anneal(start, grid, rugged, p);
      hits += std::abs(r.bestValue - optimum) < 1e-9;
      evaluations += r.evaluations;
    }
    return hits;
  };
  long one = 0, four = 0;
  const int byOne = reached(1, one), byFour = reached(4, four);
  EXPECT_LT(byOne, 50);  // the case is hard enough for one chain to miss
  EXPECT_GT(byFour, byOne);
  // The chains share their values: fewer distinct evaluations than four separate runs.
  EXPECT_LT(four, 4 * one);
}

TEST(Annealing, TheSameSeedGivesTheSamePlacementAndCancelStopsIt) {
  const CutGrid grid = unitCells();
  const Box target{{0, 0, 0}, {3, 3, 3}};
  const CutConfiguration start{{CutShape::Cuboid, {5, 5, 5}, {6, 6, 6}}};
  AnnealingParameters p;
  p.seed = 7;
  const auto a = anneal(start, grid, cuboidObjective(target, grid), p);
  const auto b = anneal(start, grid, cuboidObjective(target, grid), p);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.evaluations, b.evaluations);
  Progress cancelled;
  cancelled.requestCancel();
  EXPECT_THROW(anneal(start, grid, cuboidObjective(target, grid), p, cancelled), CancelledError);
}

TEST(HillClimbing, FollowsAMovingOptimumOneStepAtATime) {
  const CutGrid grid = unitCells(10);
  Box target{{1, 2, 2}, {4, 6, 5}};
  CutConfiguration current{{CutShape::Cuboid, target.low, target.high}};
  double value = cuboidObjective(target, grid)(current);
  // The optimum slides along L one cell every third frame, as a slowly turning camera would
  // move it, then stops.
  for (int frame = 0; frame < 30; ++frame) {
    if (frame % 3 == 0 && target.high[0] < 10) {
      ++target.low[0];
      ++target.high[0];
    }
    const auto f = cuboidObjective(target, grid);
    const auto step = hillClimbStep(current, f(current), grid, f);
    EXPECT_LE(facesApart(step.configuration, current), 1);
    EXPECT_EQ(step.moved, facesApart(step.configuration, current) == 1);
    current = step.configuration;
    value = step.value;
  }
  EXPECT_EQ(current[0].low, target.low);
  EXPECT_EQ(current[0].high, target.high);
  EXPECT_NEAR(value, cuboidObjective(target, grid)(current), 1e-12);
}

TEST(Annealing, EndsOnObjectivesThatAreNotNumbersAndOnGridsWithoutMoves) {
  const CutGrid grid = unitCells();
  const Box target{{1, 2, 0}, {4, 5, 3}};
  // Not a number wherever the box touches the grid's low L face: the search must rank those
  // below every other and still find the target.
  const CutObjective holes = [&](const CutConfiguration& c) {
    return c[0].low[0] == 0 ? std::nan("") : cuboidObjective(target, grid)(c);
  };
  const auto r = anneal({{CutShape::Cuboid, {0, 0, 0}, {1, 1, 1}}}, grid, holes, {});
  EXPECT_TRUE(std::isfinite(r.bestValue));
  EXPECT_NEAR(r.bestValue, exhaustiveBest(target, kCells), 1e-9);
  EXPECT_LT(r.evaluations, 9261);
  // A one-cell grid: no move at all, so the start is the answer, evaluated once.
  const auto stuck = anneal({{CutShape::Cuboid, {0, 0, 0}, {1, 1, 1}}}, unitCells(1),
                            cuboidObjective(target, unitCells(1)), {});
  EXPECT_EQ(stuck.evaluations, 1);
  // A flat box cannot weigh a volume.
  CutGrid flat = grid;
  flat.highLps.z() = flat.lowLps.z();
  EXPECT_THROW(volumePenalty({{CutShape::Cuboid, {0, 0, 0}, {1, 1, 1}}}, flat, 0.001), InputError);
}

TEST(CutawayFile, ReadsWhatItWritesAndNamesWhatIsWrongInAFileWrittenByHand) {
  const auto dir = std::filesystem::temp_directory_path() / "flowlens-cutaway-file";
  std::filesystem::create_directories(dir);
  const CutGrid grid = unitCells();
  const GridPrimitive box{CutShape::Cylinder, {1, 2, 3}, {4, 5, 6}};
  CutawayFile written;
  written.primitives = {place(box, grid)};
  written.search = CutawayFile::Search{grid, {box}, 0.25, 321, 7};
  writeCutawayFile(dir / "c.json", written);
  std::ifstream in(dir / "c.json");
  std::string start(kCutawayFileSignature.size(), ' ');
  in.read(start.data(), static_cast<std::streamsize>(start.size()));
  EXPECT_EQ(start, kCutawayFileSignature);
  const auto read = readCutawayFile(dir / "c.json");
  ASSERT_EQ(read.primitives.size(), 1u);
  EXPECT_EQ(read.primitives[0].shape, CutShape::Cylinder);
  EXPECT_TRUE(read.primitives[0].centreLps.isApprox(written.primitives[0].centreLps));
  EXPECT_TRUE(read.primitives[0].halfSizeMm.isApprox(written.primitives[0].halfSizeMm));
  const auto message = [&](const std::string& text) {
    std::ofstream(dir / "bad.json") << text;
    try {
      readCutawayFile(dir / "bad.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = (dir / "bad.json").string();
  EXPECT_NE(message("{\"primitives\": [{\"shape\": \"cuboid\", \"centre_lps_mm\": [1e400, 0, 0]}]}")
                .find(file + ": not JSON that can be read"),
            std::string::npos);
  EXPECT_EQ(message("{\"primitives\": [{\"shape\": \"sphere\", \"centre_lps_mm\": [0, \"a\", 0], "
                    "\"half_size_mm\": [1, 1, 1]}]}"),
            file + ", primitive 1: 'centre_lps_mm' must be three numbers of at most 1e7 mm");
  EXPECT_EQ(message("{\"primitives\": [{\"shape\": \"sphere\", \"centre_lps_mm\": [0, 0, 0], "
                    "\"half_size_mm\": [1e-9, 1, 1]}]}"),
            file + ", primitive 1: 'half_size_mm' must be at least 0.001 mm");
  EXPECT_EQ(message("{\"primitives\": [{\"shape\": \"half-space\"}]}"),
            file + ", primitive 1: a cutaway file holds cuboids, spheres and cylinders");
  EXPECT_EQ(message("[]"), file + ": needs a 'primitives' array");
  std::filesystem::remove_all(dir);
}
