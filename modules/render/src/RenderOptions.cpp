#include "flowlens/render/RenderOptions.h"

#include <cmath>

#include "flowlens/core/Error.h"
#include "flowlens/core/NameTable.h"
#include "flowlens/render/Lic.h"

namespace flowlens::render {
namespace {

constexpr std::pair<ProfileFunction, const char*> kProfileNames[] = {
    {ProfileFunction::None, "none"},
    {ProfileFunction::Exponential, "exponential"},
    {ProfileFunction::Power, "power"}};
constexpr std::pair<AlphaInitialisation, const char*> kAlphaInitialisationNames[] = {
    {AlphaInitialisation::LayerAdaptive, "adaptive"}, {AlphaInitialisation::Constant, "constant"}};

std::vector<std::string> styleNames() {
  std::vector<std::string> names;
  for (DisplayStyle s : displayStyles()) names.push_back(displayStyleName(s));
  return names;
}

OptionSpec licNumber(const char* name, const char* valueName, float value, const LicRange& range,
                     const char* unit, const char* meaning) {
  return numberOption(name, valueName, value, range.low, range.high, unit, meaning);
}

// --size: whole pixels.
void requireWholeNumbers(const OptionSpec& spec, const std::string& text) {
  for (double v : parseNumberList(spec, text))
    if (v != std::floor(v)) throw InputError("--" + spec.name + " takes whole pixels");
}

}  // namespace

std::vector<OptionSpec> pictureOptions() {
  const PictureSetup d;
  OptionSpec size = numberOption("size", "WxH", 0, 16, 4096, "pixels",
                                 "the image's width and height (`800x600` or `800,600`)");
  size.type = OptionType::NumberList;
  size.count = 2;
  size.defaultValue = std::to_string(d.width) + "x" + std::to_string(d.height);
  size.check = [size](const std::string& text) { requireWholeNumbers(size, text); };
  return {
      choiceOption("style", styleNames(), displayStyleName(d.style),
                   "how the surfaces are drawn (docs/rendering.md; `lic`: docs/lic.md)"),
      choiceOption("view", viewPresetNames(), viewPresetNames()[static_cast<int>(d.view)],
                   "the side of the patient the camera looks from, fitted to the scene "
                   "(docs/rendering.md)"),
      numberOption("azimuth", "DEG", d.azimuthDeg, -360, 360, "degrees",
                   "then orbits the camera this much about the view's up axis"),
      numberOption("elevation", "DEG", d.elevationDeg, -90, 90, "degrees",
                   "and this much about the image's horizontal axis"),
      numberOption("zoom", "FACTOR", d.zoom, 0.01, 100, "",
                   "then divides the camera's distance by this (above 1: closer)"),
      size,
      choiceOption("context", contextKindNames(), contextKindNames()[static_cast<int>(d.context)],
                   "the headless OpenGL 4.5 context: EGL without a surface, or OSMesa"),
  };
}

std::vector<OptionSpec> styleParameterOptions() {
  const TransparencyParameters t;
  const StyleParameters d;
  const LicParameters lic;
  return {
      numberOption("s", "S", t.s, 0, 1, "",
                   "the transparency styles' initial transparency parameter s (Eq. 16, 17)"),
      integerOption("iterations", "N", t.iterations, 0, kMaxTransparencyIterations, "",
                    "smart transparency's diffusion iterations n (Algorithm 3; thesis: 10 to 50)"),
      numberOption("lambda-alpha", "L", t.lambdaAlpha, 0, 1, "",
                   "the diffusion's rate lambda_alpha (Eq. 20)"),
      numberOption("lambda-beta", "L", t.lambdaBeta, 0, 1, "",
                   "the silhouette highlight's fall-off per fragment step lambda_beta (Eq. 21)"),
      numberOption("lambda-gamma", "L", t.lambdaGamma, 0, 1, "",
                   "the halo's fall-off lambda_gamma (Eq. 21)"),
      choiceOption("profile", nameListIn(kProfileNames), nameIn(kProfileNames, t.profile),
                   "the profile function applied to the diffused transparency (Eq. 22, 23)"),
      numberOption("p", "P", t.p, 0.01, 100, "", "the profile function's parameter p"),
      choiceOption("alpha-init", nameListIn(kAlphaInitialisationNames),
                   nameIn(kAlphaInitialisationNames, t.alphaInitialisation),
                   "the initial transparency: `adaptive` per layer (Eq. 17) or `constant` s "
                   "(Eq. 16)"),
      numberOption("opacity", "A", d.blendedOpacity, 0, 1, "",
                   "every surface's opacity in the `blended` style"),
      licNumber("spot-size", "PIXELS", lic.spotSizePixels, kSpotSizePixelsRange, "pixels",
                "`lic`: the noise spots' diameter on the screen (Algorithm 4)"),
      integerOption("lic-iterations", "N", lic.iterations, 0, kMaxLicIterations, "",
                    "`lic`: the diffusion steps (tens for a preview, hundreds for a still)"),
      licNumber("contrast", "R", lic.contrast, kContrastRange, "",
                "`lic`: the texture's contrast r (Eq. 36; thesis: 2 to 4)"),
      licNumber("silhouette", "K1", lic.silhouetteStrength, kSilhouetteStrengthRange, "",
                "`lic`: the silhouettes' darkening k1 (Eq. 37)"),
  };
}

StyleParameters styleParametersFromOptions(const OptionValues& values) {
  StyleParameters p;
  TransparencyParameters& t = p.transparency;
  t.s = static_cast<float>(values.number("s"));
  t.iterations = values.integer("iterations");
  t.lambdaAlpha = static_cast<float>(values.number("lambda-alpha"));
  t.lambdaBeta = static_cast<float>(values.number("lambda-beta"));
  t.lambdaGamma = static_cast<float>(values.number("lambda-gamma"));
  t.profile = *parseIn(kProfileNames, values.text("profile"));
  t.p = static_cast<float>(values.number("p"));
  t.alphaInitialisation = *parseIn(kAlphaInitialisationNames, values.text("alpha-init"));
  p.blendedOpacity = static_cast<float>(values.number("opacity"));
  p.lic.spotSizePixels = static_cast<float>(values.number("spot-size"));
  p.lic.iterations = values.integer("lic-iterations");
  p.lic.contrast = static_cast<float>(values.number("contrast"));
  p.lic.silhouetteStrength = static_cast<float>(values.number("silhouette"));
  return p;
}

PictureSetup pictureFromOptions(const OptionValues& values) {
  PictureSetup p;
  p.style = parseDisplayStyle(values.text("style"));
  p.view = parseViewPreset(values.text("view"));
  p.azimuthDeg = static_cast<float>(values.number("azimuth"));
  p.elevationDeg = static_cast<float>(values.number("elevation"));
  p.zoom = static_cast<float>(values.number("zoom"));
  const auto size = values.numbers("size");
  p.width = static_cast<int>(size[0]);
  p.height = static_cast<int>(size[1]);
  p.context = parseContextKind(values.text("context"));
  return p;
}

}  // namespace flowlens::render
