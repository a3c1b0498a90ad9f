#pragma once
// The FlowLens renderer on one OpenGL 4.5 core context: opaque shading, the illustration buffer
// of thesis chapter 7 (every surface fragment of every pixel, sorted, linked to its surface
// neighbours), and on it the transparency styles of chapter 8 and the flow texture of
// chapter 9.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "flowlens/render/Camera.h"
#include "flowlens/render/FragmentLayers.h"
#include "flowlens/render/GlContext.h"
#include "flowlens/render/Lic.h"
#include "flowlens/render/Scene.h"
#include "flowlens/render/Transparency.h"

namespace flowlens::render {

enum class OpaqueStyle { Phong, Gooch };

// A transparent rendering: the image, its colours before 8-bit rounding, and, when asked for,
// the buffer behind it (fragments, links, and alpha, beta, gamma after the diffusion).
struct TransparentRendering {
  RgbaImage image;
  std::vector<glm::vec3> colour;  // per pixel, linear 0..1
  FragmentLayers layers;
  std::vector<NeighbourLinks> neighbours;  // per fragment of `layers`
  std::vector<glm::vec3> fields;           // per fragment: alpha, beta, gamma (before profile)
  std::size_t fragmentCount = 0;
  PassTimes times;
};

// The radius r of the scene's bounding sphere (mm), which normalises eps_z (Eq. 12).
float boundingRadius(const Scene& scene);

// What the cutaway objective (thesis Eq. 1) is rendered with.
struct ObjectiveParameters {
  TransparencyParameters transparency;  // the style and parameters the user sees the scene in
  bool opaque = false;                  // the nearest surface alone, fully opaque, instead
  float positiveWeight = 1.0f;          // alpha of Eq. 1 (Table 2)
};

class Renderer;

// The cutaway objective of one scene, camera and image size for many sets of cutaways, as a
// search evaluates it: the surfaces' layers through the scene's own cutaways and each
// fragment's interest are made once, and an evaluation removes from them what its cutaways cut
// and solves the transparency again. Made by Renderer::prepareCutawayObjective; it must not
// outlive that renderer.
class PreparedObjective {
 public:
  ~PreparedObjective();
  PreparedObjective(PreparedObjective&&) noexcept;
  // Not assignable: the buffers it holds must be released with its renderer's context current.
  PreparedObjective& operator=(PreparedObjective&&) = delete;
  // Renderer::cutawayObjective of the scene with `cutaways` added to its own. Throws RenderError
  // for a cutaway out of range or more than kMaxCutaways with the scene's own.
  double imageTerm(const std::vector<Cutaway>& cutaways);

 private:
  friend class Renderer;
  struct Impl;
  explicit PreparedObjective(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class Renderer {
 public:
  // Loads the GL functions through `context` (which must stay alive) and builds the shaders.
  // Throws RenderError.
  explicit Renderer(GlContext& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  std::string glDescription() const;  // GL_VERSION and GL_RENDERER
  std::size_t maxStorageBlockBytes() const;

  RgbaImage renderOpaque(const Scene& scene, const Camera& camera, int width, int height,
                         OpaqueStyle style, const glm::vec3& background = glm::vec3(1.0f));
  // The same, drawn straight into `framebuffer` (a GL framebuffer name of the context, e.g. a
  // Qt widget's) with no read-back: the interactive 3D view.
  void drawOpaqueInto(unsigned framebuffer, const Scene& scene, const Camera& camera, int width,
                      int height, OpaqueStyle style, const glm::vec3& background = glm::vec3(1.0f));

  // Plain alpha blending in drawing order (no sorting, no depth test), every surface with the
  // same opacity: the classic constant-alpha transparency, for comparisons and benchmarks.
  RgbaImage renderAlphaBlended(const Scene& scene, const Camera& camera, int width, int height,
                               float opacity, const glm::vec3& background = glm::vec3(1.0f));

  // Fill (linked lists with an atomic counter and head exchange) and sort/compaction. The fill
  // starts with room for `initialCapacity` fragments (0: 4 per pixel); when the counter shows
  // more, the buffer is resized and the frame filled again. Throws RenderError when a pixel has
  // more than 128 layers or the fragments exceed the storage-block limit.
  FragmentLayers captureFragments(const Scene& scene, const Camera& camera, int width, int height,
                                  std::size_t initialCapacity = 0);

  // Fill, sort, connect, initialise, diffuse and compose (thesis chapters 7 and 8) with the
  // style and parameters given. `readBack` also returns the buffer (for tests and the CPU
  // reference). Throws RenderError as captureFragments does.
  TransparentRendering renderTransparent(const Scene& scene, const Camera& camera, int width,
                                         int height, const TransparencyParameters& parameters,
                                         const glm::vec3& background = glm::vec3(1.0f),
                                         bool readBack = false);

  // The dense flow texture (thesis chapter 9, Lic.h) on every layer, following each mesh's
  // vectorsLps. With `continueLastFrame`, when the last renderLic drew the same surfaces
  // (points, normals, triangles) from the same camera at the same size and no other buffer
  // frame ran since, the texture carries on: the vectors and scalars are read again, fresh
  // noise is mixed in by noiseRenewal when the noise phase changed, and `iterations` more steps
  // refine it (progressive refinement, animation over the cycle). Otherwise it starts from the
  // noise. Throws RenderError as renderTransparent does, and for parameters out of range.
  LicRendering renderLic(const Scene& scene, const Camera& camera, int width, int height,
                         const LicParameters& parameters,
                         const glm::vec3& background = glm::vec3(1.0f), bool readBack = false,
                         bool continueLastFrame = false);

  // The image term of the cutaway objective (thesis Eq. 1 and 3.4.1): the scene, through its
  // cutaways, with each mesh's per-vertex `interest`, composited front to back with the
  // transparency's opacity (or the nearest surface alone when opaque), summed on the GPU:
  // (1/pixels) times the sum over pixels of positiveWeight A_pos - A_neg, where A_pos and A_neg
  // are the composited positive and negative interest. One float is read back. Throws
  // RenderError as renderTransparent does.
  double cutawayObjective(const Scene& scene, const Camera& camera, int width, int height,
                          const ObjectiveParameters& parameters);
  // The same for many sets of cutaways at a fraction of the cost each (see PreparedObjective).
  PreparedObjective prepareCutawayObjective(const Scene& scene, const Camera& camera, int width,
                                            int height, const ObjectiveParameters& parameters);

 private:
  friend class PreparedObjective;
  struct Impl;
  struct Frame;
  struct LicFrame;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flowlens::render
