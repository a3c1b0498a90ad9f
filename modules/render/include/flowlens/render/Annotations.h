#pragma once
// What a reader needs to read a render on its own, drawn into the image: an orientation triad
// (the patient's L, P and S axes as the camera sees them), a scale bar at the depth of the
// camera's target, the frame's time, and the colour legend of a scalar-coloured flow texture.

#include <optional>
#include <string>

#include "flowlens/render/Camera.h"
#include "flowlens/render/Scene.h"

namespace flowlens::render {

// The diverging colour map of the flow texture's scalar colouring (blue, grey, red), at t in
// [0, 1]; the shader receives the same three colours.
inline constexpr glm::vec3 kScalarLowColour{0.23f, 0.30f, 0.75f};
inline constexpr glm::vec3 kScalarMiddleColour{0.87f, 0.87f, 0.87f};
inline constexpr glm::vec3 kScalarHighColour{0.71f, 0.02f, 0.15f};
glm::vec3 scalarColour(float t);

struct ColourLegend {
  float low = 0.0f, high = 1.0f;
  std::string unit;  // e.g. "cm/s"
};

struct ImageAnnotations {
  std::string timeLabel;  // e.g. "frame 4 · 300 ms"; empty: none
  std::optional<ColourLegend> legend;
};

// The scale bar's length: the largest of 1, 2, 5 x 10^n mm (n >= 0) that spans at most a fifth
// of the image's width at `mmPerPixel`; 1 mm when even that is wider.
double scaleBarMm(double mmPerPixel, int width);

// Draws the triad (bottom left), the scale bar (bottom right), the time (top left) and the
// legend (top right) in dark or light ink against `background`. Text uses a built-in 5 x 7
// font of digits, a few letters and signs; other characters are drawn as blanks.
void annotateImage(RgbaImage& image, const Camera& camera, const ImageAnnotations& annotations,
                   const glm::vec3& background);

}  // namespace flowlens::render
