// The image geometry behind the workstation's cutaway handles: a point lands where the ray
// through that pixel meets it; a drag moves a cutaway's centre with the image by the pixels'
// width at its depth; the resize handle scales it.

#include <gtest/gtest.h>

#include "flowlens/render/CutawayEditing.h"

using namespace flowlens;
using namespace flowlens::render;

namespace {

Camera turnedCamera() {
  Camera c = Camera::fit(ViewPreset::Left, {-40, -50, -60}, {40, 50, 60});
  c.orbit(25.0f, -15.0f);
  return c;
}

}  // namespace

TEST(CutawayEditing, APointLandsWhereTheRayThroughItsPixelGoes) {
  const Camera camera = turnedCamera();
  for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(20, -30, 10), glm::vec3(-35, 40, -50)}) {
    const glm::vec2 xy = camera.imagePointOf(p, 640, 480);
    const glm::vec3 ray = camera.rayThrough(xy.x, xy.y, 640, 480);
    const glm::vec3 toPoint = glm::normalize(p - camera.eyeLps());
    EXPECT_GT(glm::dot(ray, toPoint), 1.0f - 1e-6f) << xy.x << ", " << xy.y;
  }
  // The target is the image's centre.
  const glm::vec2 centre = camera.imagePointOf(camera.targetLps, 640, 480);
  EXPECT_NEAR(centre.x, 320.0f, 1e-3f);
  EXPECT_NEAR(centre.y, 240.0f, 1e-3f);
}

TEST(CutawayEditing, PanningMovesThePointAtTheTargetsDepthWithTheMouse) {
  Camera camera = turnedCamera();
  const glm::vec3 atTarget = camera.targetLps;
  const glm::vec2 before = camera.imagePointOf(atTarget, 640, 480);
  const glm::vec3 direction = camera.eyeDirection;
  camera.pan(30.0f, -12.0f, 480);
  const glm::vec2 after = camera.imagePointOf(atTarget, 640, 480);
  EXPECT_NEAR(after.x - before.x, 30.0f, 0.05f);
  EXPECT_NEAR(after.y - before.y, -12.0f, 0.05f);
  EXPECT_EQ(camera.eyeDirection, direction);  // a pan does not turn the view
}

TEST(CutawayEditing, DraggingTheHandlesMovesAndScalesTheCutawayWithTheImage) {
  const Camera camera = turnedCamera();
  const Cutaway ball{CutShape::Sphere, {10, -5, 20}, glm::mat3(1.0f), {8, 8, 8}};
  const CutawayHandles h = handlesOf(ball, camera, 640, 480);
  // The rim handle is the radius away in the image, to the right.
  const float mm = camera.mmPerPixelAt(ball.centreLps, 480);
  EXPECT_NEAR(h.resize.x - h.move.x, 8.0f / mm, 0.05f * 8.0f / mm);
  EXPECT_NEAR(h.resize.y, h.move.y, 0.5f);
  // Dragged 60 pixels right and 30 up, the centre lands under the mouse, at the same depth.
  const glm::vec2 to = h.move + glm::vec2(60, -30);
  const Cutaway moved = movedInImage(ball, camera, 480, h.move, to);
  const glm::vec2 landed = camera.imagePointOf(moved.centreLps, 640, 480);
  EXPECT_NEAR(landed.x, to.x, 0.5f);
  EXPECT_NEAR(landed.y, to.y, 0.5f);
  EXPECT_NEAR(glm::dot(moved.centreLps - ball.centreLps, camera.eyeDirection), 0.0f, 1e-3f);
  EXPECT_EQ(moved.halfSizeMm, ball.halfSizeMm);
  // The rim handle dragged to twice its distance doubles every half size; to the centre, the
  // cutaway stays 1 mm across.
  const Cutaway grown = resizedInImage(ball, camera, 640, 480, h.move + 2.0f * (h.resize - h.move));
  EXPECT_NEAR(grown.halfSizeMm.x, 16.0f, 1e-3f);
  EXPECT_NEAR(grown.halfSizeMm.z, 16.0f, 1e-3f);
  EXPECT_EQ(grown.centreLps, ball.centreLps);
  EXPECT_NEAR(resizedInImage(ball, camera, 640, 480, h.move).halfSizeMm.x, 0.5f, 1e-4f);
}
