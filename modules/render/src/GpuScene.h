#pragma once
// Internal: a scene's meshes in GPU buffers (interleaved LPS position and normal, 32-bit
// indices, and per vertex the number of its connected component, counted over all meshes), and
// an offscreen RGBA8 + depth framebuffer of a given size.

#include <vector>

#include "GlFunctions.h"
#include "flowlens/render/Scene.h"

namespace flowlens::render::detail {

class GpuScene {
 public:
  GpuScene(const GlFunctions& gl, const Scene& scene);
  ~GpuScene();
  GpuScene(const GpuScene&) = delete;
  GpuScene& operator=(const GpuScene&) = delete;
  std::size_t size() const { return meshes_.size(); }
  void draw(std::size_t mesh) const;

 private:
  struct Mesh {
    GLuint vertexArray = 0, vertices = 0, indices = 0, components = 0;
    GLsizei indexCount = 0;
  };
  const GlFunctions& gl_;
  std::vector<Mesh> meshes_;
};

class OffscreenTarget {
 public:
  OffscreenTarget(const GlFunctions& gl, int width, int height);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;
  void bind() const;
  RgbaImage read() const;  // rows flipped so that row 0 is the top

 private:
  const GlFunctions& gl_;
  int width_, height_;
  GLuint framebuffer_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace flowlens::render::detail
