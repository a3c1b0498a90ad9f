#pragma once
// Internal: the LIC passes (shaders/lic_*.comp.glsl) on an illustration buffer that has been
// built and connected, and whose smart-transparency fields hold beta: the scene's surfaces with
// their vectors and scalars in storage buffers, the flow, the noise, the diffusion and the
// compositing.

#include <vector>

#include "BufferPool.h"
#include "GlFunctions.h"
#include "IllustrationBuffer.h"
#include "ShaderProgram.h"
#include "flowlens/render/Camera.h"
#include "flowlens/render/Lic.h"

namespace flowlens::render::detail {

struct LicPrograms {
  explicit LicPrograms(const GlFunctions& gl);
  ShaderProgram flow, noisePoints, noise, flux, update, contrast, compose;
};

// The camera's matrices for one image size, as the passes need them.
struct LicView {
  glm::mat4 view, projection;
  int width = 0, height = 0;
  bool operator==(const LicView&) const = default;
};
LicView licView(const Scene& scene, const Camera& camera, int width, int height);
// Makes `program` current with the uniforms of lic_common.glsl and the view's inverse.
void useWithView(const ShaderProgram& program, const LicView& view);

class LicTexture {
 public:
  LicTexture(const GlFunctions& gl, const LicPrograms& programs, BufferPool& pool)
      : gl_(gl), programs_(programs), pool_(pool) {}

  // Every mesh's points, scalars, vectors and triangles into storage buffers (RenderError when a
  // mesh's vectors or scalars are neither absent nor one per point).
  // `interest`: each mesh's interest in place of its scalars (the cutaway objective).
  void uploadSurfaces(const Scene& scene, bool interest = false);
  void computeFlow(const IllustrationBuffer& buffer, const LicView& view, PassTimes& times);
  // Where each fragment samples the noise, from the view and p's spot size and density.
  void placeNoise(const IllustrationBuffer& buffer, const LicView& view, const LicParameters& p,
                  PassTimes& times);
  // The noise at p's phase. renewal 1: rho = the noise; below 1, the noise is mixed into rho by
  // that weight.
  void seedNoise(const IllustrationBuffer& buffer, const LicParameters& p, float renewal,
                 PassTimes& times);
  void diffuse(const IllustrationBuffer& buffer, int iterations, float timeStep, PassTimes& times);
  std::vector<glm::vec3> compose(const IllustrationBuffer& buffer, const LicParameters& p,
                                 float lambdaBeta, const std::vector<glm::vec3>& meshColours,
                                 const glm::vec3& background, PassTimes& times);
  LicFragments read(const IllustrationBuffer& buffer) const;

 private:
  void bindSurfaces() const;
  // rms(rho^0) / rms(rho) over the buffer's fragments (1 when rho is all zero).
  float contrastScale(const IllustrationBuffer& buffer);
  const GlFunctions& gl_;
  const LicPrograms& programs_;
  BufferPool& pool_;
  GLuint vertices_ = 0, vectors_ = 0, triangles_ = 0, meshes_ = 0;
};

}  // namespace flowlens::render::detail
