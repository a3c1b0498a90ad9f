// Pathlines and streamlines against analytic fields sampled on oblique grids: where a particle
// is after one cycle (solid-body rotation that speeds up and slows down, a Lamb-Oseen vortex
// carried back and forth, Womersley flow with backflow at the wall) and which stream surface a
// streamline keeps to; no trace leaves the lumen.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "flowlens/analysis/ParticleTraces.h"
#include "flowlens/phantom/Phantoms.h"

using namespace flowlens;
using namespace flowlens::analysis;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRrMs = 1000.0;

using Field = std::function<Eigen::Vector3d(const Eigen::Vector3d& lps, double timeMs)>;

// A grid of n^3 voxels of `spacingMm` centred on the origin, its axes turned away from L, P, S.
VolumeGeometry obliqueGrid(int n, double spacingMm) {
  VolumeGeometry g;
  g.size = {n, n, n};
  g.spacingMm = Eigen::Vector3d::Constant(spacingMm);
  g.direction = rotationFromLpsAnglesDeg(20.0, -15.0, 35.0);
  g.originLps = -g.direction * Eigen::Vector3d::Constant(0.5 * (n - 1) * spacingMm);
  return g;
}

// `field` sampled at the voxel centres in `frames` frames evenly over the RR interval.
FlowSeries sampled(const VolumeGeometry& grid, int frames, const Field& field) {
  FlowSeries s;
  s.allocate(grid, static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    s.triggerTimesMs[static_cast<std::size_t>(f)] = f * kRrMs / frames;
    for (std::size_t i = 0; i < grid.voxelCount(); ++i) {
      const auto ijk = grid.ijkOf(i);
      const Eigen::Vector3d v =
          field(grid.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])), f * kRrMs / frames);
      for (int c = 0; c < 3; ++c)
        s.velocityCmS[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)][i] =
            static_cast<float>(v[c]);
    }
  }
  return s;
}

// The point `p` turned by `angle` about the S axis through `centre`.
Eigen::Vector3d turnedAboutS(const Eigen::Vector3d& p, const Eigen::Vector3d& centre,
                             double angle) {
  return centre + Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * (p - centre);
}

double radiusAboutS(const Eigen::Vector3d& p, const Eigen::Vector3d& centre) {
  return (p - centre).head<2>().norm();
}

}  // namespace

TEST(Pathlines, SolidBodyRotationThatSpeedsUpAndSlowsDownComesBackAfterOneCycle) {
  // One turn per cycle on average, the rate swinging by half: omega(t) = w0 (1 + sin(2 pi t/T)/2).
  const Eigen::Vector3d centre(3.0, -2.0, 1.0);
  const double w0 = 2.0 * kPi / kRrMs;  // rad/ms
  const Field rotation = [&](const Eigen::Vector3d& p, double t) -> Eigen::Vector3d {
    const double w = w0 * (1.0 + 0.5 * std::sin(2.0 * kPi * t / kRrMs));
    // rad/ms times mm is mm/ms, 100 cm/s.
    return 100.0 * w * Eigen::Vector3d::UnitZ().cross(p - centre);
  };
  const VolumeGeometry grid = obliqueGrid(41, 2.0);
  const FlowSeries series = sampled(grid, 20, rotation);
  const VelocityField field(series, kRrMs);
  std::vector<PathlineSeed> seeds;
  for (double r : {4.0, 11.0, 22.0})
    for (double t : {0.0, 310.0}) seeds.push_back({centre + Eigen::Vector3d(r, 0.5 * r, 3.0), t});
  const auto traces = pathlines(field, seeds, {});
  ASSERT_EQ(traces.size(), seeds.size());
  for (const auto& trace : traces) {
    ASSERT_GT(trace.pointsLps.size(), 100u);
    EXPECT_EQ(trace.end, TraceEnd::Duration);
    const Eigen::Vector3d& seed = seeds[trace.seed].lps;
    EXPECT_LT((trace.pointsLps.back() - seed).norm(), 0.1 * 2.0) << "seed " << trace.seed;
    EXPECT_NEAR(trace.timesMs.back() - trace.timesMs.front(), kRrMs, 1e-9);
    // Half way, it has turned by w0 T/2 plus the swing's integral, (T / 2 pi) w0 / 2 x 2.
    const std::size_t half = trace.pointsLps.size() / 2;
    const double t0 = seeds[trace.seed].timeMs, t1 = trace.timesMs[half];
    const double angle =
        w0 * (t1 - t0) + 0.5 * w0 * kRrMs / (2.0 * kPi) *
                             (std::cos(2.0 * kPi * t0 / kRrMs) - std::cos(2.0 * kPi * t1 / kRrMs));
    // The frames sample the swing linearly in time, so half way is off by at most that.
    EXPECT_LT((trace.pointsLps[half] - turnedAboutS(seed, centre, angle)).norm(), 0.5);
  }
}

TEST(Pathlines, ALambOseenVortexCarriedBackAndForthTurnsItsParticlesByItsAngularSpeed) {
  // The core (12 mm) swings 4 mm along L and back over the cycle; in its frame a particle at
  // radius r turns at v_theta(r) / r, half a turn per cycle at the centre.
  const Eigen::Vector3d home(-2.0, 1.0, 0.0);
  const double amplitude = 4.0, coreMm = 12.0;
  const double centreTurnsPerMs = kPi / kRrMs;  // rad/ms at the centre
  const auto angularSpeed = [&](double r) {     // rad/ms
    return r < 1e-9 ? centreTurnsPerMs
                    : centreTurnsPerMs * coreMm * coreMm / (r * r) *
                          (1.0 - std::exp(-r * r / (coreMm * coreMm)));
  };
  const auto centreAt = [&](double t) {
    return Eigen::Vector3d(home +
                           amplitude * std::sin(2.0 * kPi * t / kRrMs) * Eigen::Vector3d::UnitX());
  };
  const Field vortex = [&](const Eigen::Vector3d& p, double t) -> Eigen::Vector3d {
    const Eigen::Vector3d c = centreAt(t);
    const Eigen::Vector3d carried =
        amplitude * 2.0 * kPi / kRrMs * std::cos(2.0 * kPi * t / kRrMs) * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d d(p.x() - c.x(), p.y() - c.y(), 0.0);
    return 100.0 * (carried + angularSpeed(d.norm()) * Eigen::Vector3d::UnitZ().cross(d));
  };
  const VolumeGeometry grid = obliqueGrid(41, 2.0);
  const FlowSeries series = sampled(grid, 25, vortex);
  const VelocityField field(series, kRrMs);
  std::vector<PathlineSeed> seeds;
  for (double r : {3.0, 7.0, 12.0})
    seeds.push_back({home + Eigen::Vector3d(0.6 * r, 0.8 * r, 2.0), 0.0});
  const auto traces = pathlines(field, seeds, {});
  double worst = 0.0;
  for (const auto& trace : traces) {
    const Eigen::Vector3d& seed = seeds[trace.seed].lps;
    const double r = radiusAboutS(seed, home);
    const Eigen::Vector3d truth = turnedAboutS(seed, home, angularSpeed(r) * kRrMs);
    const double error = (trace.pointsLps.back() - truth).norm();
    worst = std::max(worst, error);
    EXPECT_LT(error, 0.1 * 2.0) << "r " << r << " mm: off by " << error << " mm";
  }
  std::printf("translating vortex: worst end point %.3f mm (%.3f voxel)\n", worst, worst / 2.0);
}

TEST(Pathlines, WomersleyFlowCarriesEachParticleByItsRadiusMeanSpeedAndNoneLeavesTheLumen) {
  // The phantom's tube (radius 10 mm, alpha 10, backflow at the wall) along S, first on a grid
  // with S along its k axis so that the seeds' columns of voxel centres are exact whatever the
  // interpolation: the time interpolation, the backflow and the wall are what is tested.
  phantom::WomersleyParams p;
  p.peakAxialCmS = 40.0;
  const phantom::WomersleyTubePhantom tube(p);
  VolumeGeometry grid;
  grid.size = {15, 15, 160};
  grid.spacingMm = {2.0, 2.0, 2.0};
  grid.originLps = {-14.0, -14.0, -159.0};
  const FlowSeries series = sampled(
      grid, 20, [&](const Eigen::Vector3d& x, double t) { return tube.velocityCmS(x, t / kRrMs); });
  std::vector<std::uint8_t> lumen(grid.voxelCount());
  for (std::size_t i = 0; i < lumen.size(); ++i) {
    const auto ijk = grid.ijkOf(i);
    lumen[i] = tube.insideLumen(grid.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])));
  }
  const VelocityField field(series, kRrMs, &lumen);
  std::vector<PathlineSeed> seeds;
  for (double x : {0.0, 4.0, 6.0, 8.0}) seeds.push_back({Eigen::Vector3d(x, 0.0, -140.0), 0.0});
  seeds.push_back({Eigen::Vector3d(6.0, 6.0, -140.0), 250.0});
  const auto traces = pathlines(field, seeds, {});
  // The analytic end point: the seed carried by the mean over the cycle of the speed at its
  // radius, in 20,000 steps of the phantom's own formula.
  const auto endAfterOneCycle = [&](const Eigen::Vector3d& seed) {
    double mean = 0.0;
    for (int k = 0; k < 20000; ++k)
      mean += tube.velocityCmS(seed, (k + 0.5) / 20000.0).z() / 20000.0;
    return Eigen::Vector3d(seed + Eigen::Vector3d(0, 0, mean * kRrMs * 0.01));
  };
  for (auto interpolation : {SpatialInterpolation::Cubic, SpatialInterpolation::Trilinear}) {
    const VelocityField aligned(series, kRrMs, &lumen, interpolation);
    for (const auto& trace : pathlines(aligned, seeds, {})) {
      ASSERT_EQ(trace.end, TraceEnd::Duration) << "seed " << trace.seed;
      EXPECT_LT((trace.pointsLps.back() - endAfterOneCycle(seeds[trace.seed].lps)).norm(),
                0.1 * 2.0)
          << "seed " << trace.seed;
    }
  }
  // The same tube on an oblique grid. Trilinear interpolation reads the curved profile low
  // between voxel centres, about h^2/8 of its curvature, so its particles fall behind; the
  // tricubic default does not, except within a voxel of the wall, where the speed drops to 0
  // beyond it in a kink that no cubic follows. The figures in docs/methods/particle-traces.md.
  VolumeGeometry oblique;  // k within 8 degrees of S, i and j turned 30 degrees about it
  oblique.size = {32, 32, 150};
  oblique.spacingMm = {2.0, 2.0, 2.0};
  oblique.direction = rotationFromLpsAnglesDeg(6.0, -5.0, 30.0);
  oblique.originLps = -oblique.direction * Eigen::Vector3d(31.0, 31.0, 149.0);
  const FlowSeries turned = sampled(oblique, 20, [&](const Eigen::Vector3d& x, double t) {
    return tube.velocityCmS(x, t / kRrMs);
  });
  for (auto interpolation : {SpatialInterpolation::Cubic, SpatialInterpolation::Trilinear}) {
    const bool cubic = interpolation == SpatialInterpolation::Cubic;
    const VelocityField obliqueField(turned, kRrMs, nullptr, interpolation);
    for (double x : {0.0, 4.0, 6.0, 8.0}) {
      const Eigen::Vector3d seed(x, 1.0, -60.0);
      const auto trace = pathlines(obliqueField, {{seed, 0.0}}, {}).front();
      ASSERT_EQ(trace.end, TraceEnd::Duration);
      const double error = (trace.pointsLps.back() - endAfterOneCycle(seed)).norm();
      std::printf(
          "Womersley tube on an oblique grid, %s, seed at r %.1f mm: %.3f mm (%.2f voxel)\n",
          cubic ? "tricubic" : "trilinear", std::hypot(x, 1.0), error, error / 2.0);
      if (cubic && x < 7.0) {
        EXPECT_LT(error, 0.1 * 2.0) << "r " << std::hypot(x, 1.0);
      }
      EXPECT_LT(error, 2.0);  // a voxel: the bias is the interpolation's, not a lost particle
    }
  }
  // Seeded all over the lumen and followed for two cycles: every point within the tube (the
  // mask's half-value surface lies within half a voxel of the wall).
  std::vector<PathlineSeed> everywhere;
  for (double x = -10.0; x <= 10.0; x += 1.5)
    for (double y = -10.0; y <= 10.0; y += 1.5) everywhere.push_back({{x, y, -60.0}, 100.0});
  PathlineParameters twoCycles;
  twoCycles.durationMs = 2.0 * kRrMs;
  std::size_t traced = 0;
  for (const auto& trace : pathlines(field, everywhere, twoCycles)) {
    traced += !trace.pointsLps.empty();
    for (const auto& point : trace.pointsLps) ASSERT_LE(point.head<2>().norm(), 10.0 + 1.0);
  }
  EXPECT_GT(traced, 100u);
}

TEST(Pathlines, APathlineRunningIntoTheWallStopsThere) {
  // Uniform flow along L (10 cm/s, 0.1 mm/ms) through a ball of lumen 12 mm across the radius:
  // from the centre the particle reaches the wall after about 120 ms and must stop there.
  const VolumeGeometry grid = obliqueGrid(31, 2.0);
  const FlowSeries series = sampled(
      grid, 4, [](const Eigen::Vector3d&, double) { return Eigen::Vector3d(10.0, 0.0, 0.0); });
  std::vector<std::uint8_t> ball(grid.voxelCount());
  for (std::size_t i = 0; i < ball.size(); ++i) {
    const auto ijk = grid.ijkOf(i);
    ball[i] = grid.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])).norm() <= 12.0;
  }
  const VelocityField field(series, kRrMs, &ball);
  const auto trace = pathlines(field, {{Eigen::Vector3d::Zero(), 0.0}}, {}).front();
  EXPECT_EQ(trace.end, TraceEnd::Wall);
  EXPECT_NEAR(trace.pointsLps.back().x(), 12.0, 2.0);  // the mask's edge, within a voxel
  EXPECT_NEAR(trace.timesMs.back(), 120.0, 20.0);
  for (const auto& point : trace.pointsLps) EXPECT_LE(point.norm(), 13.0);
}

TEST(Streamlines, KeepToTheStreamSurfacesOfASteadyHelixAndStopAtTheWall) {
  // A steady helix: a Lamb-Oseen swirl about S (core 12 mm, 30 cm/s at most) and an axial jet
  // (20 cm/s on the axis, falling off over 20 mm). Its stream surfaces are the cylinders about
  // the axis; the swirl is not linear, so the grid's interpolation is tested too.
  const Eigen::Vector3d axis(1.0, -1.0, 0.0);
  const Field helix = [&](const Eigen::Vector3d& p, double) -> Eigen::Vector3d {
    const Eigen::Vector3d d(p.x() - axis.x(), p.y() - axis.y(), 0.0);
    const double r2 = std::max(d.squaredNorm(), 1e-12);
    const double swirl = 30.0 / 0.638 * 12.0 * (1.0 - std::exp(-r2 / 144.0)) / std::sqrt(r2);
    return swirl * Eigen::Vector3d::UnitZ().cross(d) / std::sqrt(r2) +
           Eigen::Vector3d(0, 0, 20.0 * std::exp(-r2 / 400.0));
  };
  const VolumeGeometry grid = obliqueGrid(41, 2.0);
  const FlowSeries series = sampled(grid, 1, helix);
  const VelocityField field(series, kRrMs);
  std::vector<Eigen::Vector3d> seeds;
  for (double r : {3.0, 8.0, 14.0}) seeds.push_back(axis + Eigen::Vector3d(r, 0.0, 0.0));
  double worst = 0.0;
  for (const auto& trace : streamlines(field, 0, seeds, {})) {
    ASSERT_GT(trace.pointsLps.size(), 50u);
    const double r = radiusAboutS(seeds[trace.seed], axis);
    for (const auto& point : trace.pointsLps)
      worst = std::max(worst, std::abs(radiusAboutS(point, axis) - r));
    // It goes both ways from its seed, which is among its points, at time 0.
    EXPECT_LT(trace.timesMs.front(), 0.0);
    EXPECT_GT(trace.timesMs.back(), 0.0);
    // It ends where the grid does (the field has no lumen): every point inside it.
    EXPECT_EQ(trace.end, TraceEnd::Wall);
    for (const auto& point : trace.pointsLps) EXPECT_TRUE(field.inLumen(point));
  }
  std::printf("steady helix: streamlines off their stream surface by at most %.3f mm\n", worst);
  EXPECT_LT(worst, 0.1 * 2.0);
}

TEST(Streamlines, StopWhereTheFlowStandsStillAndTracesBecomePolylines) {
  // A stagnation point flow towards the origin along L and away along P: a streamline seeded
  // on the L axis runs into the still point.
  const Field stagnation = [](const Eigen::Vector3d& p, double) -> Eigen::Vector3d {
    return Eigen::Vector3d(-p.x(), p.y(), 0.0);
  };
  const VolumeGeometry grid = obliqueGrid(31, 2.0);
  const FlowSeries series = sampled(grid, 1, stagnation);
  const VelocityField field(series, kRrMs);
  const auto traces = streamlines(field, 0, {{10.0, 0.0, 0.0}, {100.0, 0.0, 0.0}}, {});
  EXPECT_EQ(traces[0].end, TraceEnd::Still);
  EXPECT_LT(traces[0].pointsLps.back().norm(), 1.1);  // a step or two from it
  EXPECT_TRUE(traces[1].pointsLps.empty());           // seeded outside the grid
  const TracePolylines lines = tracePolylines(traces);
  ASSERT_EQ(lines.lines.lines.size(), 1u);
  EXPECT_EQ(lines.lines.pointsLps.size(), traces[0].pointsLps.size());
  EXPECT_EQ(lines.speedsCmS.size(), lines.lines.pointsLps.size());
  EXPECT_EQ(lines.seeds.front(), 0.0f);
}

TEST(RegionSeeds, EveryNthVoxelOfTheRegionInTheLumenReleasedAtItsTime) {
  // A ball of radius 6 mm in a 20 mm cube of 1 x 1 x 2 mm voxels; the region its voxels. Seeds
  // 2 mm apart: every 2nd voxel along i and j, every one along k, all in the lumen.
  FlowSeries s;
  s.geometry.size = {20, 20, 10};
  s.geometry.spacingMm = {1.0, 1.0, 2.0};
  s.allocate(s.geometry, 3);
  s.triggerTimesMs = {0.0, 100.0, 200.0};
  std::vector<std::uint8_t> lumen(s.geometry.voxelCount(), 0);
  std::vector<std::uint32_t> region;
  const Eigen::Vector3d centre(9.5, 9.5, 9.0);
  for (std::size_t v = 0; v < lumen.size(); ++v) {
    const auto ijk = s.geometry.ijkOf(v);
    if ((s.geometry.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])) - centre).norm() <= 6.0) {
      lumen[v] = 1;
      region.push_back(static_cast<std::uint32_t>(v));
    }
  }
  const analysis::VelocityField field(s, 300.0, &lumen);
  const auto seeds = analysis::regionSeeds(region, 2.0, 100.0, field);
  std::size_t expected = 0;
  for (const std::uint32_t v : region) {
    const auto ijk = s.geometry.ijkOf(v);
    const Eigen::Vector3d p = s.geometry.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2]));
    expected += ijk[0] % 2 == 0 && ijk[1] % 2 == 0 && field.inLumen(p);
  }
  ASSERT_GT(expected, 50u);
  EXPECT_EQ(seeds.size(), expected);
  for (const auto& seed : seeds) {
    EXPECT_EQ(seed.timeMs, 100.0);
    EXPECT_TRUE(field.inLumen(seed.lps));
    const Eigen::Vector3d ijk = s.geometry.ijkFromLps(seed.lps);
    EXPECT_NEAR(std::fmod(ijk[0], 2.0), 0.0, 1e-9);
    EXPECT_NEAR(std::fmod(ijk[1], 2.0), 0.0, 1e-9);
  }
}
