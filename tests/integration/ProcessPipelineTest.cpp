// flowlens-cli process end to end on the aortic arch phantom: every result file, its agreement
// with the ground truth, reproducibility from parameters.json, and the stage cache.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "TestSupport.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/io/VtpFile.h"
#include "flowlens/phantom/Phantoms.h"

using namespace flowlens;
namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& p) { return test::readFile(p); }

nlohmann::json readJson(const fs::path& p) { return nlohmann::json::parse(readAll(p)); }

int cli(const std::string& arguments, std::string* output = nullptr) {
  return test::runCli(arguments, output);
}

// The ascending leg of the arch phantom: the CLI centres it at (4, -12, 20) LPS; the leg runs
// along S at P = centre - 35 mm (docs/phantoms.md), tube radius 11 mm.
const char* kAscendingPlane = "4,-47,20,0,0,1,14";

// The arch phantom case both suites process: 64 x 80 x 16 voxels of 2 mm, 12 frames, VENC 150,
// peak 120 cm/s, SNR 15, order-1 eddy currents (`extra`: more phantom options).
constexpr double kArchPeakCmS = 120.0;
constexpr std::size_t kArchFrames = 12;
constexpr double kArchRrMs = 1000.0;  // the phantom's default RR interval

void writeArchCase(const fs::path& dir, const std::string& extra = "") {
  std::string log;
  ASSERT_EQ(cli("phantom --out " + dir.string() + " --size 64x80x16 --spacing 2x2x2 --frames " +
                    std::to_string(kArchFrames) + " --venc 150 --peak-velocity " +
                    std::to_string(kArchPeakCmS) + " --snr 15 --eddy-order 1 --quiet" + extra,
                &log),
            0)
      << log;
}

// The stroke volume (ml) through a cross-section of that arch from its analytic flow (not our
// plane integration): Poiseuille, Q(t) = v_axial w(t) pi R^2 / 2 (the swirl carries no net
// flux), summed over the equal frames of the RR interval as the plane flow is.
double analyticArchStrokeVolumeMl() {
  const auto flow = phantom::makePhantom("aorta", kArchPeakCmS);
  const auto& p = dynamic_cast<const phantom::AorticArchPhantom&>(*flow).params();
  double stroke = 0.0;
  for (std::size_t f = 0; f < kArchFrames; ++f) {
    const double phase = static_cast<double>(f) / static_cast<double>(kArchFrames);
    const double flowRateMlS = 0.5 * p.peakAxialCmS * phantom::systolicWaveform(phase) *
                               std::numbers::pi * p.tubeRadiusMm * p.tubeRadiusMm * 0.01;
    stroke += flowRateMlS * kArchRrMs / static_cast<double>(kArchFrames) / 1000.0;
  }
  return stroke;
}

// One phantom case shared by the tests (sagittal 64 x 80 x 16 at 2 mm, 12 frames, SNR 15).
class ProcessPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("pipeline");
    writeArchCase(*dir_ / "case");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path casePath() { return *dir_ / "case" / "dicom"; }
  static test::TempDir* dir_;
};
test::TempDir* ProcessPipeline::dir_ = nullptr;

}  // namespace

TEST_F(ProcessPipeline, FullRunWritesEveryResultAndItAgreesWithTheTruth) {
  const fs::path out = *dir_ / "full";
  std::string log;
  ASSERT_EQ(cli("process " + casePath().string() + " --out " + out.string() + " --plane " +
                    kAscendingPlane + " --core-lines --filter pod --no-cache --quiet",
                &log),
            0)
      << log;
  EXPECT_EQ(log.find("vessel mask covers"), std::string::npos) << log;  // the arch is a vessel
  for (const char* f :
       {"parameters.json", "metrics.json", "study.pvd", "correction.json", "static_mask.vti",
        "segmentation.vti", "segmentation.json", "vessel_surface.vtp", "analysis.pvd",
        "vortices_lambda2.pvd", "vortices_residual_vorticity.pvd", "pod_spectrum.csv", "curves.csv",
        "vortex_regions.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto metrics = readJson(out / "metrics.json");

  // The vessel mask against the true lumen: the issue's Dice goal, and the volume. PCMRA
  // misses part of the slow flow at the wall (Poiseuille speed goes to 0 there), so the volume
  // comes out low: up to 15 % at this 2 mm resolution.
  const auto truthStatic = io::readVti(*dir_ / "case" / "truth" / "static.vti");
  const auto& lumen = truthStatic.array("lumen_mask")[0];
  const auto segmentation = io::readVti(out / "segmentation.vti");
  const auto& vessel = segmentation.array("vessel_mask")[0];
  const double voxelMl = 8.0 / 1000.0;
  std::size_t lumenVoxels = 0, both = 0, vesselVoxels = 0;
  for (std::size_t n = 0; n < lumen.size(); ++n) {
    lumenVoxels += lumen[n] != 0.0f;
    vesselVoxels += vessel[n] != 0.0f;
    both += lumen[n] != 0.0f && vessel[n] != 0.0f;
  }
  const double dice =
      2.0 * static_cast<double>(both) / static_cast<double>(lumenVoxels + vesselVoxels);
  std::cout << "Dice " << dice << ", vessel " << metrics["vessel"]["vessel_volume_ml"]
            << " ml, true lumen " << static_cast<double>(lumenVoxels) * voxelMl << " ml\n";
  EXPECT_GE(dice, 0.90);
  const double trueVolume = static_cast<double>(lumenVoxels) * voxelMl;
  EXPECT_NEAR(metrics["vessel"]["vessel_volume_ml"].get<double>(), trueVolume, 0.15 * trueVolume);

  // Kinetic energy summed over the cycle, and stroke volume through the ascending plane,
  // against the phantom's: its energy from the true velocity in the true lumen, its stroke volume
  // from the analytic flow rate.
  // Noise adds 3 sigma_v^2 = 61 cm^2/s^2 per voxel to |v|^2 (about 3 % of the cycle's energy at
  // these speeds) and the segmentation's volume error adds up to 10 %: tolerance 12 %.
  const auto entries = io::readPvd(*dir_ / "case" / "truth" / "truth.pvd");
  double trueEnergy = 0.0;
  for (std::size_t f = 0; f < entries.size(); ++f) {
    const auto vti = io::readVti(*dir_ / "case" / "truth" / entries[f].relativeFile);
    const auto& v = vti.array("velocity_true");
    for (std::size_t n = 0; n < lumen.size(); ++n) {
      if (lumen[n] == 0.0f) continue;
      trueEnergy +=
          0.5 * 1.06 * (v[0][n] * v[0][n] + v[1][n] * v[1][n] + v[2][n] * v[2][n]) * voxelMl * 1e-4;
    }
  }
  double energy = 0.0;
  for (double e : metrics["flow"]["kinetic_energy_mJ_per_frame"]) energy += e;
  EXPECT_NEAR(energy, trueEnergy, 0.12 * trueEnergy);
  const double trueStroke = analyticArchStrokeVolumeMl();
  const double strokeVolume = metrics["flow"]["planes"][0]["stroke_volume_ml"].get<double>();
  EXPECT_GT(trueStroke, 10.0);  // the plane does cut the ascending leg
  EXPECT_NEAR(strokeVolume, trueStroke, 0.05 * trueStroke);
  std::cout << "[ score    ] stroke volume " << strokeVolume << " ml, analytic " << trueStroke
            << " ml\n";
  const auto segmentationReport = readJson(out / "segmentation.json");
  EXPECT_EQ(segmentationReport["noise_source"], "air");
  // The arch's velocity is one spatial field times the waveform (axial flow and swirl alike), so
  // about its temporal mean it is exactly one POD mode: the noise rule must keep that one. (POD
  // is asked for: the default is no filter.)
  EXPECT_EQ(metrics["filter"]["pod"]["modes_kept"].get<int>(), 1) << metrics["filter"];

  // curves.csv: one row per frame, and its vortex volume is the sum of vortex_regions.csv.
  const auto curves = test::readCsvRows(out / "curves.csv");
  ASSERT_EQ(curves.size(), 13u);
  const auto& header = curves[0];
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  ASSERT_LT(column("lambda2_vortex_volume_ml"), header.size());
  ASSERT_LT(column("plane1_flow_rate_ml_per_s"), header.size());
  std::vector<double> regionVolume(12, 0.0);
  const auto regionRows = test::readCsvRows(out / "vortex_regions.csv");
  const auto& regionHeader = regionRows[0];
  const auto regionColumn = [&](const std::string& name) {
    const auto at = std::find(regionHeader.begin(), regionHeader.end(), name);
    EXPECT_NE(at, regionHeader.end()) << name;
    return static_cast<std::size_t>(at - regionHeader.begin());
  };
  for (std::size_t r = 1; r < regionRows.size(); ++r) {
    const auto& row = regionRows[r];
    if (row[0] != "lambda2") continue;
    regionVolume[std::stoul(row[regionColumn("frame")])] +=
        std::stod(row[regionColumn("volume_ml")]);
    // Every region kept is past the level, by the rule metrics.json names.
    EXPECT_EQ(row[regionColumn("level_rule")], metrics["vortices"]["lambda2"]["level_rule"]);
    EXPECT_GE(std::stod(row[regionColumn("extreme_over_noise_level")]), 1.0);
  }
  double largestVortex = 0.0;
  std::size_t largestFrame = 0;
  for (std::size_t f = 0; f < 12; ++f) {
    const double v = std::stod(curves[f + 1][column("lambda2_vortex_volume_ml")]);
    EXPECT_NEAR(v, regionVolume[f], 1e-9 + 1e-9 * v);
    if (v > largestVortex) largestVortex = v, largestFrame = f;
  }
  // The helical swirl is a vortex in systole: found, and within the vessel.
  ASSERT_GT(largestVortex, 0.5);
  const auto level = metrics["vortices"]["lambda2"]["level"].get<double>();
  EXPECT_LT(level, 0.0);
  char name[64];
  std::snprintf(name, sizeof name, "vortices/lambda2_frame_%03zu.vtp", largestFrame);
  const auto surface = io::readVtp(out / name);
  ASSERT_FALSE(surface.mesh.triangles.empty());
  const auto& g = segmentation.geometry;
  std::size_t outside = 0;
  for (const auto& p : surface.mesh.pointsLps) {
    // A surface point lies between a vortex voxel (in the vessel) and its neighbour.
    const Eigen::Vector3d ijk = g.ijkFromLps(p.cast<double>());
    bool near = false;
    for (int dk = -1; dk <= 1 && !near; ++dk)
      for (int dj = -1; dj <= 1 && !near; ++dj)
        for (int di = -1; di <= 1 && !near; ++di) {
          const long i = std::lround(ijk[0]) + di, j = std::lround(ijk[1]) + dj,
                     k = std::lround(ijk[2]) + dk;
          near = i >= 0 && j >= 0 && k >= 0 && i < g.size[0] && j < g.size[1] && k < g.size[2] &&
                 vessel[g.linearIndex(int(i), int(j), int(k))] != 0.0f;
        }
    outside += !near;
  }
  EXPECT_EQ(outside, 0u);

  // The analysis frame of that systole: the vortex mask lies where lambda2 passes the level; Q
  // and |vorticity| are written, in the vessel only, and pass the sanity bound
  // Q = (|W|^2 - |S|^2) / 2 <= |w|^2 / 4 (their values are checked in tests/unit/analysis).
  std::snprintf(name, sizeof name, "analysis/frame_%03zu.vti", largestFrame);
  const auto frame = io::readVti(out / name);
  const auto& lambda2 = frame.array("lambda2")[0];
  const auto& mask = frame.array("lambda2_vortex")[0];
  const auto& q = frame.array("q")[0];
  const auto& omega = frame.array("vorticity_magnitude")[0];
  std::size_t inVortex = 0;
  for (std::size_t v = 0; v < lambda2.size(); ++v) {
    if (mask[v] > 0.5f) {
      ++inVortex;
      EXPECT_LT(lambda2[v], level) << v;
    }
    EXPECT_GE(omega[v], 0.0f) << v;
    EXPECT_LE(q[v], 0.25 * omega[v] * omega[v] * (1.0 + 1e-5) + 1e-6) << v;
    if (vessel[v] == 0.0f) {
      EXPECT_EQ(omega[v], 0.0f) << v;
    }
  }
  EXPECT_GT(inVortex, 0u);
  // Every surface point carries the track of its region.
  ASSERT_EQ(surface.pointScalars.size(), 1u);
  for (float t : surface.pointScalars[0].values) EXPECT_GE(t, 1.0f);

  // Vortex core lines: the helical swirl turns about the phantom's centreline. The flow does not
  // change along the tube, so on the axis J v -> 0 and "v parallel to J v" is ill-conditioned
  // there: noise places the points. They must still cluster on the centreline: median within
  // one voxel (2 mm), 90 % within two.
  auto aorta = phantom::makePhantom("aorta", 120.0);
  aorta->setCentre(Eigen::Vector3d(4, -12, 20));
  const auto& arch = dynamic_cast<const phantom::AorticArchPhantom&>(*aorta);
  const auto coreEntries = io::readPvd(out / "vortices_core_lines.pvd");
  ASSERT_EQ(coreEntries.size(), 12u);
  std::vector<double> coreDistances;
  for (const auto& e : coreEntries) {
    for (const auto& p : io::readPolylinesVtp(out / e.relativeFile).pointsLps)
      coreDistances.push_back(arch.closestCentrelinePoint(p.cast<double>()).distanceMm);
  }
  ASSERT_GT(coreDistances.size(), 50u);
  std::sort(coreDistances.begin(), coreDistances.end());
  const double median = coreDistances[coreDistances.size() / 2];
  const double p90 = coreDistances[coreDistances.size() * 9 / 10];
  std::cout << coreDistances.size() << " core line points; distance to the centreline: median "
            << median << " mm, 90th percentile " << p90 << " mm\n";
  EXPECT_LT(median, 2.0);
  EXPECT_LT(p90, 4.0);

  // parameters.json reproduces the run: the same vortices and flow from --params alone.
  const fs::path again = *dir_ / "again";
  ASSERT_EQ(cli("process " + casePath().string() + " --out " + again.string() + " --params " +
                    (out / "parameters.json").string() + " --no-cache --quiet",
                &log),
            0)
      << log;
  const auto metricsAgain = readJson(again / "metrics.json");
  EXPECT_EQ(metricsAgain["vortices"], metrics["vortices"]);
  EXPECT_EQ(metricsAgain["flow"], metrics["flow"]);
  EXPECT_EQ(readAll(again / "parameters.json"), readAll(out / "parameters.json"));
}

// The divergence-free filter through `process`: its analysis frames' velocity (velocity_filtered)
// is closer to the phantom's true velocity in the true lumen than that of a run without a filter.
TEST_F(ProcessPipeline, TheDivergenceFreeFilterBringsTheVelocityCloserToTheTruth) {
  const auto truthStatic = io::readVti(*dir_ / "case" / "truth" / "static.vti");
  const auto& lumen = truthStatic.array("lumen_mask")[0];
  const auto truth = io::readPvd(*dir_ / "case" / "truth" / "truth.pvd");
  auto errorOf = [&](const std::string& filter) {
    const fs::path out = *dir_ / ("filter_" + filter);
    std::string log;
    EXPECT_EQ(cli("process " + casePath().string() + " --out " + out.string() + " --filter " +
                      filter + " --no-cache --quiet",
                  &log),
              0)
        << log;
    EXPECT_EQ(readJson(out / "metrics.json")["filter"]["method"], filter);
    const auto frames = io::readPvd(out / "analysis.pvd");
    EXPECT_EQ(frames.size(), truth.size());
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t f = 0; f < frames.size() && f < truth.size(); ++f) {
      const auto measured = io::readVti(out / frames[f].relativeFile).array("velocity_filtered");
      const auto trueV =
          io::readVti(*dir_ / "case" / "truth" / truth[f].relativeFile).array("velocity_true");
      for (std::size_t v = 0; v < lumen.size(); ++v) {
        if (lumen[v] == 0.0f) continue;
        for (int c = 0; c < 3; ++c) sum += std::pow(double(measured[c][v]) - trueV[c][v], 2);
        ++n;
      }
    }
    return std::sqrt(sum / double(std::max<std::size_t>(n, 1)));
  };
  const double none = errorOf("none"), projected = errorOf("divergence-free");
  std::cout << "velocity error in the true lumen: no filter " << none << " cm/s, divergence-free "
            << projected << " cm/s\n";
  EXPECT_LT(projected, 0.97 * none);  // measured 2026-12-25: 7.80 -> 7.47 cm/s
}

TEST_F(ProcessPipeline, TheCacheSkipsUnchangedEarlyStagesAndRedoesChangedOnes) {
  const fs::path cache = *dir_ / "cache";
  const std::string base = "process " + casePath().string() + " --cache " + cache.string() +
                           " --no-residual-vorticity --quiet --out ";
  std::string first, log;
  ASSERT_EQ(cli(base + (*dir_ / "c1").string(), &first), 0) << first;
  EXPECT_NE(first.find("correction: computed"), std::string::npos) << first;
  // A late parameter: both early stages come from the cache, with identical files.
  ASSERT_EQ(cli(base + (*dir_ / "c2").string() + " --extent-fraction 0.15", &log), 0) << log;
  EXPECT_NE(log.find("correction: from cache"), std::string::npos) << log;
  EXPECT_NE(log.find("segmentation: from cache"), std::string::npos) << log;
  for (const char* f : {"correction.json", "frames/frame_003.vti", "segmentation.vti"})
    EXPECT_EQ(readAll(*dir_ / "c1" / f), readAll(*dir_ / "c2" / f)) << f;
  const auto m1 = readJson(*dir_ / "c1" / "metrics.json");
  const auto m2 = readJson(*dir_ / "c2" / "metrics.json");
  EXPECT_NE(m1["vortices"]["lambda2"]["vortex_volume_ml_per_frame"],
            m2["vortices"]["lambda2"]["vortex_volume_ml_per_frame"]);
  EXPECT_EQ(m1["vessel"], m2["vessel"]);
  // A segmentation parameter: correction cached, segmentation redone.
  ASSERT_EQ(cli(base + (*dir_ / "c3").string() + " --threshold otsu", &log), 0) << log;
  EXPECT_NE(log.find("correction: from cache"), std::string::npos) << log;
  EXPECT_NE(log.find("segmentation: computed"), std::string::npos) << log;
  // A correction parameter redoes everything.
  ASSERT_EQ(cli(base + (*dir_ / "c4").string() + " --eddy-order 2", &log), 0) << log;
  EXPECT_NE(log.find("correction: computed"), std::string::npos) << log;
  EXPECT_NE(log.find("segmentation: computed"), std::string::npos) << log;
  // So does a changed input file (touched: its modification time is part of the key).
  fs::path anyFile;
  for (const auto& e : fs::recursive_directory_iterator(casePath()))
    if (e.is_regular_file()) anyFile = e.path();
  const fs::path copy = *dir_ / "case-copy";
  fs::copy(casePath(), copy, fs::copy_options::recursive);
  ASSERT_EQ(cli("process " + copy.string() + " --cache " + cache.string() +
                    " --no-residual-vorticity --quiet --out " + (*dir_ / "c5").string(),
                &log),
            0);
  EXPECT_NE(log.find("correction: computed"), std::string::npos) << log;
  ASSERT_EQ(cli("process " + copy.string() + " --cache " + cache.string() +
                    " --no-residual-vorticity --quiet --out " + (*dir_ / "c6").string(),
                &log),
            0);
  EXPECT_NE(log.find("correction: from cache"), std::string::npos) << log;
  const fs::path touched = copy / fs::relative(anyFile, casePath());
  fs::last_write_time(touched, fs::last_write_time(touched) + std::chrono::seconds(3));
  ASSERT_EQ(cli("process " + copy.string() + " --cache " + cache.string() +
                    " --no-residual-vorticity --quiet --out " + (*dir_ / "c7").string(),
                &log),
            0);
  EXPECT_NE(log.find("correction: computed"), std::string::npos) << log;
}

TEST_F(ProcessPipeline, BadParametersFailCleanlyAndTheLastStageOptionStopsEarly) {
  std::string log;
  std::ofstream(*dir_ / "bad.json") << R"({"vortices": {"lambda2_level_1_per_s2": 20}})";
  EXPECT_EQ(cli("process " + casePath().string() + " --out " + (*dir_ / "bad").string() +
                    " --params " + (*dir_ / "bad.json").string() + " --no-cache --quiet",
                &log),
            1);
  EXPECT_NE(log.find("vortices.lambda2_level_1_per_s2"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(*dir_ / "bad"));
  EXPECT_EQ(cli("process " + casePath().string() + " --out x --filter magic --no-cache", &log), 2);
  EXPECT_NE(log.find("filter.method"), std::string::npos) << log;

  ASSERT_EQ(cli("process " + casePath().string() + " --out " + (*dir_ / "early").string() +
                    " --last-stage correction --no-cache --quiet",
                &log),
            0)
      << log;
  EXPECT_TRUE(fs::exists(*dir_ / "early" / "study.pvd"));
  EXPECT_FALSE(fs::exists(*dir_ / "early" / "segmentation.vti"));
  const auto metrics = readJson(*dir_ / "early" / "metrics.json");
  EXPECT_FALSE(metrics.contains("vortices"));
  EXPECT_EQ(readJson(*dir_ / "early" / "parameters.json")["last_stage"], "correction");
}

// A field of view filled with tissue (no air): the noise is measured from the tissue's magnitude
// over time, the noise-referenced PCMRA threshold still applies (it used to fall back to Otsu,
// which cut the slow wall ring: 45.8 ml against the truth's 52 here), and the stroke volume
// through the plane stays within 5 % of the truth.
TEST(ProcessPipelineWithoutAir, SegmentationAndStrokeVolumeNeedNoAir) {
  test::TempDir dir("no_air");
  std::string log;
  writeArchCase(dir / "case", " --no-air");
  const auto lumen = io::readVti(dir / "case" / "truth" / "static.vti").array("tissue_class")[0];
  ASSERT_EQ(std::count(lumen.begin(), lumen.end(), 0.0f), 0) << "the phantom still has air";
  const fs::path out = dir / "out";
  ASSERT_EQ(cli("process " + (dir / "case" / "dicom").string() + " --out " + out.string() +
                    " --plane " + kAscendingPlane + " --no-cache --quiet",
                &log),
            0)
      << log;
  const auto segmentationReport = readJson(out / "segmentation.json");
  EXPECT_EQ(segmentationReport["noise_source"], "tissue temporal spread");
  EXPECT_EQ(segmentationReport["threshold_used"], "as asked");
  // sigma of the complex images: blood 1000 scanner units at SNR 15.
  EXPECT_NEAR(segmentationReport["noise_sigma_magnitude_units"].get<double>(), 1000.0 / 15.0,
              0.08 * 1000.0 / 15.0);
  const double trueStroke = analyticArchStrokeVolumeMl();
  const double strokeVolume =
      readJson(out / "metrics.json")["flow"]["planes"][0]["stroke_volume_ml"].get<double>();
  EXPECT_NEAR(strokeVolume, trueStroke, 0.05 * trueStroke);
}

// A study with flow in every voxel and no background (the independent pydicom writer's
// convention study: an analytic field everywhere, no air, no static tissue): the threshold
// keeps the whole volume, which no vessel fills, and process says so instead of reporting a
// 100 % "vessel" with no wall as if it were one; render refuses the empty scene.
TEST(ProcessPipelineWithoutBackground, AMaskOfTheWholeVolumeIsWarnedAbout) {
  test::TempDir dir("no_background");
  std::string log;
  ASSERT_EQ(test::runCommand("/usr/bin/python3 " + std::string(FLOWLENS_TEST_SCRIPTS) +
                                 "/vendor_studies/make_vendor_study.py --style philips-vector "
                                 "--out " +
                                 (dir / "study").string(),
                             &log),
            0)
      << log;
  ASSERT_EQ(
      cli("process " + (dir / "study" / "dicom").string() + " --out " + (dir / "out").string() +
              " --eddy-order -1 --last-stage segmentation --no-cache --quiet",
          &log),
      0)
      << log;
  EXPECT_NE(log.find("warning: segmentation: the vessel mask covers 100 % of the volume"),
            std::string::npos)
      << log;
  const auto report = readJson(dir / "out" / "segmentation.json");
  EXPECT_EQ(report["vessel_voxels"].get<std::size_t>(), std::size_t{24 * 20 * 6}) << report;
  // Such a mask has no wall: render says there is nothing to draw rather than write a blank
  // picture.
  EXPECT_EQ(cli("render " + (dir / "out").string() + " --out " + (dir / "out.png").string(), &log),
            1)
      << log;
  EXPECT_NE(log.find("nothing to draw: 'vessel' has no triangles"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "out.png"));
}
