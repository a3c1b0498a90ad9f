#pragma once
// The options of a picture, described once (core/OptionSpec.h) for `flowlens-cli render` and
// its docs: the style, the camera, the image size and the OpenGL context, and the parameters of
// the transparency styles, plain blending and the flow texture. The defaults are the parameter
// structs' (Transparency.h, Lic.h, DisplayStyle.h); the ranges are here, or in Lic.h for the
// flow texture, which checks them itself too.

#include <vector>

#include "flowlens/core/OptionSpec.h"
#include "flowlens/render/Camera.h"
#include "flowlens/render/DisplayStyle.h"
#include "flowlens/render/GlContext.h"

namespace flowlens::render {

// A bound on the smoothing iterations of Algorithm 3: far beyond where the result stops
// changing (docs/rendering.md), and a render that still ends.
inline constexpr int kMaxTransparencyIterations = 1000;

// --style, --view, --azimuth, --elevation, --zoom, --size, --context.
std::vector<OptionSpec> pictureOptions();
// --s, --iterations, --lambda-alpha, --lambda-beta, --lambda-gamma, --profile, --p,
// --alpha-init, --opacity, --spot-size, --lic-iterations, --contrast, --silhouette.
std::vector<OptionSpec> styleParameterOptions();

// The style parameters the options give (the flow texture's colouring stays Mesh: what colours
// it is the case's business, review/CaseScene.h).
StyleParameters styleParametersFromOptions(const OptionValues& values);

struct PictureSetup {
  DisplayStyle style = DisplayStyle::Smart;
  ViewPreset view = ViewPreset::Anterior;
  float azimuthDeg = 0, elevationDeg = 0, zoom = 1;
  int width = 800, height = 600;
  ContextKind context = ContextKind::EglSurfaceless;
};
PictureSetup pictureFromOptions(const OptionValues& values);

}  // namespace flowlens::render
