#pragma once
// Dense flow texture on every surface layer at once (thesis chapter 9): simplex noise fixed to
// the surfaces, smeared along the screen projection of each mesh's per-vertex vectors by
// anisotropic diffusion on the illustration buffer, and composited with the texture as opacity.
// docs/lic.md describes the method, our choices and the parameters.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "flowlens/render/FragmentLayers.h"
#include "flowlens/render/Scene.h"
#include "flowlens/render/Transparency.h"

namespace flowlens::render {

// What colours a fragment: its mesh's colour, or the mesh's per-vertex scalars through the
// colour map from scalarLow (blue) to scalarHigh (red).
enum class LicColouring { Mesh, Scalar };

// Eq. 38 lowers the noise by at most this much, however many layers a pixel has.
inline constexpr float kMaxDensityLowering = 0.9f;

// The ranges of the parameters a user sets (the command line's options), the one place both
// checkLicParameters and the options take them from.
struct LicRange {
  float low, high;
  bool contains(float x) const { return x >= low && x <= high; }
};
inline constexpr LicRange kSpotSizePixelsRange{1.0f, 64.0f};
inline constexpr int kMaxLicIterations = 100000;
inline constexpr LicRange kContrastRange{0.1f, 20.0f};
inline constexpr LicRange kSilhouetteStrengthRange{0.0f, 2.0f};

struct LicParameters {
  float spotSizePixels = 4.0f;      // Algorithm 4: the noise spots' diameter on the screen, pixels
  int iterations = 200;             // diffusion steps (interactive: tens; stills: hundreds)
  float timeStep = 0.95f;           // dt of Eq. 30 with the normalised field and alpha = 1
  float contrast = 3.0f;            // r of Eq. 36 (thesis: 2 to 4)
  float silhouetteStrength = 1.0f;  // k1 of Eq. 37, [0, 2]
  float silhouetteFalloff = 0.15f;  // k2 of Eq. 37, per pixel^2 of distance to the silhouette
  float densityOffset = 0.0f;       // k3 of Eq. 38
  float densityPerLayer = 0.05f;    // k4 of Eq. 38, per layer of the pixel (k3 + k4 n is
                                    // capped at kMaxDensityLowering)
  // The noise's place in a cycle, [0, 1): the 4D noise loops once per cycle (animation).
  float noisePhase = 0.0f;
  // When a continued frame has another noise phase: the share of fresh noise mixed into the
  // texture, (0, 1] (1 starts again from noise).
  float noiseRenewal = 0.3f;
  LicColouring colouring = LicColouring::Mesh;
  float scalarLow = 0.0f, scalarHigh = 1.0f;  // the colour map's range, the scalars' unit
};

// Throws RenderError naming the first parameter out of range.
void checkLicParameters(const LicParameters& p);

// Per sorted fragment of a LIC rendering, for tests and references: the diffused intensity and
// the noise it started from, the unit screen flow it followed (columns, rows down; zero where
// the field has no tangential part) and the interpolated colour scalar.
struct LicFragments {
  std::vector<float> rho, initialNoise;
  std::vector<glm::vec2> flow;
  std::vector<float> scalar;
};

struct LicRendering {
  RgbaImage image;
  std::vector<glm::vec3> colour;  // per pixel, linear 0..1
  FragmentLayers layers;          // filled when read back
  std::vector<NeighbourLinks> neighbours;
  LicFragments fragments;
  std::size_t fragmentCount = 0;
  // Since the noise was seeded or the vectors last changed (more than asked when continued).
  int iterationsDone = 0;
  bool continued = false;  // the previous frame's texture was carried over
  PassTimes times;         // `solve` holds the diffusion (flux and update passes)
};

}  // namespace flowlens::render
