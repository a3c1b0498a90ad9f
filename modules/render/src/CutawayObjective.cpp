#include "CutawayObjective.h"

#include <algorithm>

#include "BufferBindings.h"
#include "Cutaways.h"
#include "PassTimer.h"

namespace flowlens::render::detail {
namespace {

// The flow pass's per-fragment scalar in the pool, which carries the interest here.
constexpr const char* kInterestRole = "licScalar";

// A buffer of its own holding `bytes` of `source` from its start.
GLuint copyOf(const GlFunctions& gl, GLuint source, std::size_t bytes) {
  GLuint copy = 0;
  gl.CreateBuffers(1, &copy);
  const auto size = static_cast<GLsizeiptr>(std::max<std::size_t>(bytes, 16));
  gl.NamedBufferData(copy, size, nullptr, GL_STATIC_COPY);
  if (bytes > 0) gl.CopyNamedBufferSubData(source, copy, 0, 0, static_cast<GLsizeiptr>(bytes));
  return copy;
}

}  // namespace

ObjectivePrograms::ObjectivePrograms(const GlFunctions& gl)
    : remove(gl, {{GL_COMPUTE_SHADER, "cutaway_remove.comp.glsl"}}),
      objective(gl, {{GL_COMPUTE_SHADER, "cutaway_objective.comp.glsl"}}),
      sum(gl, {{GL_COMPUTE_SHADER, "sum_partials.comp.glsl"}}) {}

CapturedLayers::CapturedLayers(const GlFunctions& gl, BufferPool& pool,
                               const IllustrationBuffer& buffer, const Scene& scene)
    : gl_(gl), fragments_(buffer.fragmentCount()) {
  gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);  // the copies read what shaders wrote
  const std::size_t pixelBytes = std::size_t(buffer.width()) * buffer.height() * 4;
  sorted_ = copyOf(gl, buffer.sortedFragments(), fragments_ * kFragmentBytes);
  first_ = copyOf(gl, buffer.pixelFirst(), pixelBytes);
  count_ = copyOf(gl, buffer.pixelCount(), pixelBytes);
  interest_ = copyOf(gl, pool.get(kInterestRole, fragments_ * 4), fragments_ * 4);
  std::vector<std::uint32_t> cuttable;
  for (const auto& m : scene.meshes) cuttable.push_back(m.cuttable ? 1u : 0u);
  gl.CreateBuffers(1, &cuttable_);
  cuttable.resize(std::max<std::size_t>(cuttable.size(), 4), 0u);
  gl.NamedBufferData(cuttable_, static_cast<GLsizeiptr>(cuttable.size() * 4), cuttable.data(),
                     GL_STATIC_DRAW);
}

CapturedLayers::~CapturedLayers() {
  for (GLuint b : {sorted_, first_, count_, interest_, cuttable_}) gl_.DeleteBuffers(1, &b);
}

void CapturedLayers::removeInto(const ObjectivePrograms& programs, BufferPool& pool,
                                IllustrationBuffer& buffer, const std::vector<Cutaway>& cutaways,
                                const LicView& view) const {
  buffer.reserveLayers(fragments_);
  const auto& r = programs.remove;
  useWithView(r, view);
  setCutawayShapes(r, cutaways);
  buffer.bindLayers();
  bind(gl_, Binding::LicScalar, pool.get(kInterestRole, fragments_ * 4));
  bind(gl_, Binding::UncutFragments, sorted_);
  bind(gl_, Binding::UncutFirst, first_);
  bind(gl_, Binding::UncutCount, count_);
  bind(gl_, Binding::UncutInterest, interest_);
  bind(gl_, Binding::MeshCuttable, cuttable_);
  gl_.DispatchCompute(pixelGroups(view.width), pixelGroups(view.height), 1);
  gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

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
  bind(gl, Binding::LicScalar, pool.get(kInterestRole, 0));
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
