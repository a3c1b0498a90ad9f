// Pulse wave velocity on the arch phantom whose wave travels along its centreline at 5 m/s
// (aorta-pwv), scanned as the demo case is (20 frames of 50 ms: the transit over the whole arch
// is under a frame): `process` with planes on the ascending leg, the arch's top and the
// descending leg measures their distance along the centreline and the speed by each method
// within 10 %, and the report says it; planes that the vessel does not join are not measured.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "TestSupport.h"
#include "flowlens/phantom/Phantoms.h"
#include "flowlens/pipeline/Case.h"
#include "flowlens/pipeline/CasePulseWave.h"

using namespace flowlens;
using namespace flowlens::pipeline;

TEST(PulseWave, AlongTheArchWithinTenPercentByEachMethod) {
  test::TempDir dir("pulse-wave");
  std::string log;
  ASSERT_EQ(
      test::runCli("phantom --out " + (dir / "case").string() + " --shape aorta-pwv --quiet", &log),
      0)
      << log;
  // The arch about phantom.json's centre (Phantoms.h's defaults): the legs at P = centre -+ 35
  // mm, the arch's top 22.5 + 35 mm above the centre; planes 40 mm below the arch's start.
  const Eigen::Vector3d centre = test::writtenPhantomCentre(dir / "case");
  const phantom::AorticArchParams arch;
  const double start = 0.5 * (arch.legLengthMm - arch.archRadiusMm);  // above the centre
  const auto plane = [&](const char* name, const Eigen::Vector3d& at, const Eigen::Vector3d& n) {
    return nlohmann::json{{"name", name},
                          {"centre_lps_mm", {at.x(), at.y(), at.z()}},
                          {"normal_lps", {n.x(), n.y(), n.z()}},
                          {"radius_mm", 16}};
  };
  const nlohmann::json planes = {
      {"quantification",
       {{"planes",
         {plane("ascending", centre + Eigen::Vector3d(0, -arch.archRadiusMm, start - 40),
                {0, 0, 1}),
          plane("top", centre + Eigen::Vector3d(0, 0, start + arch.archRadiusMm), {0, 1, 0}),
          plane("descending", centre + Eigen::Vector3d(0, arch.archRadiusMm, start - 40),
                {0, 0, -1})}}}}};
  ASSERT_EQ(test::processWithParameters(dir / "case", dir / "out", planes.dump(), &log), 0) << log;
  const auto metrics = nlohmann::json::parse(std::ifstream(dir / "out" / "metrics.json"));
  const auto& wave = metrics.at("pulse_wave_velocity");
  ASSERT_TRUE(wave.at("not_measured").is_null()) << wave.dump();
  const double halfCircle = std::numbers::pi * arch.archRadiusMm;
  const double truthMm[] = {0.0, 40.0 + 0.5 * halfCircle, 80.0 + halfCircle};
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(wave.at("planes").at(i).at("distance_along_centreline_mm").get<double>(),
                truthMm[i], 0.03 * truthMm[2])
        << i;
  for (const auto& [method, v] : wave.at("velocity_m_per_s").items()) {
    std::cout << method << ": " << v << " m/s against " << phantom::kPhantomPulseWaveVelocityMS
              << "\n";
    EXPECT_NEAR(v.get<double>(), phantom::kPhantomPulseWaveVelocityMS,
                0.1 * phantom::kPhantomPulseWaveVelocityMS)
        << method;
  }
  EXPECT_EQ(wave.at("velocity_m_per_s").size(), 3u);
  ASSERT_EQ(test::runCli("report " + (dir / "out").string() + " --out " +
                             (dir / "report.html").string() + " --no-renders --quiet",
                         &log),
            0)
      << log;
  const std::string page = test::readFile(dir / "report.html");
  EXPECT_NE(page.find("<th>Pulse wave velocity</th><td>"), std::string::npos);
  EXPECT_NE(page.find("m/s (cross-correlation), over "), std::string::npos);

  // A plane beside the vessel: no path joins the planes, and no speed is made up.
  Case theCase(dir / "case" / "dicom");
  CaseParameters p;
  p.quantification.planes = {planeFromJson(planes["quantification"]["planes"][0], 0),
                             planeFromJson(plane("beside", centre, {0, 0, 1}), 1)};
  theCase.setParameters(p);
  theCase.run(StageCache(std::nullopt));
  const auto correction = theCase.correction();
  const PulseWave none =
      casePulseWave(p, theCase.planeFlows(), correction->series->geometry,
                    theCase.segmentation()->segmentation.mask, correction->series->triggerTimesMs,
                    theCase.analysis()->rrIntervalMs);
  EXPECT_NE(none.notMeasured.find(
                "no path in the vessel joins the centres of planes ascending and beside"),
            std::string::npos)
      << none.notMeasured;
  for (const double v : none.velocityMS) EXPECT_TRUE(std::isnan(v));
  // Planes given against the flow (the descending leg first): the wave arrives earlier
  // downstream, which is no speed, and is said so.
  p.quantification.planes = {planeFromJson(planes["quantification"]["planes"][2], 0),
                             planeFromJson(planes["quantification"]["planes"][0], 1)};
  theCase.setPlanes(p.quantification.planes);
  const PulseWave backwards =
      casePulseWave(p, theCase.planeFlows(), correction->series->geometry,
                    theCase.segmentation()->segmentation.mask, correction->series->triggerTimesMs,
                    theCase.analysis()->rrIntervalMs);
  EXPECT_NE(backwards.notMeasured.find("no speed from 0 to 25 m/s"), std::string::npos)
      << backwards.notMeasured;
}
