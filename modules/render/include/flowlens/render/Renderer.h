#pragma once
// The FlowLens renderer on one OpenGL 4.5 core context: opaque shading, and the illustration
// buffer of thesis chapter 7 (every surface fragment of every pixel, sorted by depth).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "flowlens/render/Camera.h"
#include "flowlens/render/GlContext.h"
#include "flowlens/render/Scene.h"

namespace flowlens::render {

enum class OpaqueStyle { Phong, Gooch };

// One surface fragment as the illustration buffer holds it.
struct Fragment {
  float depthMm = 0.0f;         // view-space depth (distance along the view axis), mm
  glm::vec3 normalView{0.0f};   // unit normal in view space (as interpolated, not flipped)
  std::uint32_t mesh = 0;       // index into Scene::meshes
  std::uint32_t primitive = 0;  // triangle index within the mesh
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

class Renderer {
 public:
  // Loads the GL functions through `context` (which must stay alive and current) and builds the
  // shaders. Throws RenderError.
  explicit Renderer(GlContext& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  std::string glDescription() const;  // GL_VERSION and GL_RENDERER
  std::size_t maxStorageBlockBytes() const;

  RgbaImage renderOpaque(const Scene& scene, const Camera& camera, int width, int height,
                         OpaqueStyle style, const glm::vec3& background = glm::vec3(1.0f));

  // Fill (linked lists with an atomic counter and head exchange) and sort/compaction. The fill
  // starts with room for `initialCapacity` fragments (0: 4 per pixel); when the counter shows
  // more, the buffer is resized and the frame filled again. Throws RenderError when a pixel has
  // more than 128 layers or the fragments exceed the storage-block limit.
  FragmentLayers captureFragments(const Scene& scene, const Camera& camera, int width, int height,
                                  std::size_t initialCapacity = 0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flowlens::render
