#include "flowlens/render/DisplayStyle.h"

namespace flowlens::render {
namespace {

TransparencyStyle transparencyOf(DisplayStyle style) {
  switch (style) {
    case DisplayStyle::Constant:
      return TransparencyStyle::ConstantAlpha;
    case DisplayStyle::Angle:
      return TransparencyStyle::AngleBased;
    case DisplayStyle::NormalVariation:
      return TransparencyStyle::NormalVariation;
    default:
      return TransparencyStyle::Smart;
  }
}

}  // namespace

std::vector<DisplayStyle> displayStyles() {
  return {DisplayStyle::Phong,    DisplayStyle::Gooch, DisplayStyle::Blended,
          DisplayStyle::Constant, DisplayStyle::Angle, DisplayStyle::NormalVariation,
          DisplayStyle::Smart,    DisplayStyle::Lic};
}

std::string displayStyleName(DisplayStyle style) {
  switch (style) {
    case DisplayStyle::Phong:
      return "phong";
    case DisplayStyle::Gooch:
      return "gooch";
    case DisplayStyle::Blended:
      return "blended";
    case DisplayStyle::Lic:
      return "lic";
    default:
      return transparencyStyleName(transparencyOf(style));
  }
}

std::string displayStyleLabel(DisplayStyle style) {
  switch (style) {
    case DisplayStyle::Phong:
      return "solid, shaded";
    case DisplayStyle::Gooch:
      return "solid, warm and cool";
    case DisplayStyle::Blended:
      return "see-through, even";
    case DisplayStyle::Constant:
      return "see-through, layered";
    case DisplayStyle::Angle:
      return "see-through, edges stronger";
    case DisplayStyle::NormalVariation:
      return "see-through, folds stronger";
    case DisplayStyle::Smart:
      return "smart transparency";
    case DisplayStyle::Lic:
      return "flow texture";
  }
  return displayStyleName(style);
}

DisplayStyle parseDisplayStyle(const std::string& name) {
  for (DisplayStyle s : displayStyles())
    if (displayStyleName(s) == name) return s;
  std::string known;
  for (DisplayStyle s : displayStyles()) known += (known.empty() ? "" : ", ") + displayStyleName(s);
  throw RenderError("unknown style '" + name + "' (known: " + known + ")");
}

bool isOpaque(DisplayStyle style) {
  return style == DisplayStyle::Phong || style == DisplayStyle::Gooch;
}

ObjectiveParameters objectiveParametersFor(DisplayStyle style, const StyleParameters& parameters) {
  ObjectiveParameters objective;
  objective.opaque = isOpaque(style);
  objective.transparency = parameters.transparency;
  objective.transparency.style = transparencyOf(style);
  return objective;
}

RgbaImage renderInStyle(Renderer& renderer, const Scene& scene, const Camera& camera, int width,
                        int height, DisplayStyle style, const StyleParameters& parameters,
                        const glm::vec3& background) {
  switch (style) {
    case DisplayStyle::Phong:
      return renderer.renderOpaque(scene, camera, width, height, OpaqueStyle::Phong, background);
    case DisplayStyle::Gooch:
      return renderer.renderOpaque(scene, camera, width, height, OpaqueStyle::Gooch, background);
    case DisplayStyle::Blended:
      return renderer.renderAlphaBlended(scene, camera, width, height, parameters.blendedOpacity,
                                         background);
    case DisplayStyle::Lic:
      return renderer
          .renderLic(scene, camera, width, height, parameters.lic, background, false,
                     parameters.continueLic)
          .image;
    default:
      TransparencyParameters transparency = parameters.transparency;
      transparency.style = transparencyOf(style);
      return renderer.renderTransparent(scene, camera, width, height, transparency, background)
          .image;
  }
}

}  // namespace flowlens::render
