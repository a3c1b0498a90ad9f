// flowlens-cli end to end: outputs, exit codes, atomic results, untouched inputs.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "TestSupport.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/VtiFile.h"

using namespace flowlens;
namespace fs = std::filesystem;

namespace {

const std::string kCli = FLOWLENS_CLI;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

int cli(const std::string& arguments, std::string* output = nullptr) {
  return test::runCommand(kCli + " " + arguments, output);
}

}  // namespace

TEST(Cli, PhantomInfoImportProduceAConsistentStudy) {
  test::TempDir dir("cli");
  std::string log;
  ASSERT_EQ(cli("phantom --out " + (dir / "case").string() +
                    " --style philips --size 32x28x6 --spacing 4x4x5 --frames 3 --tilt-deg 5,10,15 "
                    "--venc 120 --peak-velocity 100 --snr 20 --eddy-order 1",
                &log), 0) << log;
  for (const char* p : {"dicom", "truth/truth.pvd", "truth/static.vti", "phantom.json"}) {
    EXPECT_TRUE(fs::exists(dir / "case" / p)) << p;
  }
  const auto phantom = nlohmann::json::parse(readAll(dir / "case" / "phantom.json"));
  EXPECT_EQ(phantom["dicom_files"], 4 * 3 * 6);

  ASSERT_EQ(cli("info --json " + (dir / "case" / "dicom").string(), &log), 0) << log;
  const auto info = nlohmann::json::parse(log.substr(log.find('{')));
  EXPECT_EQ(info["series"].size(), 4u);
  EXPECT_EQ(info["flow_study"]["geometry"]["size_ijk"], nlohmann::json({32, 28, 6}));
  EXPECT_EQ(info["flow_study"]["encoding"][0]["venc_cm_per_s"], 120.0);
  EXPECT_EQ(info["flow_study"]["vendor_style"], "philips");

  const std::string before = readAll(dir / "case" / "dicom" / "S11_F001_Z002.dcm");
  const auto mtime = fs::last_write_time(dir / "case" / "dicom" / "S11_F001_Z002.dcm");
  ASSERT_EQ(cli("import " + (dir / "case" / "dicom").string() + " --out " + (dir / "imported").string(),
                &log), 0) << log;
  EXPECT_NE(log.find("decoding pixels: 100%"), std::string::npos) << "no progress line:\n" << log;
  // Input files are never modified.
  EXPECT_EQ(readAll(dir / "case" / "dicom" / "S11_F001_Z002.dcm"), before);
  EXPECT_EQ(fs::last_write_time(dir / "case" / "dicom" / "S11_F001_Z002.dcm"), mtime);

  const auto entries = io::readPvd(dir / "imported" / "study.pvd");
  ASSERT_EQ(entries.size(), 3u);
  const auto frame = io::readVti(dir / "imported" / entries[1].relativeFile);
  const auto truth = io::readVti(dir / "case" / "truth" / "frames" / "frame_001.vti");
  EXPECT_LT((frame.geometry.originLps - truth.geometry.originLps).norm(), 1e-4);
  EXPECT_LT((frame.geometry.direction - truth.geometry.direction).norm(), 1e-4);
  EXPECT_EQ(frame.array("velocity").size(), 3u);
  EXPECT_EQ(frame.array("magnitude").size(), 1u);
  const auto study = nlohmann::json::parse(readAll(dir / "imported" / "study.json"));
  EXPECT_EQ(study["units"]["velocity"], "cm/s along patient L, P, S");
  EXPECT_EQ(study["patient"]["name"], "PHANTOM^FLOWLENS");
  EXPECT_EQ(study["provenance"]["file_count"], 72);
}

TEST(Cli, ExitCodesAndMessages) {
  test::TempDir dir("cli-errors");
  std::string log;
  EXPECT_EQ(cli("frobnicate", &log), 2);
  EXPECT_NE(log.find("unknown command"), std::string::npos);
  EXPECT_EQ(cli("phantom --out x --snr abc", &log), 2);
  EXPECT_NE(log.find("--snr expects a number"), std::string::npos) << log;
  EXPECT_EQ(cli("import " + (dir / "nowhere").string() + " --out " + (dir / "o").string(), &log), 1);
  EXPECT_NE(log.find("input not found"), std::string::npos) << log;
}

TEST(Cli, FailedImportLeavesNoOutputBehind) {
  test::TempDir dir("cli-atomic");
  test::SmallStudySpec spec;
  test::writeSmallStudy(spec, dir / "dicom");
  fs::remove(dir / "dicom" / "S10_F000_Z000.dcm");
  std::string log;
  EXPECT_EQ(cli("import " + (dir / "dicom").string() + " --out " + (dir / "out").string(), &log), 1);
  EXPECT_NE(log.find("missing frame in series 10"), std::string::npos) << log;
  EXPECT_EQ(cli("info " + (dir / "dicom").string(), &log), 1);
  EXPECT_NE(log.find("No 4D flow study could be assembled"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "out"));
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find("partial"), std::string::npos) << e.path();
  }
}
