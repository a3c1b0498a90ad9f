#pragma once
// Internal: the cutaway objective's image term (shaders/cutaway_objective.comp.glsl and its
// reduction) on an illustration buffer whose transparency is solved and whose flow pass has put
// each fragment's interest in licScalar.

#include "BufferPool.h"
#include "IllustrationBuffer.h"
#include "ShaderProgram.h"
#include "flowlens/render/Renderer.h"

namespace flowlens::render::detail {

struct ObjectivePrograms {
  explicit ObjectivePrograms(const GlFunctions& gl);
  ShaderProgram objective, sum;
};

// (1/pixels) sum of positiveWeight A_pos - A_neg, reduced on the GPU; one float read back.
double objectiveImageTerm(const GlFunctions& gl, const ObjectivePrograms& programs,
                          BufferPool& pool, const IllustrationBuffer& buffer,
                          const ObjectiveParameters& parameters);

}  // namespace flowlens::render::detail
