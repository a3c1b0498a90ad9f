// Pathlines from measurement planes on the CLI's arch phantom: released on each plane's lumen
// over the cycle, they stay inside the phantom's analytic tube and carry the blood from the
// ascending leg over the arch; `process` writes them as pathlines.vtp, and moving their seed
// spacing runs no stage again. A flow balance that loses flow is flagged on the way; `render
// --pathlines` draws them.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "TestSupport.h"
#include "flowlens/io/PngFile.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/io/VtpFile.h"
#include "flowlens/phantom/Phantoms.h"
#include "flowlens/pipeline/Case.h"

using namespace flowlens;
using namespace flowlens::pipeline;

namespace {

// The pixels whose red differs by more than 40 between two images of one size.
std::size_t pixelsDiffering(const io::PngImage& a, const io::PngImage& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    n += std::abs(int(a.rgba[i]) - int(b.rgba[i])) > 40;
  return n;
}

}  // namespace

TEST(Pathlines, FromThePlanesStayInTheArchAndCarryTheBloodOverIt) {
  test::TempDir dir("pathlines");
  std::string log;
  ASSERT_EQ(test::runCli("phantom --out " + (dir / "case").string() +
                             " --size 96x72x13 --spacing 3.4x3.4x4.4 --frames 10 --venc 160 "
                             "--quiet",
                         &log),
            0)
      << log;
  // The arch as the phantom was written (Phantoms.h's defaults about phantom.json's centre):
  // the ascending leg at P = centre - 35 mm, the descending one at P = centre + 35 mm.
  const Eigen::Vector3d centre = test::writtenPhantomCentre(dir / "case");
  phantom::AorticArchPhantom arch;
  arch.setCentre(centre);
  const double wallMm = arch.params().tubeRadiusMm;

  Case theCase(dir / "case" / "dicom");
  CaseParameters p;
  p.quantification.planes = {{"ascending", centre + Eigen::Vector3d(0, -35, 0), {0, 0, 1}, 14, {}}};
  theCase.setParameters(p);
  theCase.run(StageCache(std::nullopt));
  const auto traces = theCase.planePathlines();
  // Seeds 2 mm apart on the tube's 11 mm lumen (about 95 of them), released 5 times.
  ASSERT_GT(traces.size(), 5u * 60u);
  EXPECT_EQ(traces.size() % 5u, 0u);
  std::size_t overTheArch = 0;
  double farthestOutsideMm = 0.0;
  for (const auto& trace : traces) {
    ASSERT_FALSE(trace.pointsLps.empty());
    const Eigen::Vector3d& seed = trace.pointsLps.front();
    EXPECT_NEAR(seed.z(), centre.z(), 1e-9);  // released on the plane
    EXPECT_LE((seed - p.quantification.planes[0].centreLpsMm).norm(), 14.0);
    // A cycle long, unless it met the wall first.
    const double followedMs = trace.timesMs.back() - trace.timesMs.front();
    if (trace.end == analysis::TraceEnd::Duration)
      EXPECT_NEAR(followedMs, 1000.0, 1e-6);
    else
      EXPECT_EQ(trace.end, analysis::TraceEnd::Wall);
    for (const auto& point : trace.pointsLps)
      farthestOutsideMm =
          std::max(farthestOutsideMm, arch.closestCentrelinePoint(point).distanceMm - wallMm);
    // Over the top and into the descending leg's half of the arch.
    overTheArch += trace.pointsLps.back().y() > centre.y() + 10.0;
  }
  std::printf("pathlines: %zu, %zu of them over the arch; farthest %.2f mm outside the wall\n",
              traces.size(), overTheArch, farthestOutsideMm);
  // They stop at the segmentation's wall, which takes in the partial-volume voxels of the true
  // one: within a voxel (the largest spacing) of the true wall (3.0 mm on 2026-12-25).
  EXPECT_LT(farthestOutsideMm, 4.4);
  EXPECT_GT(overTheArch, traces.size() / 10);

  // Their parameters are no stage's: a new spacing traces again without running anything.
  const auto analysed = theCase.analysis();
  p.quantification.pathlines.seedSpacingMm = 4.0;
  theCase.setParameters(p);
  EXPECT_TRUE(theCase.upToDate(ParameterStage::Analysis));
  EXPECT_LT(theCase.planePathlines().size(), traces.size() / 2);
  EXPECT_EQ(theCase.analysis(), analysed);

  // `process` writes them, one polyline per trace of two points or more. With a second plane
  // that takes in only the middle of the same lumen (radius 5 of 11 mm), a balance of the two
  // loses most of the flow: the CLI and metrics.json flag it.
  MeasurementPlaneParameters middle = p.quantification.planes[0];
  middle.name = "middle";
  middle.radiusMm = 5.0;
  // And a plane beside the arch, in no vessel: it is said to trace nothing.
  MeasurementPlaneParameters beside = p.quantification.planes[0];
  beside.name = "beside";
  beside.centreLpsMm += Eigen::Vector3d(0, 35, 0);  // between the legs
  const nlohmann::json leakCheck = {
      {"name", "leak"}, {"inlets", {"ascending"}}, {"outlets", {"middle"}}};
  std::ofstream(dir / "planes.json") << nlohmann::json{
      {"quantification",
       {{"planes", {toJson(p.quantification.planes[0]), toJson(middle), toJson(beside)}},
        {"consistency",
         {{"checks", {leakCheck}}}}}}}.dump();
  ASSERT_EQ(test::runCli("process " + (dir / "case" / "dicom").string() + " --out " +
                             (dir / "out").string() + " --params " +
                             (dir / "planes.json").string() + " --no-cache --quiet",
                         &log),
            0)
      << log;
  const PolylineSet lines = io::readPolylinesVtp(dir / "out" / "pathlines.vtp");
  std::size_t drawn = 0;
  for (const auto& trace : traces) drawn += trace.pointsLps.size() >= 2;
  EXPECT_GT(lines.lines.size(), drawn);  // the ascending plane's and the middle one's
  EXPECT_NE(log.find("flow consistency 'leak'"), std::string::npos) << log;
  EXPECT_NE(log.find("plane beside: no pathline seed lies in the vessel"), std::string::npos)
      << log;
  EXPECT_EQ(log.find("plane middle: no pathline seed"), std::string::npos) << log;
  // And each frame's streamlines through the same seeds (streamlines.pvd): in peak systole
  // (frame 2 of 10, phase 0.2) they run along the phantom's own velocity of that phase.
  const auto frames = io::readPvd(dir / "out" / "streamlines.pvd");
  ASSERT_EQ(frames.size(), 10u);
  std::vector<double> alignment;   // cos of each step against the analytic velocity
  std::vector<double> speedRatio;  // the point's speed over the analytic one
  std::vector<io::MeshScalars> arrays;
  const PolylineSet systole = io::readPolylinesVtp(dir / "out" / frames[2].relativeFile, &arrays);
  ASSERT_GT(systole.lines.size(), 50u);
  const std::vector<float>* speeds = nullptr;
  for (const auto& a : arrays)
    if (a.name == "speed_cm_per_s") speeds = &a.values;
  ASSERT_TRUE(speeds);
  for (const auto& line : systole.lines)
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Eigen::Vector3d a = systole.pointsLps[line[i]].cast<double>(),
                            b = systole.pointsLps[line[i + 1]].cast<double>();
      const Eigen::Vector3d v = arch.velocityCmS(0.5 * (a + b), 0.2);
      if (v.norm() > 20.0) {
        alignment.push_back((b - a).normalized().dot(v.normalized()));
        speedRatio.push_back((*speeds)[line[i]] / arch.velocityCmS(a, 0.2).norm());
      }
    }
  ASSERT_GT(alignment.size(), 1000u);
  std::sort(alignment.begin(), alignment.end());
  std::printf("systolic streamlines: %zu steps, the median's cos %.4f, the 5th percentile's %.3f\n",
              alignment.size(), alignment[alignment.size() / 2], alignment[alignment.size() / 20]);
  EXPECT_GT(alignment[alignment.size() / 2], 0.99);
  EXPECT_GT(alignment[alignment.size() / 20], 0.9);
  // Of that frame, not another (the phantom's directions are the same all cycle, its speeds not).
  std::sort(speedRatio.begin(), speedRatio.end());
  EXPECT_NEAR(speedRatio[speedRatio.size() / 2], 1.0, 0.2);
  const auto metrics = nlohmann::json::parse(std::ifstream(dir / "out" / "metrics.json"));
  const auto& leak = metrics.at("flow").at("consistency").at(0);
  EXPECT_TRUE(leak.at("flagged").get<bool>());
  EXPECT_LT(leak.at("relative_bias").get<double>(), -0.5);

  // `render --pathlines` draws them as tubes in the speed colours, inside the smart transparent
  // vessel, with their legend: a picture unlike the one without them.
  const std::string render = "render " + (dir / "out").string() +
                             " --style smart --view left --size 160x120 --annotate --out ";
  ASSERT_EQ(test::runCli(render + (dir / "with.png").string() + " --pathlines", &log), 0) << log;
  ASSERT_EQ(test::runCli(render + (dir / "without.png").string(), &log), 0) << log;
  const auto with = io::readPng(dir / "with.png"), without = io::readPng(dir / "without.png");
  const std::size_t changed = pixelsDiffering(with, without);
  EXPECT_GT(changed, 200u);
  // --particle-tail-ms: stills of the particles, fewer tube pixels than the whole lines, moving
  // from one frame to the next.
  for (const char* frame : {"2", "3"})
    ASSERT_EQ(test::runCli(render + (dir / (std::string("particles_") + frame + ".png")).string() +
                               " --pathlines --particle-tail-ms 30 --frame " + frame,
                           &log),
              0)
        << log;
  const auto particles2 = io::readPng(dir / "particles_2.png");
  const auto particles3 = io::readPng(dir / "particles_3.png");
  EXPECT_GT(pixelsDiffering(particles2, without), 20u);
  EXPECT_LT(pixelsDiffering(particles2, without), changed);
  EXPECT_GT(pixelsDiffering(particles2, particles3), 10u);
  EXPECT_EQ(test::runCli(render + (dir / "x.png").string() + " --particle-tail-ms 30", &log), 2);
  EXPECT_NE(log.find("--particle-tail-ms needs --pathlines"), std::string::npos) << log;
  EXPECT_EQ(test::runCli(render + (dir / "x.png").string() + " --pathlines --style lic", &log), 2);
  EXPECT_NE(log.find("--pathlines: not with --style lic"), std::string::npos) << log;
  // A case processed without planes has none to draw: said so, nothing written.
  ASSERT_EQ(test::runCli("process " + (dir / "case" / "dicom").string() + " --out " +
                             (dir / "plain").string() + " --no-cache --quiet",
                         &log),
            0);
  EXPECT_EQ(test::runCli("render " + (dir / "plain").string() + " --pathlines --out " +
                             (dir / "none.png").string(),
                         &log),
            1);
  EXPECT_NE(log.find("has no pathlines.vtp"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir / "none.png"));
}

// Pathlines from the whole vessel (quantification.pathlines.lumen_seed_spacing_mm): released
// together in peak systole unless told when, from seeds over the whole arch, inside its tube;
// `render --pathlines --pathlines-from lumen` draws them.
TEST(Pathlines, FromTheWholeVesselLeaveTogetherInPeakSystoleFromAllOverTheArch) {
  test::TempDir dir("lumen_pathlines");
  std::string log;
  constexpr int kFrames = 10;
  ASSERT_EQ(test::runCli("phantom --out " + (dir / "case").string() +
                             " --size 96x72x13 --spacing 3.4x3.4x4.4 --frames " +
                             std::to_string(kFrames) + " --venc 160 --quiet",
                         &log),
            0)
      << log;
  const Eigen::Vector3d centre = test::writtenPhantomCentre(dir / "case");
  phantom::AorticArchPhantom arch;
  arch.setCentre(centre);
  // Peak systole by the phantom's own waveform: the arch's velocity is one field times it.
  int peakFrame = 0;
  for (int f = 1; f < kFrames; ++f)
    if (phantom::systolicWaveform(double(f) / kFrames) >
        phantom::systolicWaveform(double(peakFrame) / kFrames))
      peakFrame = f;
  const double frameMs = 1000.0 / kFrames;  // the phantom's RR interval over its frames

  const auto processWith = [&](const std::string& name, const nlohmann::json& pathlines) {
    std::ofstream(dir / (name + ".json"))
        << nlohmann::json{{"quantification", {{"pathlines", pathlines}}}}.dump();
    return test::runCli("process " + (dir / "case" / "dicom").string() + " --out " +
                            (dir / name).string() + " --params " +
                            (dir / (name + ".json")).string() + " --no-cache --quiet",
                        &log);
  };
  ASSERT_EQ(processWith("systole", {{"lumen_seed_spacing_mm", 7.0}}), 0) << log;
  EXPECT_FALSE(std::filesystem::exists(dir / "systole" / "pathlines.vtp"));  // no planes
  std::vector<io::MeshScalars> arrays;
  const PolylineSet lines = io::readPolylinesVtp(dir / "systole" / "pathlines_lumen.vtp", &arrays);
  const auto array = [&](const char* name) {
    for (const auto& a : arrays)
      if (a.name == name) return a.values;
    ADD_FAILURE() << "no point array " << name;
    return std::vector<float>{};
  };
  const auto times = array("time_ms");
  ASSERT_EQ(times.size(), lines.pointsLps.size());
  ASSERT_GT(lines.lines.size(), 50u);
  // Every point in a voxel of the segmented vessel or in a cell that touches one (the tracer stops
  // at the wall, where trilinear weights of vessel voxels run out).
  const auto segmentation = io::readVti(dir / "systole" / "segmentation.vti");
  const VolumeGeometry& grid = segmentation.geometry;
  const auto& vessel = segmentation.array("vessel_mask")[0];
  const auto nearVessel = [&](const Eigen::Vector3d& lps) {
    const Eigen::Vector3d ijk = grid.ijkFromLps(lps);
    const auto cell = trilinearCorners(grid, ijk);
    for (int c = 0; c < cell.count; ++c)
      if (vessel[cell.corners[static_cast<std::size_t>(c)].voxel] != 0.0f) return true;
    return false;
  };
  std::size_t ascending = 0, descending = 0, top = 0, pointsOutside = 0;
  for (const auto& line : lines.lines) {
    ASSERT_FALSE(line.empty());
    EXPECT_NEAR(times[line.front()], peakFrame * frameMs, 0.01);
    const Eigen::Vector3d seed = lines.pointsLps[line.front()].cast<double>() - centre;
    ascending += seed.y() < -20.0;
    descending += seed.y() > 20.0;
    top += seed.z() > 25.0;
    for (const auto i : line) pointsOutside += !nearVessel(lines.pointsLps[i].cast<double>());
  }
  std::printf(
      "lumen pathlines: %zu, seeds in the ascending leg %zu, descending %zu, over the "
      "top %zu; points outside the vessel %zu of %zu\n",
      lines.lines.size(), ascending, descending, top, pointsOutside, lines.pointsLps.size());
  EXPECT_GT(ascending, 10u);
  EXPECT_GT(descending, 10u);
  EXPECT_GT(top, 10u);
  EXPECT_EQ(pointsOutside, 0u);

  // Released when told; a time beyond the RR interval is refused, naming the parameter.
  ASSERT_EQ(processWith("late", {{"lumen_seed_spacing_mm", 7.0}, {"lumen_release_ms", 450.0}}), 0)
      << log;
  const PolylineSet late = io::readPolylinesVtp(dir / "late" / "pathlines_lumen.vtp", &arrays);
  const auto lateTimes = array("time_ms");
  for (const auto& line : late.lines) ASSERT_NEAR(lateTimes[line.front()], 450.0, 0.01);
  EXPECT_EQ(processWith("beyond", {{"lumen_seed_spacing_mm", 7.0}, {"lumen_release_ms", 1000.0}}),
            1);
  EXPECT_NE(log.find("quantification.pathlines.lumen_release_ms"), std::string::npos) << log;

  // Drawn by `render`, and asked for where there are none: said so.
  const std::string render =
      "render " + (dir / "systole").string() + " --style smart --view left --size 160x120 --out ";
  ASSERT_EQ(test::runCli(
                render + (dir / "with.png").string() + " --pathlines --pathlines-from lumen", &log),
            0)
      << log;
  ASSERT_EQ(test::runCli(render + (dir / "without.png").string(), &log), 0) << log;
  EXPECT_GT(pixelsDiffering(io::readPng(dir / "with.png"), io::readPng(dir / "without.png")), 200u);
  EXPECT_EQ(test::runCli(render + (dir / "x.png").string() + " --pathlines-from lumen", &log), 2);
  EXPECT_NE(log.find("--pathlines-from needs --pathlines"), std::string::npos) << log;
  EXPECT_EQ(test::runCli(render + (dir / "x.png").string() + " --pathlines", &log), 1);
  EXPECT_NE(log.find("has no pathlines.vtp"), std::string::npos) << log;
}
