#include "flowlens/render/Lic.h"

#include <sstream>

#include "flowlens/render/GlContext.h"

namespace flowlens::render {

void checkLicParameters(const LicParameters& p) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw RenderError("LIC parameter out of range: " + what);
  };
  const auto range = [](const LicRange& r) {
    std::ostringstream text;
    text << r.low << " to " << r.high;  // "0.1 to 20"
    return text.str();
  };
  require(kSpotSizePixelsRange.contains(p.spotSizePixels),
          "spot size must be " + range(kSpotSizePixelsRange) + " pixels");
  require(p.iterations >= 0 && p.iterations <= kMaxLicIterations,
          "iterations must be 0 to " + std::to_string(kMaxLicIterations));
  // Explicit Euler on the central-difference operator is stable below dt = 1 with |u| = 1.
  require(p.timeStep > 0.0f && p.timeStep <= 1.0f, "time step must be in (0, 1]");
  require(kContrastRange.contains(p.contrast), "contrast r must be " + range(kContrastRange));
  require(kSilhouetteStrengthRange.contains(p.silhouetteStrength),
          "silhouette strength k1 must be " + range(kSilhouetteStrengthRange));
  require(p.silhouetteFalloff > 0.0f, "silhouette fall-off k2 must be positive");
  require(
      p.densityOffset > -1.0f && p.densityOffset < kMaxDensityLowering && p.densityPerLayer >= 0.0f,
      "density offset k3 must be in (-1, 0.9) and k4 not negative");
  require(p.noisePhase >= 0.0f && p.noisePhase < 1.0f, "noise phase must be in [0, 1)");
  require(p.noiseRenewal > 0.0f && p.noiseRenewal <= 1.0f, "noise renewal must be in (0, 1]");
  require(p.scalarHigh > p.scalarLow, "the colour range's high end must be above its low end");
}

}  // namespace flowlens::render
