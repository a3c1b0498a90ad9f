#pragma once
// Shared by the render tests: one headless context and renderer per test program, and a CPU
// ray cast of the same triangles through the same camera.

#include <cstdint>
#include <vector>

#include "flowlens/render/Renderer.h"

namespace flowlens::render::test {

// The EGL context and renderer, created on first use.
Renderer& sharedRenderer();

// One triangle crossed by a pixel's ray, with what the illustration buffer's fill pass should
// store for it (the CPU reference of render::Fragment).
struct RayHit {
  float depthMm = 0.0f;        // view-space depth of the hit, mm
  glm::vec3 normalView{0.0f};  // the vertex normals interpolated at the hit (barycentric),
                               // normalised, in view space; not turned towards the eye
  float facing = 0.0f;         // |n . v|, v the unit direction from the hit to the eye
  // d depth / d column, d depth / d row (rows run down), mm per pixel, of the triangle's plane:
  // the central difference over the pixel's neighbours (the gradient at the pixel centre to
  // second order), and the forward difference across the pixel's 2 x 2 quad (columns 2i, 2i + 1;
  // the two rows of a GL quad, counted from the image's bottom edge), which is exactly what
  // fine dFdx, dFdy of a depth interpolated perspective-correctly give at the pixel.
  glm::vec2 depthGradient{0.0f};
  glm::vec2 quadDepthGradient{0.0f};
  std::uint32_t mesh = 0;      // index into Scene::meshes
  std::uint32_t triangle = 0;  // index into the mesh's triangles
};

struct RayHits {
  std::vector<float> depthsMm;  // view-space depths of every triangle hit, ascending
  std::vector<RayHit> hits;     // the same hits in the same order (equal depths: by mesh, then
                                // triangle, as the renderer sorts them)
  bool ambiguous = false;       // the ray passes within 1e-4 (barycentric) of an edge
};

// The ray through the centre of pixel (x, y) (row 0 at the top) of a width x height image,
// against every triangle of the scene: what rasterisation at the pixel centre should produce.
RayHits castRay(const Scene& scene, const Camera& camera, int width, int height, int x, int y);

}  // namespace flowlens::render::test
