#pragma once
// A perspective camera in patient space (LPS, mm), with orbit and zoom, and the standard views
// named as clinicians name them: the viewer stands on that side of the patient.

#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace flowlens::render {

enum class ViewPreset { Anterior, Posterior, Left, Right, Superior, Inferior };

// "anterior", "posterior", "left", "right", "superior", "inferior"; throws RenderError.
ViewPreset parseViewPreset(const std::string& name);
std::vector<std::string> viewPresetNames();  // "anterior", ... in the enum's order

struct Camera {
  glm::vec3 targetLps{0.0f};
  glm::vec3 eyeDirection{0.0f, -1.0f, 0.0f};  // unit, from the target towards the eye
  glm::vec3 up{0.0f, 0.0f, 1.0f};             // unit, perpendicular to eyeDirection
  float distanceMm = 300.0f;
  float fieldOfViewDeg = 30.0f;  // vertical

  // The view from `preset` at a distance that fits the box [lowLps, highLps] in the image.
  // Anterior: eye at -P looking towards +P, S up, so the patient's left (+L) is on the right of
  // the image, as when facing the patient. Left: eye at +L, anterior (-P) on the image's left.
  static Camera fit(ViewPreset preset, const glm::vec3& lowLps, const glm::vec3& highLps);

  // Rotates the eye about `up` by azimuth and about the image's horizontal axis by elevation
  // (degrees), keeping the target; zoom divides the distance.
  void orbit(float azimuthDeg, float elevationDeg);
  void zoom(float factor);
  // Moves the target (and the eye with it) so that what is at the target's depth follows a drag
  // of (dx, dy) pixels (right, down) on a `height`-pixel image: the scene moves with the mouse.
  void pan(float dxPixels, float dyPixels, float height);

  glm::vec3 eyeLps() const { return targetLps + eyeDirection * distanceMm; }
  // The unit direction (LPS) from the eye through the point (x, y) of a width x height image
  // (x to the right, y down from the top edge, in the image's pixels): what a click picks.
  glm::vec3 rayThrough(float x, float y, float width, float height) const;
  // Where a point in front of the eye lands in such an image (rayThrough's inverse), and the
  // image's axes in LPS: right, and up (the orthogonalised `up`).
  glm::vec2 imagePointOf(const glm::vec3& lps, float width, float height) const;
  glm::vec3 imageRight() const;
  glm::vec3 imageUp() const;
  // The length in mm of one pixel of a `height`-pixel image at the depth of `lps`.
  float mmPerPixelAt(const glm::vec3& lps, float height) const;
  glm::mat4 view() const;
  // Near and far planes enclose a sphere of `sceneRadiusMm` about the target.
  glm::mat4 projection(float aspect, float sceneRadiusMm) const;
};

}  // namespace flowlens::render
