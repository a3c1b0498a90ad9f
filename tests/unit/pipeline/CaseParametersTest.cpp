// Parameters: the JSON round trip, and bad values named by their key.

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "TestSupport.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/StageCache.h"

using namespace flowlens;
using namespace flowlens::pipeline;

namespace {

std::string errorOf(const nlohmann::json& j) {
  try {
    parametersFromJson(j, "p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CaseParameters, EveryValueSurvivesTheJsonRoundTrip) {
  CaseParameters p;
  p.import.vencOverrideCmS = {150.0};
  p.import.flip = {true, false, true};
  p.correction.unwrap.method = preprocess::UnwrapMethod::Temporal;
  p.correction.eddy->order = 3;
  p.correction.eddy->mask.noiseFactor = 2.5;
  p.segmentation.method = segment::ThresholdMethod::Percentile;
  p.segmentation.parameter = 97.0;
  p.surface.decimation = 0.3;
  p.filter.method = analysis::FilterMethod::Gaussian;
  p.filter.podModes = analysis::PodModeRule::Count;
  p.filter.podModeCount = 4;
  p.derivatives.method = analysis::DerivativeMethod::GaussianDerivative;
  p.vortices.lambda2Level1PerS2 = -250.0;
  p.vortices.residualVorticity = false;
  p.quantification.rrIntervalMs = 900.0;
  p.quantification.planes.push_back({"ascending", {1, 2, 3}, {0, 0, 1}, 15.0, {}});
  p.quantification.planes.push_back(
      {"traced", {1, 2, 3}, {0, 0, 1}, 15.0, {{0, 0}, {4, 0}, {0, 3}}});
  p.lastStage = LastStage::Segmentation;
  const nlohmann::json j = toJson(p);
  const CaseParameters back = parametersFromJson(j, "test");
  EXPECT_EQ(toJson(back), j);
  EXPECT_EQ(back.filter.podModeCount, 4);
  EXPECT_EQ(back.quantification.planes.at(0).name, "ascending");
  EXPECT_EQ(back.quantification.planes.at(1).lumenContourMm,
            p.quantification.planes[1].lumenContourMm);
  // No eddy correction is spelled null, and survives too.
  p.correction.eddy.reset();
  EXPECT_FALSE(parametersFromJson(toJson(p), "test").correction.eddy.has_value());
  // An empty object is the defaults.
  EXPECT_EQ(toJson(parametersFromJson(nlohmann::json::object(), "test")), toJson(CaseParameters{}));
}

TEST(CaseParameters, UnknownKeysWrongTypesAndOutOfRangeValuesNameTheKey) {
  EXPECT_NE(errorOf({{"vortices", {{"lambda2_levle", -3}}}}).find("'vortices.lambda2_levle'"),
            std::string::npos);
  EXPECT_NE(errorOf({{"filter", {{"pod_mode_count", "three"}}}}).find("'filter.pod_mode_count'"),
            std::string::npos);
  EXPECT_NE(errorOf({{"correction", {{"eddy", {{"order", 4}}}}}}).find("correction.eddy.order"),
            std::string::npos);
  EXPECT_NE(errorOf({{"vortices", {{"lambda2_level_1_per_s2", 5.0}}}}).find("must be negative"),
            std::string::npos);
  EXPECT_NE(errorOf({{"segmentation", {{"threshold", "magic"}}}}).find("segmentation.threshold"),
            std::string::npos);
  EXPECT_NE(errorOf({{"quantification", {{"planes", {{{"lumen_contour_mm", {{0, 0}, {1, 0}}}}}}}}})
                .find("'quantification.planes[0].lumen_contour_mm' needs 3 or more points"),
            std::string::npos);
  EXPECT_NE(errorOf({{"quantification", {{"planes", {{{"normal_lps", {0, 0, 0}}}}}}}})
                .find("quantification.planes[0].normal_lps"),
            std::string::npos);
  // A consistency check must name planes there are, and inlets and outlets both.
  const nlohmann::json plane = {
      {"name", "AAo"}, {"centre_lps_mm", {0, 0, 0}}, {"normal_lps", {0, 0, 1}}, {"radius_mm", 10}};
  const nlohmann::json typo = {
      {"quantification",
       {{"planes", {plane}},
        {"consistency",
         {{"checks", {{{"name", "arch"}, {"inlets", {"AAo"}}, {"outlets", {"DAo"}}}}}}}}}};
  EXPECT_NE(errorOf(typo).find("names plane 'DAo'"), std::string::npos) << errorOf(typo);
  EXPECT_NE(errorOf({{"quantification", {{"consistency", {{"checks", {{{"inlets", {"a"}}}}}}}}}})
                .find("'quantification.consistency.checks[0].outlets' needs one plane name"),
            std::string::npos)
      << errorOf({{"quantification", {{"consistency", {{"checks", {{{"inlets", {"a"}}}}}}}}}});
  EXPECT_NE(errorOf({{"version", 4}}).find("p.json"), std::string::npos);
  EXPECT_NE(errorOf({{"filter", 3}}).find("'filter' must be an object"), std::string::npos);
}

TEST(StageCache, KeysFollowInputsAndParameters) {
  test::TempDir dir("stage-cache");
  std::filesystem::create_directories(dir / "in" / "sub");
  std::ofstream(dir / "in" / "sub" / "a.dcm") << "abc";
  const std::string before = inputFingerprint(dir / "in");
  EXPECT_EQ(inputFingerprint(dir / "in"), before);
  std::ofstream(dir / "in" / "sub" / "a.dcm") << "abcd";  // size changes
  EXPECT_NE(inputFingerprint(dir / "in"), before);
  const std::string sized = inputFingerprint(dir / "in");
  std::filesystem::last_write_time(
      dir / "in" / "sub" / "a.dcm",
      std::filesystem::last_write_time(dir / "in" / "sub" / "a.dcm") + std::chrono::seconds(5));
  EXPECT_NE(inputFingerprint(dir / "in"), sized);  // same size, touched
  EXPECT_THROW(inputFingerprint(dir / "none"), InputError);

  const auto k1 = stageKey("segmentation", "abc", {{"threshold", "otsu"}});
  EXPECT_EQ(stageKey("segmentation", "abc", {{"threshold", "otsu"}}), k1);
  EXPECT_NE(stageKey("segmentation", "abd", {{"threshold", "otsu"}}), k1);
  EXPECT_NE(stageKey("segmentation", "abc", {{"threshold", "percentile"}}), k1);
  EXPECT_NE(stageKey("correction", "abc", {{"threshold", "otsu"}}), k1);
}

TEST(StageCache, StoresFindsAndEvictsTheLeastRecentlyUsed) {
  test::TempDir dir("stage-cache-evict");
  std::filesystem::create_directories(dir / "work" / "frames");
  std::ofstream(dir / "work" / "frames" / "f.vti") << std::string(1000, 'x');
  std::ofstream(dir / "work" / "r.json") << "{}";
  // Room for two entries of 1002 bytes plus their marker and manifest (about 1.4 kB), not three.
  const StageCache cache(dir / "cache", 3500);
  EXPECT_FALSE(cache.find("s", "0000000000000001").entry);
  ASSERT_TRUE(cache.store("s", "0000000000000001", dir / "work", {"frames", "r.json"}));
  ASSERT_TRUE(cache.find("s", "0000000000000001").entry);
  EXPECT_TRUE(
      std::filesystem::exists(*cache.find("s", "0000000000000001").entry / "frames" / "f.vti"));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(cache.store("s", "0000000000000002", dir / "work", {"frames", "r.json"}));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(cache.find("s", "0000000000000001").entry);  // now 1 is the most recently used
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(cache.store("s", "0000000000000003", dir / "work", {"frames", "r.json"}));
  EXPECT_TRUE(cache.find("s", "0000000000000001").entry);
  EXPECT_FALSE(cache.find("s", "0000000000000002").entry);  // evicted
  EXPECT_TRUE(cache.find("s", "0000000000000003").entry);
  const StageCache disabled(std::nullopt);
  EXPECT_FALSE(disabled.store("s", "1", dir / "work", {"r.json"}));
  EXPECT_FALSE(disabled.find("s", "0000000000000001").entry);
}

TEST(CaseParameters, WrittenParametersReadBackToTheSameFile) {
  // Found by fuzz/FuzzParameters.cpp: a unit normal normalised again changed its last digit.
  CaseParameters p;
  p.quantification.planes.push_back({"oblique", {1, 2, 3}, {0, 2, 1}, 15.0, {}});
  const auto first = toJson(parametersFromJson(toJson(p), "test"));
  const auto second = toJson(parametersFromJson(first, "test"));
  EXPECT_EQ(first.dump(), second.dump());
  const auto& n = first["quantification"]["planes"][0]["normal_lps"];
  EXPECT_NEAR(n[1].get<double>(), 2 / std::sqrt(5.0), 1e-15);
}

TEST(CaseParameters, WholeNumbersMustBeWholeAndInRange) {
  // Found by fuzz/FuzzParameters.cpp: 1e300 for an int was converted with undefined behaviour.
  for (const char* value : {"2.5", "1e300", "-1e300", "\"3\""}) {
    auto j = toJson(CaseParameters{});
    j["filter"]["pod_modes"] = "count";
    j["filter"]["pod_mode_count"] = nlohmann::json::parse(value);
    try {
      parametersFromJson(j, "test");
      ADD_FAILURE() << value << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("pod_mode_count"), std::string::npos) << e.what();
    }
  }
  auto j = toJson(CaseParameters{});
  j["filter"]["pod_modes"] = "count";
  j["filter"]["pod_mode_count"] = 3.0;  // a whole number written as a float is fine
  EXPECT_EQ(parametersFromJson(j, "test").filter.podModeCount, 3);
}

// A version 1 parameters.json (before issue 33) is still read: its time average's switch
// becomes the window (off: 0 ms), its minimum region volume in ml gives way to the default voxel
// count; anything else of it stands.
TEST(CaseParameters, AVersionOneFileIsReadInTodaysKeys) {
  const nlohmann::json v1 = {{"format", "FlowLens process parameters"},
                             {"version", 1},
                             {"vortices",
                              {{"residual_vorticity_time_average", false},
                               {"min_region_volume_ml", 0.3},
                               {"seed_fraction", 0.4}}}};
  const CaseParameters p = parametersFromJson(v1, "old.json");
  EXPECT_EQ(p.vortices.residualVorticityTimeWindowMs, 0.0);
  EXPECT_EQ(p.vortices.minRegionVoxels, CaseParameters{}.vortices.minRegionVoxels);
  EXPECT_EQ(p.vortices.seedFraction, 0.4);
  EXPECT_EQ(toJson(p).at("version"), 3);
  // Version 2 knows neither old key.
  nlohmann::json v2 = v1;
  v2["version"] = 2;
  EXPECT_THROW(parametersFromJson(v2, "new.json"), InputError);
}

// A version 2 parameters.json (before the relative pressure) is still read: its wall shear's
// viscosity is blood's; version 3 knows that key no more.
TEST(CaseParameters, AVersionTwoFilesViscosityIsBloods) {
  nlohmann::json v2 = {{"format", "FlowLens process parameters"},
                       {"version", 2},
                       {"quantification",
                        {{"wall_shear", {{"viscosity_mPa_s", 4.5}, {"profile_depth_voxels", 3}}}}}};
  const CaseParameters p = parametersFromJson(v2, "old.json");
  EXPECT_EQ(p.quantification.blood.viscosityMPaS, 4.5);
  EXPECT_EQ(p.quantification.wallShear.profileDepthVoxels, 3.0);
  EXPECT_EQ(toJson(p).at("quantification").at("blood").at("viscosity_mPa_s"), 4.5);
  v2["version"] = 3;
  EXPECT_THROW(parametersFromJson(v2, "new.json"), InputError);
}
