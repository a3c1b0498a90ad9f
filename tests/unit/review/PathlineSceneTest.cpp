// Pathlines as tubes: each tube's rings lie at its radius about the line and square to it, and
// a line whose speed climbs is cut into the colour steps of the speed scale, its legend 0 to the
// 99th percentile.

#include <gtest/gtest.h>

#include <cmath>

#include "flowlens/core/Error.h"
#include "flowlens/render/Shapes.h"
#include "flowlens/review/CaseScene.h"

using namespace flowlens;

TEST(PathlineTubes, RingsLieAtTheRadiusSquareToTheLineAndDoNotTwist) {
  // Along L, then bending towards S.
  const std::vector<Eigen::Vector3f> line = {{0, 0, 0},  {5, 0, 0},  {5, 0, 0},
                                             {10, 0, 0}, {14, 0, 3}, {17, 0, 7}};
  const TriangleMesh tube = render::tubeAlong(line, 0.6f, 6);
  ASSERT_EQ(tube.pointsLps.size(), 5u * 6u);  // the repeated point skipped
  EXPECT_EQ(tube.triangles.size(), 4u * 6u * 2u);
  const std::vector<Eigen::Vector3f> centres = {line[0], line[1], line[3], line[4], line[5]};
  for (std::size_t ring = 0; ring < centres.size(); ++ring)
    for (int s = 0; s < 6; ++s) {
      const std::size_t v = ring * 6 + static_cast<std::size_t>(s);
      EXPECT_NEAR((tube.pointsLps[v] - centres[ring]).norm(), 0.6f, 1e-5f);
      EXPECT_NEAR(tube.normals[v].norm(), 1.0f, 1e-5f);
      if (ring < 2) {  // on the straight part, square to L (the next ring sees the bend)
        EXPECT_NEAR(tube.normals[v].x(), 0.0f, 1e-5f);
      }
    }
  // The first side keeps its direction along the straight part, and through the bend in the
  // L-S plane it stays in that plane (parallel transport: the tube does not twist about P).
  EXPECT_LT((tube.normals[0] - tube.normals[6]).norm(), 1e-5f);
  for (std::size_t ring = 0; ring < centres.size(); ++ring)
    EXPECT_NEAR(tube.normals[ring * 6].y(), 0.0f, 1e-5f) << "ring " << ring;
  EXPECT_TRUE(render::tubeAlong({{1, 2, 3}, {1, 2, 3}}, 1.0f).triangles.empty());
}

TEST(PathlineTubes, ALineWhoseSpeedClimbsIsCutIntoTheColourSteps) {
  PolylineSet lines;
  std::vector<float> speeds;
  for (int i = 0; i <= 100; ++i) {
    lines.pointsLps.emplace_back(static_cast<float>(i), 0.0f, 0.0f);
    speeds.push_back(static_cast<float>(i));  // 0 to 100 cm/s
  }
  lines.lines = {{}};
  for (std::uint32_t i = 0; i <= 100; ++i) lines.lines[0].push_back(i);
  render::Scene scene;
  const render::ColourLegend legend = review::addPathlines(scene, lines, speeds, 0.5f);
  EXPECT_EQ(legend.low, 0.0f);
  EXPECT_EQ(legend.high, 99.0f);  // the 99th percentile of 101 speeds
  EXPECT_EQ(legend.unit, "cm/s");
  ASSERT_EQ(scene.meshes.size(), static_cast<std::size_t>(review::kPathlineColourBins));
  // Slowest blue, fastest red: the flow texture's map, one step each.
  EXPECT_EQ(scene.meshes.front().colour, render::scalarColour(0.5f / review::kPathlineColourBins));
  EXPECT_EQ(scene.meshes.back().colour, render::scalarColour((review::kPathlineColourBins - 0.5f) /
                                                             review::kPathlineColourBins));
  EXPECT_EQ(scene.meshes.front().role, render::MeshRole::Other);
  // Each step's tube spans the points whose speeds are in it (an eighth of 99 cm/s: about
  // 12 mm of the line), joined to the next step's where they meet.
  for (const auto& mesh : scene.meshes) {
    float low = 1e9f, high = -1e9f;
    for (const auto& p : mesh.mesh.pointsLps)
      low = std::min(low, p.x()), high = std::max(high, p.x());
    EXPECT_NEAR(high - low, 99.0f / review::kPathlineColourBins, 2.0f) << mesh.name;
  }
  EXPECT_THROW(review::addPathlines(scene, lines, {1.0f}, 0.5f), InputError);
}

TEST(PathlineTubes, AtMostAHundredLinesAreDrawn) {
  PolylineSet lines;
  std::vector<float> speeds;
  for (std::uint32_t l = 0; l < 450; ++l) {
    lines.pointsLps.emplace_back(0.0f, static_cast<float>(l), 0.0f);
    lines.pointsLps.emplace_back(10.0f, static_cast<float>(l), 0.0f);
    speeds.insert(speeds.end(), {20.0f, 20.0f});
    lines.lines.push_back({2 * l, 2 * l + 1});
  }
  render::Scene scene;
  review::addPathlines(scene, lines, speeds, 0.5f);
  std::size_t rings = 0;
  for (const auto& mesh : scene.meshes) rings += mesh.mesh.pointsLps.size() / 6;
  EXPECT_LE(rings / 2, review::kMaxPathlineTubes);
  EXPECT_GE(rings / 2, review::kMaxPathlineTubes / 2);
}
