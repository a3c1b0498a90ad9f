#pragma once
// Every way the renderer can draw a scene, under one name each, for the views that let the user
// compare them (the workstation's 3D view, `flowlens-cli render --style`): opaque Phong and
// Gooch shading, plain alpha blending, the four transparency styles on the illustration
// buffer (constant, angle-based, normal-variation and smart) and the dense flow texture (LIC).

#include <string>
#include <vector>

#include "flowlens/render/Renderer.h"

namespace flowlens::render {

enum class DisplayStyle { Phong, Gooch, Blended, Constant, Angle, NormalVariation, Smart, Lic };

// Plain blending's opacity unless the user gives another (`render --opacity`).
inline constexpr float kDefaultBlendedOpacity = 0.4f;

std::vector<DisplayStyle> displayStyles();  // in the order above
// "phong", "gooch", "blended", the transparency styles' names, "lic"; and back (RenderError
// naming the known ones).
std::string displayStyleName(DisplayStyle style);
DisplayStyle parseDisplayStyle(const std::string& name);
// What a reader calls the style ("smart transparency", "flow texture", "solid, shaded"), for
// menus; displayStyleName is the technical name (tooltips, the CLI).
std::string displayStyleLabel(DisplayStyle style);

// Phong and Gooch can be drawn straight into a framebuffer; the others need the image back.
bool isOpaque(DisplayStyle style);

// What the styles other than Phong and Gooch are drawn with.
struct StyleParameters {
  TransparencyParameters transparency;  // the buffer's styles (its style is replaced by theirs)
  float blendedOpacity = kDefaultBlendedOpacity;
  LicParameters lic;
  bool continueLic = false;  // Renderer::renderLic's continueLastFrame
};

// What the cutaway objective is rendered with for a picture in `style`: the nearest surface
// for Phong and Gooch, else the illustration buffer with the style's transparency (smart
// transparency's for plain blending and the flow texture, which it stands in for).
ObjectiveParameters objectiveParametersFor(DisplayStyle style, const StyleParameters& parameters);

// Draws `scene` in `style`. Throws RenderError as the renderer does.
RgbaImage renderInStyle(Renderer& renderer, const Scene& scene, const Camera& camera, int width,
                        int height, DisplayStyle style, const StyleParameters& parameters,
                        const glm::vec3& background = glm::vec3(1.0f));

}  // namespace flowlens::render
