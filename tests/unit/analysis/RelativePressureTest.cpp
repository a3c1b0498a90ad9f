// Relative pressure on analytic flows in a tube oblique to an oblique, anisotropic grid, each term
// of the momentum balance alone against its closed form: solid-body rotation (the centripetal
// pressure rho Omega^2 r^2 / 2), Poiseuille flow (the viscous drop 4 mu Vmax / R^2 per length)
// and plug flow that speeds up and slows down (the unsteady drop rho dU/dt per length).

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "flowlens/analysis/RelativePressure.h"
#include "flowlens/analysis/WorkEnergyPressure.h"
#include "flowlens/core/Error.h"

using namespace flowlens;

namespace {

constexpr double kRadiusMm = 10.0;
constexpr std::size_t kFrames = 20;
constexpr double kCycleMs = 1000.0;
constexpr double kPi = std::numbers::pi;

// The velocity (cm/s, LPS) at an offset from the tube's centre (mm) at a trigger time (ms).
using Field = std::function<Eigen::Vector3d(const Eigen::Vector3d& offsetMm, double timeMs)>;

struct TubeStudy {
  FlowSeries series;
  std::vector<std::uint8_t> lumen;
  Eigen::Vector3d centre{-20, 10, 5};
  Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();
  // A unit vector square to the axis.
  Eigen::Vector3d across() const { return axis.cross(Eigen::Vector3d::UnitX()).normalized(); }
};

// A box of about 64 mm, voxels 1.6 x 1.8 x 2.0 mm on tilted axes, holding a tube of kRadiusMm
// along `axis` through its centre: the lumen is the voxels whose centres lie in it.
TubeStudy obliqueTube(const Field& field) {
  TubeStudy t;
  VolumeGeometry& g = t.series.geometry;
  g.spacingMm = {1.6, 1.8, 2.0};
  for (int a = 0; a < 3; ++a) g.size[a] = int(std::lround(64.0 / g.spacingMm[a]));
  g.direction = rotationFromLpsAnglesDeg(15, -25, 40);
  const Eigen::Vector3d half(0.5 * (g.size[0] - 1), 0.5 * (g.size[1] - 1), 0.5 * (g.size[2] - 1));
  g.originLps = t.centre - g.direction * (g.spacingMm.asDiagonal() * half);
  t.series.allocate(g, kFrames);
  for (std::size_t f = 0; f < kFrames; ++f)
    t.series.triggerTimesMs[f] = kCycleMs * double(f) / kFrames;
  t.lumen.assign(g.voxelCount(), 0);
  for (std::size_t v = 0; v < g.voxelCount(); ++v) {
    const auto ijk = g.ijkOf(v);
    const Eigen::Vector3d d = g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])) - t.centre;
    t.lumen[v] = (d - d.dot(t.axis) * t.axis).norm() <= kRadiusMm;
    if (!t.lumen[v]) continue;
    for (std::size_t f = 0; f < kFrames; ++f) {
      const Eigen::Vector3d u = field(d, t.series.triggerTimesMs[f]);
      for (int c = 0; c < 3; ++c) t.series.velocityCmS[f][c][v] = float(u[c]);
    }
  }
  return t;
}

double pressureAt(const TubeStudy& t, const analysis::RelativePressure& p, std::size_t frame,
                  const Eigen::Vector3d& offsetMm) {
  const Eigen::Vector3d lps = t.centre + offsetMm;
  const std::int32_t piece = analysis::lumenPieceAt(t.series.geometry, p, lps);
  return analysis::pressureAtPa(t.series.geometry, p, frame, piece, lps);
}

}  // namespace

TEST(RelativePressureTest, SolidBodyRotationGivesTheCentripetalPressure) {
  const double omega = 20.0;  // rad/s: 20 cm/s at the wall
  TubeStudy t;
  t = obliqueTube([&](const Eigen::Vector3d& d, double) {
    return Eigen::Vector3d(omega * t.axis.cross(d) * 0.1);  // mm/s -> cm/s
  });
  const auto p = analysis::relativePressure(t.series, t.lumen, kCycleMs);
  const double rM = 8e-3;
  const double expectedPa = analysis::kBloodDensityKgM3 * omega * omega * rM * rM / 2.0;
  for (const std::size_t frame : {0u, 7u}) {
    const double measured = pressureAt(t, p, frame, 8.0 * t.across()) -
                            pressureAt(t, p, frame, Eigen::Vector3d::Zero());
    EXPECT_NEAR(measured, expectedPa, 0.02 * expectedPa) << "frame " << frame;
  }
}

TEST(RelativePressureTest, PoiseuilleFlowGivesTheViscousDrop) {
  const double peakCmS = 100.0;
  TubeStudy t;
  t = obliqueTube([&](const Eigen::Vector3d& d, double) {
    const double r = (d - d.dot(t.axis) * t.axis).norm();
    return Eigen::Vector3d(peakCmS * (1.0 - r * r / (kRadiusMm * kRadiusMm)) * t.axis);
  });
  const auto p = analysis::relativePressure(t.series, t.lumen, kCycleMs);
  // dp/dz = -4 mu Vmax / R^2 (Pa/m) over 30 mm along the flow.
  const double expectedDropPa = 4.0 * analysis::kBloodViscosityMPaS * 1e-3 * peakCmS * 1e-2 /
                                (kRadiusMm * kRadiusMm * 1e-6) * 30e-3;
  const double drop = pressureAt(t, p, 3, -15.0 * t.axis) - pressureAt(t, p, 3, 15.0 * t.axis);
  EXPECT_NEAR(drop, expectedDropPa, 0.03 * expectedDropPa);
}

TEST(RelativePressureTest, AcceleratingFlowGivesTheUnsteadyDrop) {
  const double amplitudeCmS = 50.0, omega = 2.0 * kPi / (kCycleMs * 1e-3);
  TubeStudy t;
  t = obliqueTube([&](const Eigen::Vector3d&, double timeMs) {
    return Eigen::Vector3d(amplitudeCmS * std::sin(omega * timeMs * 1e-3) * t.axis);
  });
  const auto p = analysis::relativePressure(t.series, t.lumen, kCycleMs);
  // dp/dz = -rho dU/dt; at frame 0 (t = 0, across the cycle's end) dU/dt is at its largest, at
  // frame 10 at its most negative, and at frame 5 zero. Central differences over two frames
  // see sin(omega dt) / (omega dt) of it: 0.984 at 20 frames.
  const double dt = kCycleMs * 1e-3 / kFrames;
  const double seen = std::sin(omega * dt) / (omega * dt);
  const double expectedDropPa =
      analysis::kBloodDensityKgM3 * amplitudeCmS * 1e-2 * omega * seen * 30e-3;
  const auto drop = [&](std::size_t frame) {
    return pressureAt(t, p, frame, -15.0 * t.axis) - pressureAt(t, p, frame, 15.0 * t.axis);
  };
  EXPECT_NEAR(drop(0), expectedDropPa, 0.01 * expectedDropPa);
  EXPECT_NEAR(drop(10), -expectedDropPa, 0.01 * expectedDropPa);
  EXPECT_NEAR(drop(5), 0.0, 0.01 * expectedDropPa);
}

TEST(RelativePressureTest, EachPieceOfTheLumenHasItsOwnReference) {
  // Two pieces: the tube cut in two across its middle. Each has mean 0, and a position in one
  // has no pressure in the other.
  TubeStudy t;
  t = obliqueTube([&](const Eigen::Vector3d&, double timeMs) {
    return Eigen::Vector3d(30.0 * std::sin(2.0 * kPi * timeMs / kCycleMs) * t.axis);
  });
  const VolumeGeometry& g = t.series.geometry;
  for (std::size_t v = 0; v < g.voxelCount(); ++v) {
    const auto ijk = g.ijkOf(v);
    const double along =
        (g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])) - t.centre).dot(t.axis);
    if (std::abs(along) < 3.0) t.lumen[v] = 0;
  }
  const auto p = analysis::relativePressure(t.series, t.lumen, kCycleMs);
  const std::size_t frame = 0;
  double sums[2] = {0, 0};
  for (std::size_t v = 0; v < g.voxelCount(); ++v)
    if (p.pieceOf[v] >= 0) {
      ASSERT_LT(p.pieceOf[v], 2);
      sums[p.pieceOf[v]] += p.pressurePa.at(frame, v);
    }
  EXPECT_NEAR(sums[0], 0.0, 1e-3);
  EXPECT_NEAR(sums[1], 0.0, 1e-3);
  const std::int32_t piece = analysis::lumenPieceAt(g, p, t.centre - 15.0 * t.axis);
  ASSERT_GE(piece, 0);
  EXPECT_EQ(analysis::lumenPieceAt(g, p, t.centre + 2.0 * kRadiusMm * t.across()), -1);
  const Eigen::Vector3d downstream = t.centre + 15.0 * t.axis;
  EXPECT_TRUE(std::isnan(analysis::pressureAtPa(g, p, frame, piece, downstream)));
  EXPECT_TRUE(std::isfinite(analysis::pressureAtPa(g, p, frame, 1 - piece, downstream)));
}

TEST(RelativePressureTest, RefusesWhatItCannotMeasure) {
  TubeStudy t =
      obliqueTube([](const Eigen::Vector3d&, double) { return Eigen::Vector3d(0, 0, 1); });
  EXPECT_THROW(analysis::relativePressure(t.series, {1, 0, 1}, kCycleMs), InputError);
  EXPECT_THROW(analysis::relativePressure(t.series, t.lumen, t.series.triggerTimesMs.back()),
               InputError);
  t.series.triggerTimesMs.resize(2);
  t.series.velocityCmS.resize(2);
  t.series.magnitude.resize(2);
  EXPECT_THROW(analysis::relativePressure(t.series, t.lumen, kCycleMs), InputError);
}

namespace {

// Planes square to the tube at +-15 mm along it, reading the lumen by the mask.
std::pair<analysis::MeasurementPlane, analysis::MeasurementPlane> planesAcross(const TubeStudy& t) {
  analysis::MeasurementPlane inlet{t.centre - 15.0 * t.axis, t.axis, 14.0, &t.lumen, nullptr};
  analysis::MeasurementPlane outlet{t.centre + 15.0 * t.axis, -t.axis, 14.0, &t.lumen, nullptr};
  return {inlet, outlet};
}

}  // namespace

TEST(WorkEnergyPressureTest, PoiseuilleFlowGivesTheViscousDrop) {
  const double peakCmS = 100.0;
  TubeStudy t;
  t = obliqueTube([&](const Eigen::Vector3d& d, double) {
    const double r = (d - d.dot(t.axis) * t.axis).norm();
    return Eigen::Vector3d(peakCmS * (1.0 - r * r / (kRadiusMm * kRadiusMm)) * t.axis);
  });
  const auto [inlet, outlet] = planesAcross(t);
  const auto drop = analysis::workEnergyDrop(t.series, t.lumen, inlet, outlet, kCycleMs);
  const double expectedPa = 4.0 * analysis::kBloodViscosityMPaS * 1e-3 * peakCmS * 1e-2 /
                            (kRadiusMm * kRadiusMm * 1e-6) * 30e-3;
  ASSERT_EQ(drop.dropPaPerFrame.size(), kFrames);
  EXPECT_NEAR(drop.dropPaPerFrame[4], expectedPa, 0.1 * expectedPa);
  // The tube between the planes: pi R^2 x 30 mm.
  EXPECT_NEAR(drop.regionVolumeMl, kPi * kRadiusMm * kRadiusMm * 30.0 * 1e-3, 0.5);
}

TEST(WorkEnergyPressureTest, AcceleratingFlowGivesTheUnsteadyDrop) {
  // Plug flow that never reverses: U = U0 (1.5 + sin(omega t)), so dp/dz = -rho dU/dt.
  const double amplitudeCmS = 40.0, omega = 2.0 * kPi / (kCycleMs * 1e-3);
  TubeStudy t;
  t = obliqueTube([&](const Eigen::Vector3d&, double timeMs) {
    return Eigen::Vector3d(amplitudeCmS * (1.5 + std::sin(omega * timeMs * 1e-3)) * t.axis);
  });
  const auto [inlet, outlet] = planesAcross(t);
  const auto drop = analysis::workEnergyDrop(t.series, t.lumen, inlet, outlet, kCycleMs);
  const double dt = kCycleMs * 1e-3 / kFrames;
  for (const std::size_t frame : {0u, 3u, 10u}) {
    const double timeS = kCycleMs * 1e-3 * double(frame) / kFrames;
    const double u = amplitudeCmS * 1e-2 * (1.5 + std::sin(omega * timeS));
    // dE/dt from frames 2 dt apart: rho V (u(t + dt)^2 - u(t - dt)^2) / (4 dt); per flow u A.
    const auto uAt = [&](double s) { return amplitudeCmS * 1e-2 * (1.5 + std::sin(omega * s)); };
    const double seen =
        (uAt(timeS + dt) * uAt(timeS + dt) - uAt(timeS - dt) * uAt(timeS - dt)) / (4.0 * dt * u);
    const double expectedPa = analysis::kBloodDensityKgM3 * seen * 30e-3;
    EXPECT_NEAR(drop.dropPaPerFrame[frame], expectedPa, 0.05 * std::abs(expectedPa) + 1.0)
        << "frame " << frame;
  }
  EXPECT_NEAR(drop.dropPaPerFrame[0],
              analysis::kBloodDensityKgM3 * amplitudeCmS * 1e-2 * omega * 30e-3,
              0.06 * analysis::kBloodDensityKgM3 * amplitudeCmS * 1e-2 * omega * 30e-3);
}

TEST(WorkEnergyPressureTest, NeedsTheVesselToJoinThePlanes) {
  TubeStudy t;
  t = obliqueTube([&](const Eigen::Vector3d&, double) { return Eigen::Vector3d(20.0 * t.axis); });
  const VolumeGeometry& g = t.series.geometry;
  for (std::size_t v = 0; v < g.voxelCount(); ++v) {
    const auto ijk = g.ijkOf(v);
    if (std::abs((g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])) - t.centre).dot(t.axis)) <
        3.0)
      t.lumen[v] = 0;
  }
  const auto [inlet, outlet] = planesAcross(t);
  try {
    analysis::workEnergyDrop(t.series, t.lumen, inlet, outlet, kCycleMs);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not join"), std::string::npos) << e.what();
  }
}

TEST(WorkEnergyPressureTest, RefusesARegionBloodCouldLeaveOtherwiseThanThroughThePlanes) {
  TubeStudy t;
  t = obliqueTube([&](const Eigen::Vector3d&, double) { return Eigen::Vector3d(20.0 * t.axis); });
  const auto message = [&](const analysis::MeasurementPlane& inlet,
                           const analysis::MeasurementPlane& outlet) {
    try {
      analysis::workEnergyDrop(t.series, t.lumen, inlet, outlet, kCycleMs);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto [inlet, outlet] = planesAcross(t);
  // A disk narrower than the lumen: the fill passes round it.
  analysis::MeasurementPlane narrow = outlet;
  narrow.radiusMm = 6.0;
  EXPECT_NE(message(inlet, narrow).find("passes round the second plane's disk"), std::string::npos)
      << message(inlet, narrow);
  analysis::MeasurementPlane narrowInlet = inlet;
  narrowInlet.radiusMm = 6.0;
  EXPECT_NE(message(narrowInlet, outlet).find("passes round the first plane's disk"),
            std::string::npos)
      << message(narrowInlet, outlet);
  // A second plane where the tube's axis is 2 voxels from the grid's face: the tube (radius 10
  // mm) leaves the field of view before it.
  analysis::MeasurementPlane outside = outlet;
  const VolumeGeometry& g = t.series.geometry;
  const auto nearFace = [&](double along) {
    const Eigen::Vector3d ijk = g.ijkFromLps(t.centre + along * t.axis);
    for (int a = 0; a < 3; ++a)
      if (ijk[a] < 2.0 || ijk[a] > g.size[a] - 3.0) return true;
    return false;
  };
  double along = 15.0;
  while (!nearFace(along)) along += 0.5;
  outside.centreLps = t.centre + along * t.axis;
  EXPECT_NE(message(inlet, outside).find("leaves the field of view"), std::string::npos)
      << message(inlet, outside);
}
