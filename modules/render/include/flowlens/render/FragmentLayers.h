#pragma once
// The illustration buffer's contents as read back: every surface fragment of every pixel,
// sorted front to back (thesis chapter 7).

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace flowlens::render {

// One surface fragment as the illustration buffer holds it.
struct Fragment {
  float depthMm = 0.0f;           // view-space depth (distance along the view axis), mm
  glm::vec3 normalView{0.0f};     // unit normal in view space (as interpolated, not flipped)
  glm::vec2 depthGradient{0.0f};  // d depth / d column, d depth / d row (rows down), mm/pixel
  float facing = 0.0f;            // |n . v|, v the unit direction to the eye
  std::uint32_t mesh = 0;         // index into Scene::meshes
  std::uint32_t component = 0;    // connected component, numbered over all meshes
  std::uint32_t primitive = 0;    // triangle index within the mesh
  bool onCutLine = false;         // within the scene's cut line width outside a cutaway
};

// The sorted illustration buffer read back: the fragments of pixel p = y * width + x (row 0 at
// the top) are fragments[first[p]] .. fragments[first[p] + count[p] - 1], front to back.
struct FragmentLayers {
  int width = 0, height = 0;
  std::vector<std::uint32_t> first, count;
  std::vector<Fragment> fragments;
  int fillPasses = 0;            // 2 when the first fill overflowed and the frame was repeated
  std::size_t capacityUsed = 0;  // fragments the buffer had room for in the last pass
};

}  // namespace flowlens::render
