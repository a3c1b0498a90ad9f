// Wall shear stress through the whole case on the CLI's arch phantom (its own scan: noise,
// segmentation, the surface): at the peak frame the wall's median against the median of the
// phantom's analytic wall shear at the same vertices (within 15 %, though the segmented wall lies
// inside the lumen); the files `process` writes for ParaView; and the viscosity, measured on the
// results, scales it without running a stage again.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "TestSupport.h"
#include "flowlens/io/PngFile.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/VtpFile.h"
#include "flowlens/phantom/Phantoms.h"
#include "flowlens/pipeline/Case.h"
#include "flowlens/pipeline/CaseWallShear.h"

using namespace flowlens;
using namespace flowlens::pipeline;
namespace fs = std::filesystem;

namespace {

// The arch phantom's wall shear at the wall point nearest `lps` (mPa s, phase in [0, 1)): the
// viscosity times the slope of its velocity (the part along the wall) at the wall, by the
// one-sided difference (4 u(e) - u(2 e)) / 2e along the inward radius, Pa.
Eigen::Vector3d analyticWallShearPa(const phantom::AorticArchPhantom& arch,
                                    const Eigen::Vector3d& lps, double phase,
                                    double viscosityMPaS) {
  const auto c = arch.closestCentrelinePoint(lps);
  const Eigen::Vector3d outward = (lps - c.point).normalized();
  const double radius = arch.params().tubeRadiusMm, e = 1e-3;
  const auto tangential = [&](double depth) {
    const Eigen::Vector3d v = arch.velocityCmS(c.point + (radius - depth) * outward, phase);
    return Eigen::Vector3d(v - v.dot(outward) * outward);
  };
  return viscosityMPaS * 0.01 * (4.0 * tangential(e) - tangential(2.0 * e)) / (2.0 * e);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? std::nan("") : v[v.size() / 2];
}

// The arch phantom written with `phantomArguments`, run as a case with a plane on its ascending
// leg, and its wall shear at the whole wall's peak frame against the phantom's.
struct ArchWallShear {
  std::unique_ptr<Case> theCase;
  CaseParameters parameters;
  std::vector<WallShearRegion> regions;
  double error = 0.0;         // of the median over the wall's vertices with a value
  double wallRadiusMm = 0.0;  // the segmented wall's median distance from the centreline
  std::size_t measured = 0, vertices = 0;
};

ArchWallShear archWallShear(const test::TempDir& dir, const std::string& phantomArguments) {
  std::string log;
  EXPECT_EQ(
      test::runCli("phantom --out " + (dir / "case").string() + " " + phantomArguments + " --quiet",
                   &log),
      0)
      << log;
  phantom::AorticArchPhantom arch;
  arch.setCentre(test::writtenPhantomCentre(dir / "case"));
  ArchWallShear out;
  out.theCase = std::make_unique<Case>(dir / "case" / "dicom");
  CaseParameters& p = out.parameters;
  p.quantification.planes = {
      {"ascending", arch.centreLps() + Eigen::Vector3d(0, -35, -20), {0, 0, 1}, 16, {}}};
  out.theCase->setParameters(p);
  out.theCase->run(StageCache(std::nullopt));
  const auto shear = out.theCase->wallShear();
  const TriangleMesh& wall = out.theCase->segmentation()->surface;
  out.regions = wallShearRegions(p, wall, *shear);
  const std::size_t peak = out.regions.at(0).peakFrame;
  const double phase = double(peak) / double(shear->perFramePa.size());
  std::vector<double> measured, truth, radii;
  for (std::size_t v = 0; v < wall.pointsLps.size(); ++v) {
    const Eigen::Vector3d x = wall.pointsLps[v].cast<double>();
    radii.push_back(arch.closestCentrelinePoint(x).distanceMm);
    const Eigen::Vector3f w = shear->perFramePa[peak][v];
    if (!w.allFinite()) continue;
    measured.push_back(w.norm());
    truth.push_back(
        analyticWallShearPa(arch, x, phase, p.quantification.blood.viscosityMPaS).norm());
  }
  out.error = median(measured) / median(truth) - 1.0;
  out.wallRadiusMm = median(radii);
  out.measured = measured.size();
  out.vertices = wall.pointsLps.size();
  std::cout << "arch phantom " << phantomArguments << ", frame " << peak << ": median WSS "
            << median(measured) << " Pa against " << median(truth) << " analytic ("
            << 100.0 * out.error << " %) over " << out.measured << " of " << out.vertices
            << " vertices; the wall's median radius " << out.wallRadiusMm << " mm against "
            << arch.params().tubeRadiusMm << "\n";
  EXPECT_NEAR(out.regions[0].peakMedianPa, median(measured), 0.02 * median(measured));
  return out;
}

}  // namespace

// 2 mm voxels at SNR 20. The PCMRA mask leaves out the slow layer at the wall: the segmented
// wall lies about 0.6 mm inside the lumen, and no slip there would overestimate the wall shear by
// 40 %.
TEST(WallShear, OnTheArchPhantomsScanAgainstItsAnalyticWallShearAtThePeakFrame) {
  test::TempDir dir("wall-shear");
  const ArchWallShear a =
      archWallShear(dir, "--size 64x64x56 --spacing 2x2x2 --frames 10 --venc 160 --snr 20");
  EXPECT_GT(a.measured, a.vertices * 8 / 10);
  EXPECT_LT(a.wallRadiusMm, phantom::AorticArchParams{}.tubeRadiusMm - 0.3);
  EXPECT_LT(std::abs(a.error), 0.15);
  // The ascending plane's band: a ring of wall 20 mm long about the leg.
  EXPECT_GT(a.regions[1].vertices, 50u);
  EXPECT_LT(a.regions[1].vertices, a.vertices / 4);

  // Twice the viscosity, twice the wall shear, and no stage runs again.
  CaseParameters thicker = a.parameters;
  thicker.quantification.blood.viscosityMPaS *= 2.0;
  a.theCase->setParameters(thicker);
  for (const auto stage :
       {ParameterStage::Correction, ParameterStage::Segmentation, ParameterStage::Analysis})
    EXPECT_TRUE(a.theCase->upToDate(stage));
  const auto doubled =
      wallShearRegions(thicker, a.theCase->segmentation()->surface, *a.theCase->wallShear());
  EXPECT_NEAR(doubled[0].peakMedianPa, 2.0 * a.regions[0].peakMedianPa,
              1e-4 * a.regions[0].peakMedianPa);
}

// The demo case's scan (`phantom` with its defaults: sagittal 1.7 x 1.7 x 2.2 mm, SNR 15), where
// the tissue's noise beside the wall once drew the no-slip wall outwards (-66 % on the ascending
// leg): within 15 % too.
TEST(WallShear, OnTheDemoPhantomsScanAgainstItsAnalyticWallShear) {
  test::TempDir dir("wall-shear-demo");
  const ArchWallShear a = archWallShear(dir, "");
  EXPECT_LT(std::abs(a.error), 0.15);
}

TEST(WallShear, ProcessWritesItsSeriesAndTheCycleOnTheWallForParaView) {
  test::TempDir dir("wall-shear-files");
  std::string log;
  ASSERT_EQ(test::runCli("phantom --out " + (dir / "case").string() +
                             " --size 48x40x40 --spacing 2.5x2.5x2.5 --frames 6 --quiet",
                         &log),
            0)
      << log;
  ASSERT_EQ(test::runCli("process " + (dir / "case").string() + " --out " + (dir / "out").string() +
                             " --quiet",
                         &log),
            0)
      << log;
  const auto entries = io::readPvd(dir / "out" / "wall_shear_stress.pvd");
  ASSERT_EQ(entries.size(), 6u);
  const auto frame = io::readVtp(dir / "out" / entries[2].relativeFile);
  const io::MeshScalars* vector = nullptr;
  const io::MeshScalars* length = nullptr;
  for (const auto& s : frame.pointScalars) {
    if (s.name == "wall_shear_stress_pa") vector = &s;
    if (s.name == "wall_shear_stress_magnitude_pa") length = &s;
  }
  ASSERT_TRUE(vector && length);
  ASSERT_EQ(vector->components, 3);
  ASSERT_EQ(vector->values.size(), 3 * frame.mesh.pointsLps.size());
  std::size_t finite = 0;
  for (std::size_t v = 0; v < frame.mesh.pointsLps.size(); ++v) {
    const Eigen::Vector3f w(vector->values[3 * v], vector->values[3 * v + 1],
                            vector->values[3 * v + 2]);
    if (!w.allFinite()) continue;
    ++finite;
    EXPECT_NEAR(length->values[v], w.norm(), 1e-5f);
    // In the wall: across the wall's normal.
    EXPECT_LT(std::abs(w.dot(frame.mesh.normals[v])), 1e-4f + 1e-3f * w.norm());
  }
  EXPECT_GT(finite, frame.mesh.pointsLps.size() / 2);
  const auto surface = io::readVtp(dir / "out" / "vessel_surface.vtp");
  std::vector<std::string> names;
  for (const auto& s : surface.pointScalars) names.push_back(s.name);
  EXPECT_NE(std::find(names.begin(), names.end(), "time_averaged_wall_shear_stress_pa"),
            names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "oscillatory_shear_index"), names.end());
  const auto metrics = nlohmann::json::parse(std::ifstream(dir / "out" / "metrics.json"));
  const auto& whole = metrics.at("wall_shear_stress").at("regions").at(0);
  EXPECT_EQ(whole.at("name"), kWholeWall);
  EXPECT_EQ(whole.at("median_pa_per_frame").size(), 6u);
  EXPECT_GT(whole.at("peak_median_pa").get<double>(), 0.1);
  EXPECT_EQ(metrics.at("units").at("wall_shear_stress"), "Pa");

  // `render --lic-colour wss` colours the wall by the frame's wall shear: on one colour scale,
  // the systolic frame's wall is redder than the diastolic one's.
  const std::size_t systole = whole.at("peak_frame").get<std::size_t>();
  const std::size_t diastole = (systole + 3) % 6;
  const std::string render = "render " + (dir / "out").string() +
                             " --style lic --no-vortices --view left --size 200x150 "
                             "--lic-colour wss --colour-range 0,1.5 --frame ";
  const auto redPixels = [&](std::size_t shown) {
    std::string said;
    const fs::path png = dir / ("wss_" + std::to_string(shown) + ".png");
    EXPECT_EQ(test::runCli(render + std::to_string(shown) + " --out " + png.string(), &said), 0)
        << said;
    EXPECT_NE(said.find("colours: wss from 0 (blue) to 1.5 (red) Pa"), std::string::npos) << said;
    const auto image = io::readPng(png);
    std::size_t red = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
      red += int(image.rgba[i]) > int(image.rgba[i + 2]) + 40;
    return red;
  };
  EXPECT_GT(redPixels(systole), 2 * redPixels(diastole) + 20);
  // A case processed before the wall shear was measured: said so.
  fs::remove(dir / "out" / "wall_shear_stress.pvd");
  EXPECT_EQ(test::runCli(render + "0 --out " + (dir / "none.png").string(), &log), 1);
  EXPECT_NE(log.find("no wall shear stress"), std::string::npos) << log;
}
