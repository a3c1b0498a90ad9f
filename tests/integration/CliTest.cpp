// flowlens-cli end to end: outputs, exit codes, atomic results, untouched inputs.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "TestSupport.h"
#include "flowlens/io/PngFile.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/io/VtpFile.h"
#include "flowlens/render/Shapes.h"

using namespace flowlens;
namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& p) { return test::readFile(p); }

int cli(const std::string& arguments, std::string* output = nullptr) {
  return test::runCli(arguments, output);
}

}  // namespace

TEST(Cli, PhantomInfoImportProduceAConsistentStudy) {
  test::TempDir dir("cli");
  std::string log;
  ASSERT_EQ(cli("phantom --out " + (dir / "case").string() +
                    " --style philips --size 32x28x6 --spacing 4x4x5 --frames 3 --tilt-deg 5,10,15 "
                    "--venc 120 --peak-velocity 100 --snr 20 --eddy-order 1",
                &log),
            0)
      << log;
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
  ASSERT_EQ(
      cli("import " + (dir / "case" / "dicom").string() + " --out " + (dir / "imported").string(),
          &log),
      0)
      << log;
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
  EXPECT_NE(log.find("--snr expects a finite number"), std::string::npos) << log;
  EXPECT_EQ(cli("import " + (dir / "nowhere").string() + " --out " + (dir / "o").string(), &log),
            1);
  EXPECT_NE(log.find("input not found"), std::string::npos) << log;
}

TEST(Cli, FailedImportLeavesNoOutputBehind) {
  test::TempDir dir("cli-atomic");
  test::SmallStudySpec spec;
  test::writeSmallStudy(spec, dir / "dicom");
  fs::remove(dir / "dicom" / "S10_F000_Z000.dcm");
  std::string log;
  EXPECT_EQ(cli("import " + (dir / "dicom").string() + " --out " + (dir / "out").string(), &log),
            1);
  EXPECT_NE(log.find("missing frame in series 10"), std::string::npos) << log;
  EXPECT_EQ(cli("info " + (dir / "dicom").string(), &log), 1);
  EXPECT_NE(log.find("No 4D flow study could be assembled"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "out"));
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find("partial"), std::string::npos) << e.path();
  }
}

TEST(Cli, ProcessCorrectsWrapAndEddyCurrentsAndReportsIt) {
  test::TempDir dir("cli-process");
  std::string log;
  // VENC 100 with a 150 cm/s peak: aliasing; an order-2 background of 4 cm/s.
  ASSERT_EQ(
      cli("phantom --out " + (dir / "case").string() +
              " --size 96x72x26 --spacing 3.4x3.4x2.2 --frames 12 --venc 100 --peak-velocity 150"
              " --snr 15 --eddy-order 2 --eddy-amplitude 4 --quiet",
          &log),
      0)
      << log;
  ASSERT_EQ(cli("process " + (dir / "case" / "dicom").string() + " --out " +
                    (dir / "out").string() + " --eddy-order 2 --no-cache --quiet",
                &log),
            0)
      << log;
  const auto report = nlohmann::json::parse(readAll(dir / "out" / "correction.json"));
  EXPECT_EQ(report["unwrap"]["method"], "auto");
  EXPECT_EQ(report["eddy"]["order"], 2);
  EXPECT_EQ(report["eddy"]["exponents_abc"].size(), 10u);
  std::size_t changed = 0;
  for (const auto& c : report["unwrap"]["changed_voxel_components_per_frame"])
    changed += c.get<std::size_t>();
  EXPECT_GT(changed, 100u);

  // The corrected velocity and the fitted background against the ground truth, in the vessel.
  const auto truthStatic = io::readVti(dir / "case" / "truth" / "static.vti");
  const auto& lumen = truthStatic.array("lumen_mask")[0];
  const auto& trueBackground = truthStatic.array("background_velocity");
  const auto fitted = io::readVti(dir / "out" / "static_mask.vti").array("background_velocity");
  double backgroundError = 0.0, velocityError = 0.0;
  std::size_t nBackground = 0, nVelocity = 0, wrapCounts = 0;
  for (std::size_t v = 0; v < lumen.size(); ++v) {
    if (lumen[v] == 0.0f) continue;
    for (int c = 0; c < 3; ++c) {
      const double d = trueBackground[c][v] - fitted[c][v];
      backgroundError += d * d;
      ++nBackground;
    }
  }
  const auto entries = io::readPvd(dir / "out" / "study.pvd");
  for (std::size_t f = 0; f < entries.size(); f += 3) {
    char name[40];
    std::snprintf(name, sizeof name, "frames/frame_%03zu.vti", f);
    const auto corrected = io::readVti(dir / "out" / entries[f].relativeFile);
    const auto truth = io::readVti(dir / "case" / "truth" / name).array("velocity_true");
    const auto& velocity = corrected.array("velocity");
    const auto& counts = corrected.array("wrap_count");
    for (std::size_t v = 0; v < lumen.size(); ++v) {
      for (int c = 0; c < 3; ++c) wrapCounts += counts[c][v] != 0.0f;
      if (lumen[v] == 0.0f) continue;
      for (int c = 0; c < 3; ++c) {
        const double d = velocity[c][v] - truth[c][v];
        velocityError += d * d;
        ++nVelocity;
      }
    }
  }
  EXPECT_LE(std::sqrt(backgroundError / static_cast<double>(nBackground)), 0.2);
  // Only noise remains: sigma_v = sqrt(2) 100 / (pi 15) = 3.0 cm/s (plus 0.02 quantisation).
  EXPECT_LT(std::sqrt(velocityError / static_cast<double>(nVelocity)), 1.2 * 3.0);
  EXPECT_GT(wrapCounts, 0u);

  // An imported study is accepted as input too, and a bad method name is a usage error.
  ASSERT_EQ(cli("import " + (dir / "case" / "dicom").string() + " --out " +
                    (dir / "imported").string() + " --quiet",
                &log),
            0)
      << log;
  EXPECT_EQ(cli("process " + (dir / "imported").string() + " --out " + (dir / "again").string() +
                    " --eddy-order -1 --no-cache --quiet",
                &log),
            0)
      << log;
  EXPECT_TRUE(fs::exists(dir / "again" / "correction.json"));
  EXPECT_FALSE(fs::exists(dir / "again" / "static_mask.vti"));
  EXPECT_EQ(cli("process " + (dir / "imported").string() + " --out x --unwrap magic", &log), 2);
}

TEST(Cli, RenderWritesAPngOfAnySurfaceAndRefusesBadInput) {
  test::TempDir dir("cli-render");
  io::writeVtp(dir / "ball.vtp", render::sphere({10, 20, 30}, 25.0f));
  std::string log;
  for (const char* context : {"egl", "osmesa"}) {
    const auto png = dir / (std::string(context) + ".png");
    ASSERT_EQ(cli("render " + (dir / "ball.vtp").string() + " --out " + png.string() +
                      " --size 64x48 --style smart --context " + context,
                  &log),
              0)
        << log;
    const auto image = io::readPng(png);
    EXPECT_EQ(image.width, 64);
    EXPECT_EQ(image.height, 48);
    // The ball is in the middle, the corners are background (white).
    EXPECT_NE(image.rgba[4 * (24 * 64 + 32)], 255);
    EXPECT_EQ(image.rgba[0], 255);
  }
  EXPECT_EQ(cli("render " + (dir / "ball.vtp").string() + " --out x.png --style magic", &log), 2);
  EXPECT_NE(log.find("magic"), std::string::npos) << log;
  EXPECT_EQ(cli("render " + (dir / "ball.vtp").string() + " --out x.png --view sideways", &log), 2);
  EXPECT_EQ(
      cli("render " + (dir / "none.vtp").string() + " --out " + (dir / "n.png").string(), &log), 1);
  EXPECT_FALSE(fs::exists(dir / "n.png"));
  std::ofstream(dir / "text.vtp") << "not a surface";
  EXPECT_EQ(
      cli("render " + (dir / "text.vtp").string() + " --out " + (dir / "t.png").string(), &log), 1);
  EXPECT_NE(log.find("text.vtp"), std::string::npos) << log;
}
