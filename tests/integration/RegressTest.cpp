// flowlens-cli regress end to end (issue 16): a baseline made from a phantom case passes
// unchanged, and fails, naming what changed with both values, when a parameter changes or when
// one voxel of one velocity image inside the vessel is changed with pydicom, or when its render
// differs by the documented image metric; the JUnit report is read by Python's XML parser;
// --update-baseline accepts the change.

#include <gtest/gtest.h>

#include <fstream>

#include "TestSupport.h"
#include "flowlens/io/PngFile.h"
#include "flowlens/io/VtiFile.h"

namespace fs = std::filesystem;
using namespace flowlens;

namespace {

int regress(const std::string& arguments, std::string* output) {
  return test::runCli("regress " + arguments + " --quiet", output);
}

// A voxel well inside the baseline's vessel mask (all 26 neighbours in it too): i, j, k.
std::array<int, 3> voxelInsideTheVessel(const fs::path& segmentation) {
  const auto vti = io::readVti(segmentation);
  const auto& mask = vti.array("vessel_mask")[0];
  const auto& g = vti.geometry;
  for (int k = g.size[2] / 2; k < g.size[2] - 1; ++k)
    for (int j = 1; j < g.size[1] - 1; ++j)
      for (int i = 1; i < g.size[0] - 1; ++i) {
        bool inside = true;
        for (int d = 0; d < 27 && inside; ++d)
          inside = mask[g.linearIndex(i + d % 3 - 1, j + d / 3 % 3 - 1, k + d / 9 - 1)] > 0.5f;
        if (inside) return {i, j, k};
      }
  ADD_FAILURE() << "no voxel inside the vessel";
  return {0, 0, 0};
}

}  // namespace

TEST(Regress, PassesUnchangedAndNamesAChangedParameterOrVoxel) {
  test::TempDir dir("regress");
  ASSERT_EQ(test::runCli("phantom --out " + (dir / "case").string() +
                         " --size 96x72x13 --spacing 3.4x3.4x4.4 --frames 10 --quiet"),
            0);
  const std::string input = (dir / "case" / "dicom").string();
  const fs::path baseline = dir / "baseline";
  std::string output;
  // No baseline yet: refused, with how to make one.
  EXPECT_EQ(regress(input + " --baseline " + baseline.string(), &output), 1);
  EXPECT_NE(output.find("holds no baseline"), std::string::npos) << output;
  // A folder FlowLens wrote that is not a baseline (here the phantom's) is never replaced.
  EXPECT_EQ(
      regress(input + " --baseline " + (dir / "case").string() + " --update-baseline", &output), 1);
  EXPECT_NE(output.find("is not a regression baseline"), std::string::npos) << output;
  EXPECT_TRUE(fs::exists(dir / "case" / "phantom.json"));
  ASSERT_EQ(regress(input + " --baseline " + baseline.string() + " --update-baseline", &output), 0)
      << output;
  EXPECT_NE(test::readFile(baseline / "baseline.json").find("S12_F000_Z000.dcm"),
            std::string::npos);

  // Unchanged: every check holds; a valid JUnit report with no failure.
  // --junit inside the input would make the baseline stale on the next run: refused.
  EXPECT_EQ(
      regress(input + " --baseline " + baseline.string() + " --junit " + input + "/r.xml", &output),
      1);
  EXPECT_NE(output.find("lies inside the input"), std::string::npos) << output;
  const fs::path junit = dir / "report.xml";
  EXPECT_EQ(
      regress(input + " --baseline " + baseline.string() + " --junit " + junit.string(), &output),
      0)
      << output;
  // One check per case metric (pipeline/CaseMetrics.cpp) and the others of docs/regression.md.
  EXPECT_NE(output.find("22 of 22 checks passed"), std::string::npos) << output;
  ASSERT_TRUE(fs::exists(baseline / "render.png"));
  const std::string checkJunit = "/usr/bin/python3 " FLOWLENS_TEST_SCRIPTS "/check_junit.py ";
  EXPECT_EQ(test::runCommand(checkJunit + junit.string() + " 0 2>&1", &output), 0) << output;

  // The baseline's render with a black band across a tenth of it: the image check fails with
  // the documented metric's figures, and only it.
  {
    auto png = io::readPng(baseline / "render.png");
    for (int y = png.height / 2; y < png.height / 2 + png.height / 10; ++y)
      for (int x = 0; x < png.width; ++x)
        for (int c = 0; c < 3; ++c) png.rgba[4 * (std::size_t(y) * png.width + x) + c] = 0;
    const auto original = test::readFile(baseline / "render.png");
    io::writePng(baseline / "render.png", png);
    EXPECT_EQ(regress(input + " --baseline " + baseline.string(), &output), 1);
    EXPECT_NE(output.find("FAIL image render: "), std::string::npos) << output;
    EXPECT_NE(output.find("21 of 22 checks passed"), std::string::npos) << output;
    std::ofstream(baseline / "render.png", std::ios::binary) << original;
  }

  // A parameter changed: the parameter and the metrics it moves are named with both values.
  std::ofstream(dir / "changed.json") << R"({"vortices": {"extent_fraction": 0.2}})";
  EXPECT_EQ(regress(input + " --baseline " + baseline.string() + " --params " +
                        (dir / "changed.json").string() + " --junit " + junit.string(),
                    &output),
            1);
  EXPECT_NE(output.find("FAIL parameters parameters: vortices.extent_fraction: baseline 0.1, now "
                        "0.2"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("FAIL metric vortex_volume_mean_ml: baseline "), std::string::npos)
      << output;
  std::string failures;
  EXPECT_NE(test::runCommand(checkJunit + junit.string() + " 0 2>&1", &failures), 0);
  EXPECT_NE(failures.find("flowlens.regress.metric vortex_volume_mean_ml | baseline"),
            std::string::npos)
      << failures;

  // One voxel of one velocity image in the vessel, at the baseline's frame of peak energy.
  const auto [i, j, k] = voxelInsideTheVessel(baseline / "case" / "segmentation.vti");
  const std::string description = test::readFile(baseline / "baseline.json");
  const auto at = description.find("\"peak_energy_frame\": ") + 21;
  const int frame = std::stoi(description.substr(at));
  ASSERT_EQ(test::runCommand("/usr/bin/python3 " FLOWLENS_TEST_SCRIPTS "/change_one_voxel.py " +
                                 input + " " + std::to_string(frame) + " " + std::to_string(k) +
                                 " " + std::to_string(j) + " " + std::to_string(i) + " 400 2>&1",
                             &output),
            0)
      << output;
  EXPECT_EQ(regress(input + " --baseline " + baseline.string(), &output), 1);
  EXPECT_NE(output.find("FAIL input input files: the baseline is stale: it was made from other "
                        "input files (1 changed"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("FAIL field velocity largest difference: largest |v_now - v_baseline| "),
            std::string::npos)
      << output;
  // Meant: the baseline is made again (keeping the team's tolerances), and then holds.
  std::ofstream(baseline / "tolerances.json") << R"({"per_metric": {"peak_velocity_cm_per_s":
      {"absolute": 0.5}}})";
  ASSERT_EQ(regress(input + " --baseline " + baseline.string() + " --update-baseline", &output), 0);
  EXPECT_TRUE(fs::exists(baseline / "tolerances.json"));
  EXPECT_EQ(regress(input + " --baseline " + baseline.string(), &output), 0) << output;
  // A tolerance file with a key it does not know is refused, naming the key.
  std::ofstream(dir / "bad.json") << R"({"metrics": {"absolut": 1}})";
  EXPECT_EQ(regress(input + " --baseline " + baseline.string() + " --tolerances " +
                        (dir / "bad.json").string(),
                    &output),
            1);
  EXPECT_NE(output.find("unknown key metrics.absolut"), std::string::npos) << output;
}
