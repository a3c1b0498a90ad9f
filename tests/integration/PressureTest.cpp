// Relative pressure through the whole case on the CLI's stenosis phantom (its own scan: noise at
// SNR 15, segmentation): the drop from a plane upstream to the throat and from the throat to a
// plane downstream against the phantom's own work-energy balance, integrated here from its
// analytic velocity (the advected kinetic energy of its parabolic profiles, the unsteady term and
// the viscous dissipation) within 15 % at the peak frame; and the field `process` writes for
// ParaView, referred to the first plane.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "TestSupport.h"
#include "flowlens/analysis/RelativePressure.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/phantom/Phantoms.h"

using namespace flowlens;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDensity = 1060.0;    // kg/m^3, blood as the case's defaults take it
constexpr double kViscosity = 3.5e-3;  // Pa s

// The work-energy balance of the phantom's analytic flow between the sections at zFrom and zTo
// (mm along the tube from the throat) at `timeMs` over a 1000 ms cycle: (dE/dt + advected
// kinetic energy out less in + viscous dissipation) / flow rate, Pa. Midpoint quadrature over
// the axisymmetric tube; the velocity gradient by central differences of the analytic field.
double analyticDropPa(const phantom::StenosisPhantom& s, const Eigen::Vector3d& centre,
                      double zFrom, double zTo, double timeMs) {
  constexpr int kAlong = 250, kAcross = 120;
  const auto u = [&](double r, double z, double t) {
    return Eigen::Vector3d(s.velocityCmS(centre + Eigen::Vector3d(r, 0, z), t / 1000.0) * 1e-2);
  };
  const auto section = [&](double z, double t, double& flow, double& energyFlux) {
    const double radius = s.radiusAtMm(z), dr = radius / kAcross;
    flow = energyFlux = 0.0;
    for (int i = 0; i < kAcross; ++i) {
      const double r = (i + 0.5) * dr;
      const Eigen::Vector3d v = u(r, z, t);
      const double area = 2.0 * kPi * r * dr * 1e-6;
      flow += v.z() * area;
      energyFlux += 0.5 * kDensity * v.squaredNorm() * v.z() * area;
    }
  };
  const auto energyAndDissipation = [&](double t, double& energy, double& dissipation) {
    energy = dissipation = 0.0;
    const double dz = (zTo - zFrom) / kAlong, h = 1e-3;
    for (int k = 0; k < kAlong; ++k) {
      const double z = zFrom + (k + 0.5) * dz;
      const double radius = s.radiusAtMm(z), dr = radius / kAcross;
      for (int i = 0; i < kAcross; ++i) {
        const double r = (i + 0.5) * dr;
        const double volume = 2.0 * kPi * r * dr * dz * 1e-9;
        energy += 0.5 * kDensity * u(r, z, t).squaredNorm() * volume;
        Eigen::Matrix3d j;  // 1/s, at (r, 0, z)
        for (int a = 0; a < 3; ++a) {
          Eigen::Vector3d step = Eigen::Vector3d::Zero();
          step[a] = h;
          const Eigen::Vector3d at(r, 0, z);
          const Eigen::Vector3d plus = at + step, minus = at - step;
          const auto v = [&](const Eigen::Vector3d& q) {
            return Eigen::Vector3d(s.velocityCmS(centre + q, t / 1000.0) * 1e-2);
          };
          j.col(a) = (v(plus) - v(minus)) / (2.0 * h * 1e-3);
        }
        const Eigen::Matrix3d e = 0.5 * (j + j.transpose());
        dissipation += 2.0 * kViscosity * e.squaredNorm() * volume;
      }
    }
  };
  double qIn, fluxIn, qOut, fluxOut, energy, dissipation, before, after, unused;
  section(zFrom, timeMs, qIn, fluxIn);
  section(zTo, timeMs, qOut, fluxOut);
  energyAndDissipation(timeMs, energy, dissipation);
  energyAndDissipation(timeMs - 1.0, before, unused);
  energyAndDissipation(timeMs + 1.0, after, unused);
  const double energyRate = (after - before) / 2e-3;
  return (energyRate + fluxOut - fluxIn + dissipation) / (0.5 * (qIn + qOut));
}

}  // namespace

TEST(Pressure, AcrossTheStenosisWithinFifteenPercentOfThePhantomsBalance) {
  test::TempDir dir("pressure");
  std::string log;
  ASSERT_EQ(
      test::runCli("phantom --out " + (dir / "case").string() + " --shape stenosis --quiet", &log),
      0)
      << log;
  const Eigen::Vector3d centre = test::writtenPhantomCentre(dir / "case");
  const double peak = nlohmann::json::parse(std::ifstream(dir / "case" / "phantom.json"))
                          .at("peak_speed_cm_per_s")
                          .get<double>();
  // Planes 25 mm either side of the throat (the stenosis reaches 15 mm) and at the throat.
  const auto plane = [&](const char* name, double z) {
    const Eigen::Vector3d at = centre + Eigen::Vector3d(0, 0, z);
    return nlohmann::json{{"name", name},
                          {"centre_lps_mm", {at.x(), at.y(), at.z()}},
                          {"normal_lps", {0, 0, 1}},
                          {"radius_mm", 15}};
  };
  const nlohmann::json planes = {
      {"quantification",
       {{"planes", {plane("upstream", -25), plane("throat", 0), plane("downstream", 25)}}}}};
  ASSERT_EQ(test::processWithParameters(dir / "case", dir / "out", planes.dump(), &log), 0) << log;
  const auto metrics = nlohmann::json::parse(std::ifstream(dir / "out" / "metrics.json"));
  const auto& pressure = metrics.at("relative_pressure");
  ASSERT_EQ(pressure.at("drops").size(), 2u) << pressure.dump();

  // The trigger times, from the field's series.
  const auto series = io::readPvd(dir / "out" / "relative_pressure.pvd");
  phantom::StenosisParams params;
  params.peakAxialCmS = peak;
  phantom::StenosisPhantom stenosis(params);
  stenosis.setCentre(centre);
  const double along[] = {-25, 0, 25};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& drop = pressure.at("drops").at(i);
    ASSERT_TRUE(drop.at("not_measured").is_null()) << drop.dump();
    const auto frame = drop.at("peak_frame").get<std::size_t>();
    const double timeMs = drop.at("peak_time_ms").get<double>();
    const double truth =
        analyticDropPa(stenosis, centre, along[i], along[i + 1], timeMs) / analysis::kPaPerMmHg;
    const double measured = drop.at("peak_drop_mmHg").get<double>();
    std::cout << drop.at("from").get<std::string>() << " -> " << drop.at("to").get<std::string>()
              << ": " << measured << " mmHg at frame " << frame << " against " << truth
              << " mmHg\n";
    EXPECT_NEAR(measured, truth, 0.15 * std::abs(truth)) << drop.dump();
    // Every frame measured (the flow at least a fifth of its peak) within 15 % of the peak.
    const auto& perFrame = drop.at("drop_mmHg_per_frame");
    for (std::size_t f = 0; f < perFrame.size(); ++f) {
      if (perFrame[f].is_null()) continue;
      ASSERT_LT(f, series.size());
      const double t = series[f].time;
      EXPECT_NEAR(
          perFrame[f].get<double>(),
          analyticDropPa(stenosis, centre, along[i], along[i + 1], t) / analysis::kPaPerMmHg,
          0.15 * std::abs(truth))
          << "frame " << f;
    }
  }
  // Into the throat the pressure falls; out of it, this laminar model recovers it.
  EXPECT_GT(pressure.at("drops").at(0).at("peak_drop_mmHg").get<double>(), 0.0);
  EXPECT_LT(pressure.at("drops").at(1).at("peak_drop_mmHg").get<double>(), 0.0);

  // The field: NaN outside the vessel, 0 at the reference (the upstream plane's lumen centre),
  // below it at the throat's centre in systole.
  ASSERT_EQ(series.size(), pressure.at("drops").at(0).at("drop_mmHg_per_frame").size());
  const std::size_t systole = pressure.at("drops").at(0).at("peak_frame").get<std::size_t>();
  const auto field = io::readVti(dir / "out" / series.at(systole).relativeFile);
  const auto& values = field.array("relative_pressure_mmHg").at(0);
  const auto at = [&](const Eigen::Vector3d& lps) {
    const Eigen::Vector3d ijk = field.geometry.ijkFromLps(lps);
    return sampleTrilinear(field.geometry, values.data(), ijk.array().round().matrix());
  };
  const auto ref = pressure.at("field_reference").at("point_lps_mm");
  EXPECT_NEAR(at(Eigen::Vector3d(ref[0].get<double>(), ref[1].get<double>(), ref[2].get<double>())),
              0.0, 0.05);
  EXPECT_LT(at(centre), -0.5);
  EXPECT_TRUE(std::isnan(at(centre + Eigen::Vector3d(25, 0, 0))));
}
