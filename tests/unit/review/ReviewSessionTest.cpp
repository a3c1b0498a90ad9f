// A review session survives its file, and a damaged one is refused naming the key.

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "flowlens/core/Error.h"
#include "flowlens/review/ReviewSession.h"

using namespace flowlens;
using namespace flowlens::pipeline;
using namespace flowlens::review;

TEST(ReviewSession, EveryFieldSurvivesTheFile) {
  test::TempDir dir("session");
  ReviewSession s;
  s.input = "/data/case 7/dicom";
  s.parameters.vortices.seedFraction = 0.35;
  s.parameters.correction.eddy.reset();
  s.frame = 11;
  s.cursorLps = Eigen::Vector3d(1.5, -40.25, 17.0);
  s.sliceQuantity = "lambda2 (1/s^2)";
  s.sliceOverlay = "in-plane velocity arrows";
  s.sliceWindows[0] = std::array<double, 2>{-250.5, 125.0};
  s.sliceWindows[2] = std::array<double, 2>{0.0, 75.0};
  s.linkedSliceWindows = true;
  s.cameraTargetLps = {1, 2, 3};
  s.cameraEyeDirection = {0, 0, 1};
  s.cameraUp = {0, 1, 0};
  s.cameraDistanceMm = 412.5;
  s.windowLayout = "AAAA/wAAAAD9";
  s.planes = {{"plane1", {3, -20, 41}, {0, 0.6, 0.8}, 12.5, {}},
              {"aortic valve", {0, 1, 2}, {1, 0, 0}, 15.0, {{0, 0}, {5, 0}, {5, 4}, {-1, 3}}}};
  s.selectedPlane = 1;
  s.selectedTrack = 3;
  s.brush = BrushedBox{4, VoxelAttribute::Lambda2, VoxelAttribute::Speed, -1e4, -100, 20, 80};
  render::Cutaway ball;
  ball.shape = CutShape::Cylinder;
  ball.centreLps = glm::vec3(1.5f, -2.0f, 30.25f);
  ball.axesLps = glm::mat3(glm::vec3(0, 1, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 0, 1));
  ball.halfSizeMm = glm::vec3(8.0f, 8.0f, 20.0f);
  s.cutaways.manual = {ball};
  cutaway::CutGrid grid;
  grid.lowLps = {-40, -30, -20};
  grid.highLps = {40, 50, 60};
  grid.cells = 12;
  s.cutaways.found = SessionCutaways::Found{grid, {{CutShape::Cuboid, {1, 2, 3}, {4, 5, 12}}}};
  s.cutaways.automatic = true;
  writeSession(s, dir / "s.json");
  const ReviewSession back = readSession(dir / "s.json");
  EXPECT_EQ(toJson(back), toJson(s));
  EXPECT_EQ(back.frame, 11);
  EXPECT_EQ(back.cursorLps, s.cursorLps);
  EXPECT_FALSE(back.parameters.correction.eddy.has_value());
  EXPECT_DOUBLE_EQ(back.parameters.vortices.seedFraction, 0.35);
  ASSERT_EQ(back.planes.size(), 2u);
  EXPECT_EQ(back.planes[0].centreLpsMm, Eigen::Vector3d(3, -20, 41));
  EXPECT_EQ(back.planes[0].radiusMm, 12.5);
  EXPECT_EQ(back.planes[1].name, "aortic valve");
  EXPECT_EQ(back.planes[1].lumenContourMm, s.planes[1].lumenContourMm);
  EXPECT_EQ(back.selectedPlane, 1);
  EXPECT_EQ(back.sliceOverlay, "in-plane velocity arrows");
  ASSERT_TRUE(back.sliceWindows[0].has_value());
  EXPECT_EQ((*back.sliceWindows[0])[0], -250.5);
  EXPECT_FALSE(back.sliceWindows[1].has_value());  // the coronal view's automatic window
  EXPECT_EQ((*back.sliceWindows[2])[1], 75.0);
  EXPECT_TRUE(back.linkedSliceWindows);
  EXPECT_EQ(back.selectedTrack, 3);
  ASSERT_TRUE(back.brush.has_value());
  EXPECT_EQ(back.brush->y, VoxelAttribute::Speed);
  EXPECT_EQ(back.brush->xHigh, -100);
  ASSERT_EQ(back.cutaways.manual.size(), 1u);
  EXPECT_EQ(back.cutaways.manual[0].shape, CutShape::Cylinder);
  EXPECT_EQ(back.cutaways.manual[0].axesLps, ball.axesLps);
  EXPECT_EQ(back.cutaways.manual[0].centreLps, ball.centreLps);
  ASSERT_TRUE(back.cutaways.found.has_value());
  EXPECT_EQ(back.cutaways.found->grid.cells, 12);
  EXPECT_EQ(back.cutaways.found->configuration, s.cutaways.found->configuration);
  EXPECT_TRUE(back.cutaways.automatic);
}

TEST(ReviewSession, ADamagedSessionNamesWhatIsWrong) {
  auto errorOf = [](nlohmann::json j) {
    try {
      sessionFromJson(j, "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const nlohmann::json good = toJson(ReviewSession{});
  EXPECT_EQ(errorOf(good), "");
  auto j = good;
  j["version"] = 4;
  EXPECT_NE(errorOf(j).find("'version'"), std::string::npos);
  j = good;
  j.erase("frame");
  EXPECT_NE(errorOf(j).find("'frame'"), std::string::npos);
  j = good;
  j["camera"]["distance_mm"] = -1;
  EXPECT_NE(errorOf(j).find("camera.distance_mm"), std::string::npos);
  j = good;
  j["cursor_lps_mm"] = {1, 2};
  EXPECT_NE(errorOf(j).find("cursor_lps_mm"), std::string::npos);
  j = good;
  j["parameters"]["vortices"]["seed_fraction"] = 2;
  EXPECT_NE(errorOf(j).find("vortices.seed_fraction"), std::string::npos);
  j = good;
  j["planes"] = {{{"radius_mm", 0}}};
  EXPECT_NE(errorOf(j).find("'planes'"), std::string::npos);
  EXPECT_NE(errorOf(j).find("radius_mm"), std::string::npos);
  j = good;
  j["cutaways"]["manual"] = {{{"shape", "pyramid"}}};
  EXPECT_NE(errorOf(j).find("cutaways.manual[0].shape"), std::string::npos) << errorOf(j);
  j = good;
  j["cutaways"]["found"] = {
      {"grid", {{"low_lps_mm", {0, 0, 0}}, {"high_lps_mm", {1, 1, 1}}, {"cells", 4}}},
      {"primitives", {{{"shape", "cuboid"}, {"low_cells", {0, 0, 3}}, {"high_cells", {1, 1, 9}}}}}};
  EXPECT_NE(errorOf(j).find("cutaways.found.primitives[0].low_cells"), std::string::npos)
      << errorOf(j);
  j = good;
  j["slice_windows"]["coronal"] = {5, 1};
  EXPECT_NE(errorOf(j).find("'slice_windows.coronal'"), std::string::npos) << errorOf(j);
  j = good;
  j["slice_windows"]["oblique"] = {1, 5};
  EXPECT_NE(errorOf(j).find("'slice_windows.oblique'"), std::string::npos) << errorOf(j);
  j = good;
  j["slice_window"] = {1, 5};  // version 2's key, in a version 3 file
  EXPECT_NE(errorOf(j).find("'slice_window'"), std::string::npos);
  j = good;
  j["selected_plane"] = 0;  // there is no plane 0
  EXPECT_NE(errorOf(j).find("'selected_plane'"), std::string::npos);
  j = good;
  j["measurement_plane"] = nullptr;  // version 1's key, in a version 3 file
  EXPECT_NE(errorOf(j).find("'measurement_plane'"), std::string::npos);
  j = good;
  j.erase("planes");  // sessions written before planes and selections were saved
  j.erase("selected_plane");
  j.erase("selection");
  j.erase("slice_overlay");
  j.erase("slice_windows");
  j.erase("linked_slice_windows");
  j.erase("cutaways");
  EXPECT_EQ(errorOf(j), "");
  j = good;
  j["selection"]["brush"] = {{"frame", 1}, {"x_attribute", "nonsense"}};
  EXPECT_NE(errorOf(j).find("selection.brush"), std::string::npos);
  j = good;
  j["selection"]["vortex_track"] = -2;
  EXPECT_NE(errorOf(j).find("selection.vortex_track"), std::string::npos);
  j = good;
  j["extra"] = 1;
  EXPECT_NE(errorOf(j).find("'extra'"), std::string::npos);
  EXPECT_THROW(readSession("/nonexistent/session.json"), InputError);
}

TEST(ReviewSession, AVersionOneSessionsPlaneAndAParameterFilesPlanesBecomeTheReviewsPlanes) {
  nlohmann::json j = toJson(ReviewSession{});
  j["version"] = 1;
  j.erase("planes");
  j.erase("selected_plane");
  j["measurement_plane"] = {{"name", "plane1"},
                            {"centre_lps_mm", {1, 2, 3}},
                            {"normal_lps", {0, 0, 1}},
                            {"radius_mm", 9}};
  j["parameters"]["quantification"]["planes"] = {{{"name", "from the file"}, {"radius_mm", 7}}};
  const ReviewSession s = sessionFromJson(j, "old.json");
  ASSERT_EQ(s.planes.size(), 2u);
  EXPECT_EQ(s.planes[0].centreLpsMm, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.planes[1].name, "from the file");
  EXPECT_EQ(s.selectedPlane, 0);
  EXPECT_TRUE(s.parameters.quantification.planes.empty());  // one list: the review's
}

TEST(ReviewSession, AVersionTwoSessionsOneWindowIsEveryViewsLinked) {
  nlohmann::json j = toJson(ReviewSession{});
  j["version"] = 2;
  j.erase("slice_windows");
  j.erase("linked_slice_windows");
  j["slice_window"] = {-30, 90};
  const ReviewSession s = sessionFromJson(j, "v2.json");
  for (const auto& window : s.sliceWindows) {
    ASSERT_TRUE(window.has_value());
    EXPECT_EQ(*window, (std::array<double, 2>{-30, 90}));
  }
  EXPECT_TRUE(s.linkedSliceWindows);
  j["slice_window"] = {9, 1};
  EXPECT_THROW(sessionFromJson(j, "v2.json"), InputError);
}

TEST(ReviewSession, ASessionFileGetsItsExtensionWhenItsNameLacksIt) {
  EXPECT_EQ(sessionFileName("/data/review"), "/data/review.flowlens.json");
  EXPECT_EQ(sessionFileName("/data/review.json"), "/data/review.flowlens.json");
  EXPECT_EQ(sessionFileName("/data/review.flowlens.json"), "/data/review.flowlens.json");
  EXPECT_EQ(sessionFileName("case 7.v2"), "case 7.v2.flowlens.json");
}

TEST(ReviewSession, KeepsTheCameraAndStartsTheCursorAtTheVolumesCentre) {
  render::Camera camera;
  camera.targetLps = glm::vec3(4, -5, 6);
  camera.eyeDirection = glm::vec3(0, 0.6f, 0.8f);
  camera.up = glm::vec3(1, 0, 0);
  camera.distanceMm = 250.0f;
  ReviewSession s;
  keepCamera(s, camera);
  EXPECT_EQ(s.cameraTargetLps, (std::array<double, 3>{4, -5, 6}));
  EXPECT_EQ(s.cameraDistanceMm, 250.0);
  const render::Camera back = sessionCamera(s);
  EXPECT_EQ(back.targetLps, camera.targetLps);
  EXPECT_EQ(back.eyeDirection, camera.eyeDirection);
  EXPECT_EQ(back.up, camera.up);
  EXPECT_EQ(back.distanceMm, camera.distanceMm);

  // An oblique grid: its centre is the middle of its voxel centres' bounding box.
  VolumeGeometry g;
  g.size = {10, 21, 6};
  g.spacingMm = {1.5, 2.0, 3.0};
  g.originLps = {-30, 12, 40};
  g.direction = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const auto [low, high] = g.boundingBoxLps();
  EXPECT_TRUE(startingCursorLps(g).isApprox(0.5 * (low + high), 1e-12));

  s.selectedTrack = 2;
  s.brush = BrushedBox{1, VoxelAttribute::Lambda2, VoxelAttribute::Speed, -1, 0, 0, 1};
  s.frame = 5;
  forgetSelection(s);
  EXPECT_EQ(s.selectedTrack, 0);
  EXPECT_FALSE(s.brush.has_value());
  EXPECT_EQ(s.frame, 5);  // where the reader looks stays
}
