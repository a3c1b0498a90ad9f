#pragma once
// Editing a cutaway in the image with two handles (the workstation's manual cutaways): the one
// at its centre moves it in the plane through the centre parallel to the image; the other, its
// first half size (a sphere's or cylinder's radius) right of the centre in the image, scales it.

#include <glm/glm.hpp>

#include "flowlens/render/Camera.h"
#include "flowlens/render/Scene.h"

namespace flowlens::render {

// Where the handles are in a width x height image (pixels, y down from the top).
struct CutawayHandles {
  glm::vec2 move{0.0f};
  glm::vec2 resize{0.0f};
};
CutawayHandles handlesOf(const Cutaway& cutaway, const Camera& camera, float width, float height);

// The cutaway with its centre dragged from `from` to `to` (pixels of an image `height` high).
Cutaway movedInImage(const Cutaway& cutaway, const Camera& camera, float height,
                     const glm::vec2& from, const glm::vec2& to);
// The cutaway scaled, every half size by the same factor, so that its resize handle lies as far
// from its centre as `to` does (at least 1 mm across).
Cutaway resizedInImage(const Cutaway& cutaway, const Camera& camera, float width, float height,
                       const glm::vec2& to);

}  // namespace flowlens::render
