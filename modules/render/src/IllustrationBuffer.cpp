#include "IllustrationBuffer.h"

#include <algorithm>

#include "BufferBindings.h"
#include "BufferTexture.h"
#include "Cutaways.h"
#include "PassTimer.h"

namespace flowlens::render::detail {
namespace {

// Mirrors shaders/fragment_layout.glsl (std430, 48 bytes).
struct GpuFragment {
  float normalDepth[4];
  float depthGradient[2];
  float facing;
  std::uint32_t mesh, component, primitive, next, cutLine;
};
static_assert(sizeof(GpuFragment) == kFragmentBytes);
// textures_layers.glsl reads a fragment as this many RGBA32UI texels.
constexpr std::size_t kTexelsPerFragment = kFragmentBytes / kTexelBytes;
static_assert(kFragmentBytes % kTexelBytes == 0);

constexpr std::uint32_t kEnd = 0xFFFFFFFFu;
constexpr std::uint32_t kMaxLayers = 128;  // sort.comp.glsl's MAX_LAYERS

}  // namespace

IllustrationPrograms::IllustrationPrograms(const GlFunctions& gl)
    : fill(gl, {{GL_VERTEX_SHADER, "mesh.vert.glsl"}, {GL_FRAGMENT_SHADER, "fill.frag.glsl"}}),
      sort(gl, {{GL_COMPUTE_SHADER, "sort.comp.glsl"}}),
      connect(gl, {{GL_COMPUTE_SHADER, "connect.comp.glsl"}}),
      initialise(gl, {{GL_COMPUTE_SHADER, "initialise.comp.glsl"}}),
      solve(gl, {{GL_COMPUTE_SHADER, "solve.comp.glsl"}}),
      compose(gl, {{GL_COMPUTE_SHADER, "compose.comp.glsl"}}) {}

IllustrationBuffer::IllustrationBuffer(const GlFunctions& gl, const IllustrationPrograms& programs,
                                       BufferPool& pool, int width, int height,
                                       std::size_t storageLimitBytes)
    : gl_(gl),
      programs_(programs),
      pool_(pool),
      width_(width),
      height_(height),
      limitFragments_(std::min(storageLimitBytes / sizeof(GpuFragment),
                               maxBufferTextureTexels(gl) / kTexelsPerFragment)) {}

void IllustrationBuffer::bindLayers() const {
  bind(gl_, Binding::Counters, counters_);
  bind(gl_, Binding::Heads, heads_);
  bind(gl_, Binding::Unsorted, unsorted_);
  bind(gl_, Binding::Sorted, sorted_);
  bind(gl_, Binding::PixelFirst, first_);
  bind(gl_, Binding::PixelCount, count_);
  bind(gl_, Binding::Neighbours, neighbours_);
}

int IllustrationBuffer::build(const Scene& scene, const GpuScene& meshes, const Camera& camera,
                              std::size_t initialCapacity, PassTimes& times) {
  const std::size_t pixels = std::size_t(width_) * height_;
  // By default room for 4 layers per pixel, or what the last frame's buffer had.
  capacity_ = initialCapacity ? initialCapacity
                              : std::max(4 * pixels, pool_.size("unsorted") / sizeof(GpuFragment));
  capacity_ = std::min(capacity_, limitFragments_);
  counters_ = makeBuffer("counters", 3 * sizeof(std::uint32_t));
  heads_ = makeBuffer("heads", pixels * sizeof(std::uint32_t));
  first_ = makeBuffer("first", pixels * sizeof(std::uint32_t));
  count_ = makeBuffer("count", pixels * sizeof(std::uint32_t));
  std::uint32_t counts[3] = {0, 0, 0};
  int passes = 0;
  const auto& fill = programs_.fill;
  for (;;) {
    ++passes;
    {
      PassTimer timer(gl_, times.clear);
      unsorted_ = makeBuffer("unsorted", capacity_ * sizeof(GpuFragment));
      const std::uint32_t zero = 0, end = kEnd;
      gl_.ClearNamedBufferData(counters_, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
      gl_.ClearNamedBufferData(heads_, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &end);
    }
    PassTimer timer(gl_, times.fill);
    gl_.Disable(GL_DEPTH_TEST);  // every layer, not only the nearest
    gl_.Disable(GL_CULL_FACE);
    gl_.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl_.DepthMask(GL_FALSE);
    fill.use();
    fill.set("viewMatrix", camera.view());
    fill.set("projectionMatrix", camera.projection(float(width_) / float(height_),
                                                   scene.radiusAround(camera.targetLps)));
    fill.set("imageWidth", width_);
    fill.set("imageHeight", height_);
    fill.set("capacity", static_cast<unsigned>(capacity_));
    bindLayers();
    setCutaways(fill, scene);
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      fill.set("meshId", static_cast<unsigned>(m));
      setMeshCuttable(fill, scene.meshes[m]);
      meshes.draw(m);
    }
    gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    gl_.GetNamedBufferSubData(counters_, 0, sizeof counts, counts);
    gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl_.DepthMask(GL_TRUE);
    if (counts[0] <= capacity_) break;
    if (counts[0] > limitFragments_)
      throw RenderError("the illustration buffer needs " + std::to_string(counts[0]) +
                        " fragments, more than the " + std::to_string(limitFragments_) +
                        " one storage block and one buffer texture hold: render a smaller image");
    capacity_ = counts[0];
  }
  total_ = counts[0];
  PassTimer timer(gl_, times.sort);
  sorted_ = makeBuffer("sorted", total_ * sizeof(GpuFragment));
  const auto& sort = programs_.sort;
  sort.use();
  sort.set("imageWidth", width_);
  sort.set("imageHeight", height_);
  bindLayers();
  gl_.DispatchCompute(pixelGroups(width_), pixelGroups(height_), 1);
  gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  gl_.GetNamedBufferSubData(counters_, 0, sizeof counts, counts);
  if (counts[2] > kMaxLayers)
    throw RenderError("a pixel has " + std::to_string(counts[2]) +
                      " surface layers; the illustration buffer sorts at most " +
                      std::to_string(kMaxLayers));
  return passes;
}

void IllustrationBuffer::reserveLayers(std::size_t fragments) {
  const std::size_t pixels = std::size_t(width_) * height_;
  total_ = capacity_ = fragments;
  first_ = makeBuffer("first", pixels * sizeof(std::uint32_t));
  count_ = makeBuffer("count", pixels * sizeof(std::uint32_t));
  sorted_ = makeBuffer("sorted", total_ * sizeof(GpuFragment));
  neighbours_ = makeBuffer("neighbours", total_ * 4 * sizeof(std::uint32_t));
}

void IllustrationBuffer::connect(float sceneRadius, const TransparencyParameters& p,
                                 PassTimes& times) {
  PassTimer timer(gl_, times.connect);
  neighbours_ = makeBuffer("neighbours", total_ * 4 * sizeof(std::uint32_t));
  const auto& c = programs_.connect;
  c.use();
  const BufferTexture fragments(gl_, sorted_, GL_RGBA32UI, kTexelsPerFragment * total_);
  fragments.bindTo(TextureUnit::Sorted);
  // The fragments as the sort or the cutaway objective's removal left them.
  gl_.MemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  c.set("imageWidth", width_);
  c.set("imageHeight", height_);
  c.set("sceneRadius", sceneRadius);
  c.set("weightDepth", p.weightDepth);
  c.set("weightNormal", p.weightNormal);
  bindLayers();
  gl_.DispatchCompute(pixelGroups(width_), pixelGroups(height_), 1);
  gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

void IllustrationBuffer::initialiseAndSolve(const TransparencyParameters& p, PassTimes& times) {
  {
    PassTimer timer(gl_, times.connect);  // the thesis counts initial and boundary conditions here
    fields_[0] = makeBuffer("fields0", total_ * 4 * sizeof(float));
    fields_[1] = makeBuffer("fields1", total_ * 4 * sizeof(float));
    const auto& init = programs_.initialise;
    init.use();
    init.set("imageWidth", width_);
    init.set("imageHeight", height_);
    init.set("style", static_cast<int>(p.style));
    init.set("alphaInit", p.alphaInitialisation == AlphaInitialisation::LayerAdaptive ? 1 : 0);
    init.set("s", p.s);
    init.set("normalVariationGain", p.normalVariationGain);
    bindLayers();
    bind(gl_, Binding::Fields, fields_[0]);
    gl_.DispatchCompute(pixelGroups(width_), pixelGroups(height_), 1);
    gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    currentFields_ = 0;
  }
  if (p.style != TransparencyStyle::Smart) return;
  PassTimer timer(gl_, times.solve);
  const auto& solve = programs_.solve;
  solve.use();
  solve.set("fragmentTotal", static_cast<unsigned>(total_));
  solve.set("lambdaAlpha", p.lambdaAlpha);
  solve.set("lambdaBeta", p.lambdaBeta);
  solve.set("lambdaGamma", p.lambdaGamma);
  const BufferTexture fields[2] = {{gl_, fields_[0], GL_RGBA32F, total_},
                                   {gl_, fields_[1], GL_RGBA32F, total_}};
  const BufferTexture links(gl_, neighbours_, GL_RGBA32UI, total_);
  links.bindTo(TextureUnit::Neighbours);
  gl_.MemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);  // the links and initial fields, as written
  for (int k = 0; k < p.iterations; ++k) {
    fields[currentFields_].bindTo(TextureUnit::Fields);
    bind(gl_, Binding::FieldsNext, fields_[1 - currentFields_]);
    gl_.DispatchCompute(fragmentGroups(total_, 64), 1, 1);
    gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    currentFields_ = 1 - currentFields_;
  }
}

std::vector<glm::vec3> IllustrationBuffer::compose(const TransparencyParameters& p,
                                                   const std::vector<glm::vec3>& meshColours,
                                                   const glm::vec3& background, PassTimes& times) {
  PassTimer timer(gl_, times.compose);
  const std::size_t pixels = std::size_t(width_) * height_;
  std::vector<glm::vec4> colours(std::max<std::size_t>(meshColours.size(), 1), glm::vec4(1.0f));
  for (std::size_t m = 0; m < meshColours.size(); ++m) colours[m] = glm::vec4(meshColours[m], 1);
  meshColours_ = makeBuffer("meshColours", colours.size() * sizeof(glm::vec4));
  gl_.NamedBufferSubData(
      meshColours_, 0, static_cast<GLsizeiptr>(colours.size() * sizeof(glm::vec4)), colours.data());
  colours_ = makeBuffer("colours", pixels * sizeof(glm::vec4));
  const auto& c = programs_.compose;
  c.use();
  c.set("imageWidth", width_);
  c.set("imageHeight", height_);
  c.set("profile", static_cast<int>(p.profile));
  c.set("profileP", p.p);
  c.set("background", background);
  bindLayers();
  bind(gl_, Binding::Fields, fields_[currentFields_]);
  bind(gl_, Binding::MeshColours, meshColours_);
  bind(gl_, Binding::Colours, colours_);
  gl_.DispatchCompute(pixelGroups(width_), pixelGroups(height_), 1);
  gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<glm::vec4> out(pixels);
  gl_.GetNamedBufferSubData(colours_, 0, static_cast<GLsizeiptr>(pixels * sizeof(glm::vec4)),
                            out.data());
  std::vector<glm::vec3> rgb(pixels);
  for (std::size_t i = 0; i < pixels; ++i) rgb[i] = glm::vec3(out[i]);
  return rgb;
}

FragmentLayers IllustrationBuffer::readLayers() const {
  const std::size_t pixels = std::size_t(width_) * height_;
  FragmentLayers out;
  out.width = width_;
  out.height = height_;
  out.capacityUsed = capacity_;
  out.first.resize(pixels);
  out.count.resize(pixels);
  gl_.GetNamedBufferSubData(first_, 0, static_cast<GLsizeiptr>(pixels * 4), out.first.data());
  gl_.GetNamedBufferSubData(count_, 0, static_cast<GLsizeiptr>(pixels * 4), out.count.data());
  std::vector<GpuFragment> raw(total_);
  if (total_ > 0)
    gl_.GetNamedBufferSubData(sorted_, 0, static_cast<GLsizeiptr>(total_ * sizeof(GpuFragment)),
                              raw.data());
  out.fragments.resize(total_);
  for (std::size_t i = 0; i < total_; ++i) {
    const auto& g = raw[i];
    out.fragments[i] = {g.normalDepth[3],
                        glm::vec3(g.normalDepth[0], g.normalDepth[1], g.normalDepth[2]),
                        glm::vec2(g.depthGradient[0], g.depthGradient[1]),
                        g.facing,
                        g.mesh,
                        g.component,
                        g.primitive,
                        g.cutLine != 0};
  }
  return out;
}

std::vector<NeighbourLinks> IllustrationBuffer::readNeighbours() const {
  std::vector<NeighbourLinks> out(total_);
  if (total_ > 0)
    gl_.GetNamedBufferSubData(neighbours_, 0, static_cast<GLsizeiptr>(total_ * 16), out.data());
  return out;
}

std::vector<glm::vec3> IllustrationBuffer::readFields() const {
  std::vector<glm::vec4> raw(total_);
  if (total_ > 0)
    gl_.GetNamedBufferSubData(fields_[currentFields_], 0, static_cast<GLsizeiptr>(total_ * 16),
                              raw.data());
  std::vector<glm::vec3> out(total_);
  for (std::size_t i = 0; i < total_; ++i) out[i] = glm::vec3(raw[i]);
  return out;
}

}  // namespace flowlens::render::detail
