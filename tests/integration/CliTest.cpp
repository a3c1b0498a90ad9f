// flowlens-cli end to end: outputs, exit codes, atomic results, untouched inputs.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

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

namespace {

// How much bluer than red the non-black pixels of columns [from, to) of `png` are, on average.
double blueOverRed(const fs::path& png, int from, int to) {
  const auto image = io::readPng(png);
  double sum = 0.0;
  int lit = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = from; x < to; ++x) {
      const auto* p = &image.rgba[4 * (std::size_t(y) * image.width + x)];
      if (p[0] + p[1] + p[2] < 30) continue;  // the black background
      sum += double(p[2]) - double(p[0]);
      ++lit;
    }
  return lit > 0 ? sum / lit : 0.0;
}

// A small arch phantom (64 x 80 x 16, 2 mm, 8 frames; `phantomOptions` added) written to
// dir/case and processed into dir/out.
bool processSmallArch(const test::TempDir& dir, const std::string& phantomOptions,
                      std::string& log) {
  return cli("phantom --out " + (dir / "case").string() +
                 " --size 64x80x16 --spacing 2x2x2 --frames 8 --quiet" + phantomOptions,
             &log) == 0 &&
         cli("process " + (dir / "case" / "dicom").string() + " --out " + (dir / "out").string() +
                 " --no-cache --quiet",
             &log) == 0;
}

}  // namespace

TEST(Cli, TheFlowTextureIsColouredByPeakTimeOrDistanceInTheirUnits) {
  test::TempDir dir("cli-lic-colour");
  std::string log;
  ASSERT_TRUE(processSmallArch(dir, " --rr-interval 800", log)) << log;
  const std::string render = "render " + (dir / "out").string() +
                             " --style lic --view left --size 160x120 --lic-iterations 20 --out ";
  // The colour scale spans the phantom's cardiac cycle: 8 frames over its 800 ms RR interval.
  ASSERT_EQ(cli(render + (dir / "t.png").string() + " --lic-colour peak-time", &log), 0) << log;
  EXPECT_NE(log.find("colours: peak-time from 0 (blue) to 800 (red) ms"), std::string::npos) << log;
  // From the vessel's most anterior and most posterior points: seen from the left, anterior
  // is on the image's left, so each end is blue on its own side and red on the other.
  const TriangleMesh vessel = io::readVtp(dir / "out" / "vessel_surface.vtp").mesh;
  ASSERT_FALSE(vessel.pointsLps.empty());
  const auto byP = [](const Eigen::Vector3f& a, const Eigen::Vector3f& b) { return a[1] < b[1]; };
  const auto anterior = *std::min_element(vessel.pointsLps.begin(), vessel.pointsLps.end(), byP);
  const auto posterior = *std::max_element(vessel.pointsLps.begin(), vessel.pointsLps.end(), byP);
  const auto lps = [](const Eigen::Vector3f& p) {
    return std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]);
  };
  for (const auto& [name, from] : {std::pair{"a.png", anterior}, std::pair{"p.png", posterior}}) {
    ASSERT_EQ(
        cli(render + (dir / name).string() + " --lic-colour distance --distance-from " + lps(from),
            &log),
        0)
        << log;
    EXPECT_NE(log.find("colours: distance from 0 (blue) to "), std::string::npos) << log;
    EXPECT_NE(log.find(" (red) mm"), std::string::npos) << log;
  }
  EXPECT_GT(blueOverRed(dir / "a.png", 0, 80), blueOverRed(dir / "a.png", 80, 160) + 20.0);
  EXPECT_GT(blueOverRed(dir / "p.png", 80, 160), blueOverRed(dir / "p.png", 0, 80) + 20.0);
  // Bad colour options are usage errors, before any work.
  EXPECT_EQ(cli(render + (dir / "x.png").string() + " --lic-colour distance", &log), 2);
  EXPECT_NE(log.find("--distance-from"), std::string::npos) << log;
  EXPECT_EQ(cli(render + (dir / "x.png").string() + " --lic-colour hue", &log), 2);
  EXPECT_EQ(cli(render + (dir / "x.png").string() + " --colour-range 9,1", &log), 2);
  EXPECT_EQ(cli(render + (dir / "x.png").string() + " --lic-colour mesh --colour-range 0,9", &log),
            2);
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(Cli, AnAutomaticCutawayUncoversTheVortexAndIsReusedFromItsFile) {
  test::TempDir dir("cli-cutaway");
  std::string log;
  ASSERT_TRUE(processSmallArch(dir, "", log)) << log;
  const std::string render =
      "render " + (dir / "out").string() + " --style phong --view left --size 160x120 --out ";
  ASSERT_EQ(cli(render + (dir / "cut.png").string() +
                    " --cutaway auto --cutaway-grid 6 --cutaway-size 48",
                &log),
            0)
      << log;
  const auto file = dir / "cut.cutaways.json";
  EXPECT_NE(log.find("cutaways: cuboid ["), std::string::npos) << log;
  EXPECT_NE(log.find("wrote " + file.string()), std::string::npos) << log;
  // It says how much of the vortices the cut brought into plain sight, more than uncut.
  std::smatch share;
  ASSERT_TRUE(std::regex_search(
      log, share, std::regex("plain sight in ([0-9]+) % of its pixels \\(([0-9]+) % uncut\\)")))
      << log;
  EXPECT_GT(std::stoi(share[1]), std::stoi(share[2])) << share[0];
  std::ifstream in(file);
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json["format"], "flowlens-cutaways");
  ASSERT_EQ(json["primitives"].size(), 1u);
  EXPECT_EQ(json["primitives"][0]["shape"], "cuboid");
  // The vortex pixels: where the picture differs from the same one without the vortices.
  const auto vortexPixels = [&](const std::string& with, const std::string& without) {
    const auto a = io::readPng(dir / with), b = io::readPng(dir / without);
    int n = 0;
    for (std::size_t p = 0; p + 3 < a.rgba.size(); p += 4)
      if (std::abs(int(a.rgba[p]) - b.rgba[p]) + std::abs(int(a.rgba[p + 2]) - b.rgba[p + 2]) > 30)
        ++n;
    return n;
  };
  const std::string reuse = " --cutaway " + file.string();
  ASSERT_EQ(cli(render + (dir / "again.png").string() + reuse + " --quiet"), 0);
  ASSERT_EQ(cli(render + (dir / "cut_wall.png").string() + reuse + " --no-vortices --quiet"), 0);
  ASSERT_EQ(cli(render + (dir / "whole.png").string() + " --quiet"), 0);
  ASSERT_EQ(cli(render + (dir / "whole_wall.png").string() + " --no-vortices --quiet"), 0);
  EXPECT_EQ(io::readPng(dir / "again.png").rgba, io::readPng(dir / "cut.png").rgba);
  const int hidden = vortexPixels("whole.png", "whole_wall.png");
  const int shown = vortexPixels("cut.png", "cut_wall.png");
  EXPECT_GT(shown, hidden + 50) << shown << " vortex pixels with the cut, " << hidden << " without";
  // A file written by hand: a sphere about the vessel wall's point nearest the middle of its
  // bounding box (the middle itself lies under the arch, in no vessel).
  const Eigen::Vector3f middle = [&] {
    const auto vessel = io::readVtp(dir / "out" / "vessel_surface.vtp").mesh;
    Eigen::Vector3f lo = vessel.pointsLps.front(), hi = lo;
    for (const auto& p : vessel.pointsLps) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Eigen::Vector3f box = 0.5f * (lo + hi);
    Eigen::Vector3f nearest = vessel.pointsLps.front();
    for (const auto& p : vessel.pointsLps)
      if ((p - box).squaredNorm() < (nearest - box).squaredNorm()) nearest = p;
    return nearest;
  }();
  std::ofstream(dir / "mine.json")
      << "{\"primitives\": [{\"shape\": \"sphere\", \"centre_lps_mm\": [" << middle.x() << ", "
      << middle.y() << ", " << middle.z() << "], \"half_size_mm\": [20, 20, 20]}]}";
  ASSERT_EQ(cli(render + (dir / "mine.png").string() + " --cutaway " + (dir / "mine.json").string(),
                &log),
            0)
      << log;
  EXPECT_NE(io::readPng(dir / "mine.png").rgba, io::readPng(dir / "whole.png").rgba);
  EXPECT_NE(log.find("the objective's image term"), std::string::npos) << log;
  // Nothing to gain: the wanted surface (the second) stands in front of the one in the way,
  // which it hides, so every cut only costs its volume and none is drawn.
  io::writeVtp(dir / "behind.vtp", render::sphere({0, 0, 0}, 3.0f));
  io::writeVtp(dir / "front.vtp", render::sphere({0, -40, 0}, 10.0f));
  const std::string pair = "render " + (dir / "behind.vtp").string() + " " +
                           (dir / "front.vtp").string() + " --style phong --size 96x96 --out ";
  ASSERT_EQ(cli(pair + (dir / "pair_cut.png").string() + " --cutaway auto --cutaway-grid 2", &log),
            0)
      << log;
  EXPECT_NE(log.find("cutaways: none: the best"), std::string::npos) << log;
  ASSERT_EQ(cli(pair + (dir / "pair.png").string() + " --quiet"), 0);
  EXPECT_EQ(io::readPng(dir / "pair_cut.png").rgba, io::readPng(dir / "pair.png").rgba);
  std::ifstream pairFile(dir / "pair_cut.cutaways.json");
  EXPECT_TRUE(nlohmann::json::parse(pairFile)["primitives"].empty());
  // Bad files and options are named.
  std::ofstream(dir / "bad.json") << "{\"primitives\": [{\"shape\": \"cone\"}]}";
  EXPECT_EQ(
      cli(render + (dir / "x.png").string() + " --cutaway " + (dir / "bad.json").string(), &log),
      1);
  EXPECT_NE(log.find((dir / "bad.json").string() + ", primitive 1: unknown cutaway shape 'cone'"),
            std::string::npos)
      << log;
  EXPECT_EQ(cli(render + (dir / "x.png").string() + " --cutaway-grid 4", &log), 2);
  EXPECT_NE(log.find("--cutaway-grid needs --cutaway auto"), std::string::npos) << log;
  EXPECT_EQ(cli(render + (dir / "x.png").string() + " --cutaway auto --cutaway-shapes cone", &log),
            2);
  EXPECT_EQ(cli(render + (dir / "x.png").string() + " --cut-lines 2", &log), 2);
  EXPECT_NE(log.find("--cut-lines needs --cutaway"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
  // Cut lines: amber pixels (render/Scene.h) along the cut, none without them.
  ASSERT_EQ(cli(render + (dir / "lines.png").string() + reuse + " --cut-lines 2 --quiet"), 0);
  const auto amberPixels = [&](const std::string& name) {
    const auto image = io::readPng(dir / name);
    int n = 0;
    for (std::size_t p = 0; p + 3 < image.rgba.size(); p += 4) {
      const int r = image.rgba[p], g = image.rgba[p + 1], b = image.rgba[p + 2];
      if (r > 80 && g > r / 2 && g < r * 9 / 10 && b < r / 3) ++n;
    }
    return n;
  };
  EXPECT_GT(amberPixels("lines.png"), 30);
  EXPECT_EQ(amberPixels("again.png"), 0);
  // A scalar rule: with every speed wanted the whole wall is wanted, so the uncut picture's
  // image term turns positive (it is negative with the wall in the way).
  EXPECT_EQ(cli(render + (dir / "x.png").string() + " --cutaway-wanted 0,1000", &log), 2);
  EXPECT_NE(log.find("--cutaway-wanted needs --cutaway"), std::string::npos) << log;
  EXPECT_EQ(
      cli(render + (dir / "x.png").string() + " --cutaway auto --cutaway-wanted 0,1000", &log), 2);
  EXPECT_NE(log.find("--cutaway-wanted needs --style lic"), std::string::npos) << log;
  const std::string lic = "render " + (dir / "out").string() +
                          " --style lic --lic-iterations 5 --view left --size 96x72 --out " +
                          (dir / "wanted.png").string() + " --cutaway " + file.string();
  const auto uncutTerm = [&](const std::string& extra) {
    EXPECT_EQ(cli(lic + extra, &log), 0) << log;
    const auto at = log.find(" without)");
    const auto open = log.rfind('(', at);
    return at == std::string::npos ? 0.0 : std::stod(log.substr(open + 1, at - open - 1));
  };
  EXPECT_LT(uncutTerm(""), 0.0) << log;
  EXPECT_GT(uncutTerm(" --cutaway-wanted 0,10000"), 0.0) << log;
}
