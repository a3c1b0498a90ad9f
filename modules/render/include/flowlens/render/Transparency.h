#pragma once
// Smart transparency (thesis chapter 8) and the comparison styles, with every parameter named
// as in the thesis and its default.

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace flowlens::render {

enum class TransparencyStyle {
  ConstantAlpha,    // alpha = s everywhere
  AngleBased,       // alpha = s + (1 - s)(1 - |n . v|): opaque towards silhouettes of curved parts
  NormalVariation,  // alpha = s + (1 - s) min(1, gain * max over links (1 - n . n_neighbour))
  Smart             // thesis 8.2: initial alpha, boundary conditions, diffusion, halos
};
enum class AlphaInitialisation { Constant /* Eq. 16 */, LayerAdaptive /* Eq. 17 */ };
enum class ProfileFunction { None, Exponential /* Eq. 22 */, Power /* Eq. 23 */ };

struct TransparencyParameters {
  TransparencyStyle style = TransparencyStyle::Smart;
  AlphaInitialisation alphaInitialisation = AlphaInitialisation::LayerAdaptive;
  float s = 0.5f;            // the initial transparency parameter, [0, 1] (our default)
  int iterations = 20;       // diffusion iterations n (thesis: 10 to 50)
  float lambdaAlpha = 1.0f;  // Eq. 20 (with the mean-over-neighbours Laplacian, stable <= 1)
  float lambdaBeta = 0.05f;  // Eq. 21 fall-off of the silhouette highlight per fragment step
  float lambdaGamma = 0.1f;  // Eq. 21 fall-off of the halo
  ProfileFunction profile = ProfileFunction::None;
  float p = 1.0f;             // Eq. 22 / 23 parameter
  float weightDepth = 1.0f;   // w_z of Eq. 15
  float weightNormal = 1.0f;  // w_n of Eq. 15 (w_uv = 0: no texture coordinates)
  float normalVariationGain = 20.0f;
};

// A style's name, "constant", "angle", "normal-variation" or "smart", and back (RenderError).
std::string transparencyStyleName(TransparencyStyle style);
TransparencyStyle parseTransparencyStyle(const std::string& name);

// Wall-clock seconds of each pass (with a glFinish after each), as in the thesis' Fig. 41.
struct PassTimes {
  double clear = 0, fill = 0, sort = 0, connect = 0, solve = 0, compose = 0;
};

// A link target per direction (left, right, up, down: columns -1/+1, rows -1/+1) into the
// sorted fragments; kNoNeighbour where the fragment has none.
constexpr std::uint32_t kNoNeighbour = 0xFFFFFFFFu;
using NeighbourLinks = std::array<std::uint32_t, 4>;

}  // namespace flowlens::render
