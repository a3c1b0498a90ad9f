// Hill climbing on the rendered objective follows a camera that turns slowly around a vessel
// (thesis 3.3): each frame moves one face of the cut by at most one cell of the refined grid,
// and the cut travels round with the eye, so that the core stays in view.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "RenderTestSupport.h"
#include "flowlens/render/CutawaySearch.h"
#include "flowlens/render/Shapes.h"

using namespace flowlens;
using namespace flowlens::render;

namespace {

// A wall (a sphere of 30 mm) around a core of 12 mm at the origin: the wall in the way, the core
// wanted.
Scene wallAroundCore() {
  Scene s;
  s.meshes.push_back(
      {"wall", sphere({0, 0, 0}, 30.0f, 64, 32), {0.8f, 0.2f, 0.2f}, MeshRole::Vessel});
  s.meshes.push_back({"core", sphere({0, 0, 0}, 12.0f, 32, 16), {0.2f, 0.2f, 0.8f}});
  markInterestByRole(s, {1});
  return s;
}

// Face moves between two configurations of one primitive: the cells its six faces moved.
int cellsMoved(const cutaway::GridPrimitive& a, const cutaway::GridPrimitive& b) {
  int moved = 0;
  for (int axis = 0; axis < 3; ++axis)
    moved += std::abs(a.low[axis] - b.low[axis]) + std::abs(a.high[axis] - b.high[axis]);
  return moved;
}

// The direction from the core (the origin) to the middle of the cut, in the L-P plane.
glm::vec2 cutDirection(const cutaway::CutConfiguration& c, const cutaway::CutGrid& grid) {
  const auto placed = cutaway::place(c.front(), grid);
  return glm::normalize(glm::vec2(placed.centreLps.x(), placed.centreLps.y()));
}

glm::vec2 eyeDirection(const Camera& camera) {
  return glm::normalize(glm::vec2(camera.eyeDirection.x, camera.eyeDirection.y));
}

}  // namespace

TEST(CutawaySearch, InterestComesFromRolesAndFromAScalarRange) {
  Scene s;
  s.meshes.push_back(
      {"vessel", sphere({0, 0, 0}, 30.0f, 16, 8), {0.8f, 0.2f, 0.2f}, MeshRole::Vessel});
  s.meshes.push_back({"vortex 1", sphere({0, 0, 0}, 5.0f, 8, 4), {0.2f, 0.2f, 0.8f}});
  s.meshes.push_back({"vortex 2", sphere({10, 0, 0}, 5.0f, 8, 4), {0.2f, 0.8f, 0.2f}});
  markInterestByRole(s, {2});
  const auto all = [](const SceneMesh& m, float value) {
    return std::all_of(m.interest.begin(), m.interest.end(), [&](float i) { return i == value; }) &&
           m.interest.size() == m.mesh.pointsLps.size();
  };
  EXPECT_TRUE(all(s.meshes[0], -1.0f) && s.meshes[0].cuttable);  // in the way
  EXPECT_TRUE(all(s.meshes[1], 0.0f) && s.meshes[1].cuttable);   // neither
  EXPECT_TRUE(all(s.meshes[2], 1.0f) && !s.meshes[2].cuttable);  // wanted, whole
  // The grid lies around what is wanted (vortex 2, 10 mm across), grown by its size on every
  // side, within the scene's box.
  const auto grid = cutGridOver(s, 10);
  EXPECT_TRUE(grid.lowLps.isApprox(Eigen::Vector3d(-5, -15, -15), 0.05)) << grid.lowLps;
  EXPECT_TRUE(grid.highLps.isApprox(Eigen::Vector3d(25, 15, 15), 0.05)) << grid.highLps;
  // The vessel's scalar (here its S coordinate) in [10, 40]: its top is wanted too.
  for (const auto& p : s.meshes[0].mesh.pointsLps) s.meshes[0].scalars.push_back(p[2]);
  markInterestInRange(s, 10.0f, 40.0f);
  for (std::size_t v = 0; v < s.meshes[0].mesh.pointsLps.size(); ++v)
    EXPECT_EQ(s.meshes[0].interest[v], s.meshes[0].mesh.pointsLps[v][2] >= 10.0f ? 1.0f : -1.0f);
  EXPECT_TRUE(all(s.meshes[1], 0.0f));  // no scalars: unchanged
}

TEST(CutawaySearch, HillClimbingFollowsASlowlyTurningCameraOneCellAFrame) {
  auto& renderer = test::sharedRenderer();
  CutawayView view{wallAroundCore(), {}, {}, 48, 48};
  view.parameters.opaque = true;
  const auto [low, high] = view.scene.bounds();
  view.camera = Camera::fit(ViewPreset::Anterior, low, high);
  // Annealing places the cut for the first view, on a coarse grid; hill climbing follows on one
  // twice as fine.
  cutaway::AnnealingParameters annealing;
  const auto found = findCutaways(renderer, view, {CutShape::Cuboid}, 4, annealing);
  ASSERT_TRUE(found.pays()) << cutaway::describe(found.search.best);
  const cutaway::CutGrid grid = cutaway::refined(found.grid, kFollowRefinement);
  const cutaway::CutConfiguration first = cutaway::refined(found.search.best, kFollowRefinement);
  EXPECT_GT(glm::dot(cutDirection(first, grid), eyeDirection(view.camera)), 0.9f);
  // The core, hidden by the wall, is in plain sight through the cut.
  EXPECT_EQ(found.unobstructedUncut, 0.0);
  EXPECT_GT(found.unobstructedCut, 0.9);

  cutaway::CutConfiguration current = first;
  int framesMoved = 0;
  for (int frame = 0; frame < 30; ++frame) {
    view.camera.orbit(3.0f, 0.0f);  // 90 degrees in all
    const auto step = followCutaways(renderer, view, grid, current);
    EXPECT_LE(cellsMoved(step.configuration.front(), current.front()), 1) << "frame " << frame;
    if (step.moved) ++framesMoved;
    current = step.configuration;
  }
  const auto f = cutawayObjectiveOf(renderer, view, grid);
  // It moved, the cut now faces the eye as it turned, and it beats the first view's cut.
  EXPECT_GT(framesMoved, 3);
  EXPECT_GT(glm::dot(cutDirection(current, grid), eyeDirection(view.camera)), 0.8f)
      << cutaway::describe(current);
  EXPECT_LT(glm::dot(cutDirection(first, grid), eyeDirection(view.camera)), 0.3f);
  EXPECT_GT(f(current), f(first) + 0.01)
      << cutaway::describe(current) << " against " << cutaway::describe(first);
}

TEST(CutawaySearch, TheUnobstructedShareIsThePartOfTheWantedCoreACutOpens) {
  auto& renderer = test::sharedRenderer();
  CutawayView view{wallAroundCore(), {}, {}, 96, 96};
  const auto [low, high] = view.scene.bounds();
  view.camera = Camera::fit(ViewPreset::Anterior, low, high);
  ASSERT_LT(view.camera.eyeDirection.y, -0.99f);      // the eye on the anterior (-P) side
  EXPECT_EQ(unobstructedShare(renderer, view), 0.0);  // the wall hides all of the core
  // The wall's front half cut away: all of the core in sight.
  view.scene.cutaways = {{CutShape::Cuboid, {0, -20, 0}, glm::mat3(1.0f), {40, 20, 40}}};
  EXPECT_GT(unobstructedShare(renderer, view), 0.99);
  // Only its right-hand (x < 0) quarter: half of the core.
  view.scene.cutaways = {{CutShape::Cuboid, {-20, -20, 0}, glm::mat3(1.0f), {20, 20, 40}}};
  EXPECT_NEAR(unobstructedShare(renderer, view), 0.5, 0.05);
  // Nothing wanted: nothing to see.
  for (auto& mesh : view.scene.meshes) mesh.interest.assign(mesh.interest.size(), 0.0f);
  EXPECT_EQ(unobstructedShare(renderer, view), 0.0);
}
