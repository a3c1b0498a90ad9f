#include "flowlens/render/Renderer.h"

#include <algorithm>
#include <optional>

#include "GlFunctions.h"
#include "GpuScene.h"
#include "ShaderProgram.h"

namespace flowlens::render {

using detail::ShaderProgram;

namespace {

// Mirrors shaders/fragment_layout.glsl (std430, 32 bytes).
struct GpuFragment {
  float normalDepth[4];
  std::uint32_t mesh, next, primitive, unused;
};
static_assert(sizeof(GpuFragment) == 32);

constexpr std::uint32_t kEnd = 0xFFFFFFFFu;
constexpr std::uint32_t kMaxLayers = 128;  // sort.comp.glsl's MAX_LAYERS

float sceneRadius(const Scene& scene, const Camera& camera) {
  const auto [low, high] = scene.bounds();
  const glm::vec3 centre = 0.5f * (low + high);
  return 0.5f * glm::length(high - low) + glm::length(centre - camera.targetLps);
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(GlContext& c)
      : context(c),
        gl([&c](const char* name) { return c.procAddress(name); }),
        opaque(gl,
               {{GL_VERTEX_SHADER, "mesh.vert.glsl"}, {GL_FRAGMENT_SHADER, "opaque.frag.glsl"}}),
        fill(gl, {{GL_VERTEX_SHADER, "mesh.vert.glsl"}, {GL_FRAGMENT_SHADER, "fill.frag.glsl"}}),
        sort(gl, {{GL_COMPUTE_SHADER, "sort.comp.glsl"}}) {}

  GLuint buffer(std::size_t bytes) const {
    GLuint b = 0;
    gl.CreateBuffers(1, &b);
    gl.NamedBufferData(b, static_cast<GLsizeiptr>(std::max<std::size_t>(bytes, 16)), nullptr,
                       GL_DYNAMIC_COPY);
    return b;
  }

  void setCamera(const ShaderProgram& p, const Scene& scene, const Camera& camera, int w,
                 int h) const {
    p.set("viewMatrix", camera.view());
    p.set("projectionMatrix", camera.projection(float(w) / float(h), sceneRadius(scene, camera)));
  }

  GlContext& context;
  detail::GlFunctions gl;
  ShaderProgram opaque, fill, sort;
};

Renderer::Renderer(GlContext& context) : impl_(std::make_unique<Impl>(context)) {}
Renderer::~Renderer() = default;

std::string Renderer::glDescription() const {
  const auto text = [&](GLenum e) {
    const GLubyte* s = impl_->gl.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return text(GL_VERSION) + " | " + text(GL_RENDERER);
}

std::size_t Renderer::maxStorageBlockBytes() const {
  GLint64 bytes = 0;
  impl_->gl.GetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &bytes);
  return static_cast<std::size_t>(bytes);
}

RgbaImage Renderer::renderOpaque(const Scene& scene, const Camera& camera, int width, int height,
                                 OpaqueStyle style, const glm::vec3& background) {
  auto& gl = impl_->gl;
  impl_->context.makeCurrent();
  detail::OffscreenTarget target(gl, width, height);
  const detail::GpuScene meshes(gl, scene);
  target.bind();
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.ClearColor(background.r, background.g, background.b, 1.0f);
  gl.ClearDepth(1.0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const auto& p = impl_->opaque;
  p.use();
  impl_->setCamera(p, scene, camera, width, height);
  p.set("style", style == OpaqueStyle::Phong ? 0 : 1);
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    p.set("baseColour", scene.meshes[m].colour);
    meshes.draw(m);
  }
  gl.Finish();
  return target.read();
}

FragmentLayers Renderer::captureFragments(const Scene& scene, const Camera& camera, int width,
                                          int height, std::size_t initialCapacity) {
  auto& gl = impl_->gl;
  impl_->context.makeCurrent();
  detail::OffscreenTarget target(gl, width, height);
  const detail::GpuScene meshes(gl, scene);
  const std::size_t pixels = std::size_t(width) * height;
  const std::size_t limit = maxStorageBlockBytes() / sizeof(GpuFragment);
  std::size_t capacity = std::min(initialCapacity ? initialCapacity : 4 * pixels, limit);
  FragmentLayers out;
  out.width = width;
  out.height = height;
  const GLuint counters = impl_->buffer(3 * sizeof(std::uint32_t));
  const GLuint heads = impl_->buffer(pixels * sizeof(std::uint32_t));
  GLuint fragments = 0;
  std::uint32_t counts[3] = {0, 0, 0};
  // Fill until everything fitted (at most twice: the second pass knows the exact count).
  for (;;) {
    ++out.fillPasses;
    if (fragments) gl.DeleteBuffers(1, &fragments);
    fragments = impl_->buffer(capacity * sizeof(GpuFragment));
    const std::uint32_t zero = 0, end = kEnd;
    gl.ClearNamedBufferData(counters, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    gl.ClearNamedBufferData(heads, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &end);
    target.bind();
    gl.Disable(GL_DEPTH_TEST);  // every layer, not only the nearest
    gl.Disable(GL_CULL_FACE);
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.DepthMask(GL_FALSE);
    const auto& p = impl_->fill;
    p.use();
    impl_->setCamera(p, scene, camera, width, height);
    p.set("imageWidth", width);
    p.set("imageHeight", height);
    p.set("capacity", static_cast<unsigned>(capacity));
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, counters);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, heads);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, fragments);
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      p.set("meshId", static_cast<unsigned>(m));
      meshes.draw(m);
    }
    gl.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    gl.GetNamedBufferSubData(counters, 0, sizeof counts, counts);
    if (counts[0] <= capacity) break;
    if (counts[0] > limit)
      throw RenderError("the illustration buffer needs " + std::to_string(counts[0]) +
                        " fragments, more than the " + std::to_string(limit) +
                        " one storage block holds: render a smaller image");
    capacity = counts[0];
  }
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_TRUE);
  out.capacityUsed = capacity;
  const std::size_t total = counts[0];
  const GLuint sorted = impl_->buffer(total * sizeof(GpuFragment));
  const GLuint first = impl_->buffer(pixels * sizeof(std::uint32_t));
  const GLuint count = impl_->buffer(pixels * sizeof(std::uint32_t));
  const auto& s = impl_->sort;
  s.use();
  s.set("imageWidth", width);
  s.set("imageHeight", height);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, sorted);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, first);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, count);
  gl.DispatchCompute(static_cast<GLuint>((width + 7) / 8), static_cast<GLuint>((height + 7) / 8),
                     1);
  gl.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  gl.GetNamedBufferSubData(counters, 0, sizeof counts, counts);
  std::vector<GpuFragment> raw(total);
  out.first.resize(pixels);
  out.count.resize(pixels);
  if (total > 0)
    gl.GetNamedBufferSubData(sorted, 0, static_cast<GLsizeiptr>(total * sizeof(GpuFragment)),
                             raw.data());
  gl.GetNamedBufferSubData(first, 0, static_cast<GLsizeiptr>(pixels * 4), out.first.data());
  gl.GetNamedBufferSubData(count, 0, static_cast<GLsizeiptr>(pixels * 4), out.count.data());
  for (GLuint b : {counters, heads, fragments, sorted, first, count}) gl.DeleteBuffers(1, &b);
  if (counts[2] > kMaxLayers)
    throw RenderError("a pixel has " + std::to_string(counts[2]) +
                      " surface layers; the illustration buffer sorts at most " +
                      std::to_string(kMaxLayers));
  out.fragments.resize(total);
  for (std::size_t i = 0; i < total; ++i) {
    const auto& g = raw[i];
    out.fragments[i] = {g.normalDepth[3],
                        glm::vec3(g.normalDepth[0], g.normalDepth[1], g.normalDepth[2]), g.mesh,
                        g.primitive};
  }
  return out;
}

std::pair<glm::vec3, glm::vec3> Scene::bounds() const {
  bool any = false;
  glm::vec3 low(0.0f), high(0.0f);
  for (const auto& m : meshes) {
    for (const auto& p : m.mesh.pointsLps) {
      const glm::vec3 v(p[0], p[1], p[2]);
      low = any ? glm::min(low, v) : v;
      high = any ? glm::max(high, v) : v;
      any = true;
    }
  }
  if (!any) return {glm::vec3(-0.5f), glm::vec3(0.5f)};
  return {low, high};
}

}  // namespace flowlens::render
