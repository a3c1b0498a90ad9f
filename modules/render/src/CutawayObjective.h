#pragma once
// Internal: the cutaway objective's passes. Its layers are captured once per scene, camera and
// size (the fill, sort and interest passes), and each evaluation removes from them what its
// cutaways cut (shaders/cutaway_remove.comp.glsl) before the transparency is solved and the
// image term (shaders/cutaway_objective.comp.glsl and its reduction) is summed.

#include <vector>

#include "BufferPool.h"
#include "IllustrationBuffer.h"
#include "LicTexture.h"
#include "ShaderProgram.h"
#include "flowlens/render/Renderer.h"

namespace flowlens::render::detail {

struct ObjectivePrograms {
  explicit ObjectivePrograms(const GlFunctions& gl);
  ShaderProgram remove, objective, sum;
};

// A copy of a built buffer's layers and of the interest the flow pass put in licScalar, and
// which of the scene's meshes a cutaway may cut; owned, so other frames on the shared pool
// leave it alone.
class CapturedLayers {
 public:
  CapturedLayers(const GlFunctions& gl, BufferPool& pool, const IllustrationBuffer& buffer,
                 const Scene& scene);
  ~CapturedLayers();
  CapturedLayers(const CapturedLayers&) = delete;
  CapturedLayers& operator=(const CapturedLayers&) = delete;
  // `buffer`'s layers, and licScalar, made of the captured ones less the fragments of
  // cuttable meshes inside `cutaways` (RenderError as the renderer's cutaways).
  void removeInto(const ObjectivePrograms& programs, BufferPool& pool, IllustrationBuffer& buffer,
                  const std::vector<Cutaway>& cutaways, const LicView& view) const;

 private:
  const GlFunctions& gl_;
  std::size_t fragments_ = 0;
  GLuint sorted_ = 0, first_ = 0, count_ = 0, interest_ = 0, cuttable_ = 0;
};

// (1/pixels) sum of positiveWeight A_pos - A_neg, reduced on the GPU; one float read back.
double objectiveImageTerm(const GlFunctions& gl, const ObjectivePrograms& programs,
                          BufferPool& pool, const IllustrationBuffer& buffer,
                          const ObjectiveParameters& parameters);

}  // namespace flowlens::render::detail
