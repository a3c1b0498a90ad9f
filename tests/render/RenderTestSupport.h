#pragma once
// Shared by the render tests: one headless context and renderer per test program, and a CPU
// ray cast of the same triangles through the same camera.

#include <vector>

#include "flowlens/render/Renderer.h"

namespace flowlens::render::test {

// The EGL context and renderer, created on first use.
Renderer& sharedRenderer();

struct RayHits {
  std::vector<float> depthsMm;  // view-space depths of every triangle hit, ascending
  bool ambiguous = false;       // the ray passes within 1e-4 (barycentric) of an edge
};

// The ray through the centre of pixel (x, y) (row 0 at the top) of a width x height image,
// against every triangle of the scene: what rasterisation at the pixel centre should produce.
RayHits castRay(const Scene& scene, const Camera& camera, int width, int height, int x, int y);

}  // namespace flowlens::render::test
