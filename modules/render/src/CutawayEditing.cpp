#include "flowlens/render/CutawayEditing.h"

#include <algorithm>

namespace flowlens::render {

CutawayHandles handlesOf(const Cutaway& cutaway, const Camera& camera, float width, float height) {
  const glm::vec3 rim = cutaway.centreLps + cutaway.halfSizeMm.x * camera.imageRight();
  return {camera.imagePointOf(cutaway.centreLps, width, height),
          camera.imagePointOf(rim, width, height)};
}

Cutaway movedInImage(const Cutaway& cutaway, const Camera& camera, float height,
                     const glm::vec2& from, const glm::vec2& to) {
  const float mm = camera.mmPerPixelAt(cutaway.centreLps, height);
  Cutaway moved = cutaway;
  moved.centreLps +=
      mm * ((to.x - from.x) * camera.imageRight() - (to.y - from.y) * camera.imageUp());
  return moved;
}

Cutaway resizedInImage(const Cutaway& cutaway, const Camera& camera, float width, float height,
                       const glm::vec2& to) {
  const CutawayHandles h = handlesOf(cutaway, camera, width, height);
  const float before = glm::length(h.resize - h.move);
  if (!(before > 0.0f)) return cutaway;
  // At least 1 mm across along the first axis (a sphere's and a cylinder's radius).
  const float floor = 0.5f / cutaway.halfSizeMm.x;
  Cutaway resized = cutaway;
  resized.halfSizeMm *= std::max(glm::length(to - h.move) / before, floor);
  return resized;
}

}  // namespace flowlens::render
