#include "CutawayObjective.h"

#include "BufferBindings.h"
#include "PassTimer.h"

namespace flowlens::render::detail {

ObjectivePrograms::ObjectivePrograms(const GlFunctions& gl)
    : objective(gl, {{GL_COMPUTE_SHADER, "cutaway_objective.comp.glsl"}}),
      sum(gl, {{GL_COMPUTE_SHADER, "sum_partials.comp.glsl"}}) {}

double objectiveImageTerm(const GlFunctions& gl, const ObjectivePrograms& programs,
                          BufferPool& pool, const IllustrationBuffer& buffer,
                          const ObjectiveParameters& parameters) {
  const GLuint columns = pixelGroups(buffer.width()), rows = pixelGroups(buffer.height());
  const GLuint groups = columns * rows;
  const GLuint partials = pool.get("objectivePartials", (groups + 1) * sizeof(glm::vec4));
  const auto& o = programs.objective;
  o.use();
  o.set("imageWidth", buffer.width());
  o.set("imageHeight", buffer.height());
  o.set("opaque", parameters.opaque ? 1 : 0);
  o.set("positiveWeight", parameters.positiveWeight);
  o.set("profile", static_cast<int>(parameters.transparency.profile));
  o.set("profileP", parameters.transparency.p);
  buffer.bindLayers();
  bind(gl, Binding::Fields, buffer.fields());
  bind(gl, Binding::LicScalar, pool.get("licScalar", 0));
  bind(gl, Binding::Partials, partials);
  gl.DispatchCompute(columns, rows, 1);
  gl.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  const auto& s = programs.sum;
  s.use();
  s.set("partialCount", groups);
  gl.DispatchCompute(1, 1, 1);
  gl.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  float total = 0.0f;
  gl.GetNamedBufferSubData(partials, static_cast<GLintptr>(groups * sizeof(glm::vec4)),
                           sizeof total, &total);
  return double(total) / (double(buffer.width()) * buffer.height());
}

}  // namespace flowlens::render::detail
