// Hill climbing on the rendered objective follows a camera that turns slowly around a vessel
// (thesis 3.3): each frame moves one face of the cut by at most one cell of the refined grid,
// and the cut travels round with the eye, so that the core stays in view.

#include <gtest/gtest.h>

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
  s.meshes.push_back({"wall", sphere({0, 0, 0}, 30.0f, 64, 32), {0.8f, 0.2f, 0.2f}});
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
