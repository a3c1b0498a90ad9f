#include "flowlens/render/Renderer.h"

#include <algorithm>
#include <cmath>

#include "CutawayObjective.h"
#include "Cutaways.h"
#include "GlFunctions.h"
#include "GpuScene.h"
#include "IllustrationBuffer.h"
#include "LicTexture.h"
#include "ShaderProgram.h"
#include "flowlens/core/ContentHash.h"

namespace flowlens::render {
namespace {

// The largest storage block the context allows, bytes: the illustration buffer's limit.
std::size_t storageBlockBytes(const detail::GlFunctions& gl) {
  GLint64 bytes = 0;
  gl.GetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &bytes);
  return static_cast<std::size_t>(bytes);
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(GlContext& c)
      : context(c),
        gl([&c](const char* name) { return c.procAddress(name); }),
        opaque(gl,
               {{GL_VERTEX_SHADER, "mesh.vert.glsl"}, {GL_FRAGMENT_SHADER, "opaque.frag.glsl"}}),
        illustration(gl),
        licPrograms(gl),
        pool(gl, storageBlockBytes(gl)),
        lic(gl, licPrograms, pool),
        objective(gl) {}
  RgbaImage drawShaded(const Scene& scene, const Camera& camera, int width, int height,
                       OpaqueStyle style, const glm::vec3& background, float opacity);
  // Draws into the framebuffer bound now.
  void drawBound(const Scene& scene, const Camera& camera, int width, int height, OpaqueStyle style,
                 const glm::vec3& background, float opacity);
  GlContext& context;
  detail::GlFunctions gl;
  detail::ShaderProgram opaque;
  detail::IllustrationPrograms illustration;
  detail::LicPrograms licPrograms;
  detail::BufferPool pool;  // storage reused between frames
  detail::LicTexture lic;
  detail::ObjectivePrograms objective;
  std::uint64_t framesBuilt = 0;      // illustration-buffer frames, which share the pool
  std::unique_ptr<LicFrame> lastLic;  // what a continued renderLic carries on from
};

namespace {

RgbaImage toImage(const std::vector<glm::vec3>& colour, int width, int height) {
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(4 * colour.size());
  for (std::size_t i = 0; i < colour.size(); ++i) {
    for (int c = 0; c < 3; ++c)
      image.pixels[4 * i + c] =
          static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(colour[i][c], 0.0f, 1.0f)));
    image.pixels[4 * i + 3] = 255;
  }
  return image;
}

}  // namespace

Renderer::Renderer(GlContext& context) : impl_(std::make_unique<Impl>(context)) {}

// Every query makes the renderer's own context current first: another renderer in the process
// (the workstation's view beside a headless one, a test's fresh renderer) may have left its
// own current, or none.
std::string Renderer::glDescription() const {
  impl_->context.makeCurrent();
  const auto text = [&](GLenum e) {
    const GLubyte* s = impl_->gl.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return text(GL_VERSION) + " | " + text(GL_RENDERER);
}

std::size_t Renderer::maxStorageBlockBytes() const {
  impl_->context.makeCurrent();
  return storageBlockBytes(impl_->gl);
}

RgbaImage Renderer::renderOpaque(const Scene& scene, const Camera& camera, int width, int height,
                                 OpaqueStyle style, const glm::vec3& background) {
  return impl_->drawShaded(scene, camera, width, height, style, background, 1.0f);
}

RgbaImage Renderer::renderAlphaBlended(const Scene& scene, const Camera& camera, int width,
                                       int height, float opacity, const glm::vec3& background) {
  if (!(opacity > 0.0f && opacity <= 1.0f)) throw RenderError("opacity must be in (0, 1]");
  return impl_->drawShaded(scene, camera, width, height, OpaqueStyle::Phong, background, opacity);
}

RgbaImage Renderer::Impl::drawShaded(const Scene& scene, const Camera& camera, int width,
                                     int height, OpaqueStyle style, const glm::vec3& background,
                                     float opacity) {
  context.makeCurrent();
  detail::OffscreenTarget target(gl, width, height);
  target.bind();
  drawBound(scene, camera, width, height, style, background, opacity);
  return target.read();
}

void Renderer::Impl::drawBound(const Scene& scene, const Camera& camera, int width, int height,
                               OpaqueStyle style, const glm::vec3& background, float opacity) {
  const detail::GpuScene meshes(gl, scene);
  gl.Viewport(0, 0, width, height);
  const bool blended = opacity < 1.0f;
  if (blended) {
    gl.Disable(GL_DEPTH_TEST);
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    gl.Enable(GL_DEPTH_TEST);
    gl.Disable(GL_BLEND);
  }
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.ClearColor(background.r, background.g, background.b, 1.0f);
  gl.ClearDepth(1.0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  opaque.use();
  opaque.set("viewMatrix", camera.view());
  opaque.set("projectionMatrix",
             camera.projection(float(width) / float(height), scene.radiusAround(camera.targetLps)));
  opaque.set("style", style == OpaqueStyle::Phong ? 0 : 1);
  opaque.set("opacity", opacity);
  detail::setCutaways(opaque, scene);
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    opaque.set("baseColour", scene.meshes[m].colour);
    detail::setMeshCuttable(opaque, scene.meshes[m]);
    meshes.draw(m);
  }
  gl.Finish();
  gl.Disable(GL_BLEND);
}

void Renderer::drawOpaqueInto(unsigned framebuffer, const Scene& scene, const Camera& camera,
                              int width, int height, OpaqueStyle style,
                              const glm::vec3& background) {
  impl_->context.makeCurrent();
  impl_->gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  impl_->drawBound(scene, camera, width, height, style, background, 1.0f);
}

// What one illustration-buffer frame needs on the GPU, in order: the context made current, the
// target, the meshes and the buffer.
struct Renderer::Frame {
  Frame(Impl& impl, const Scene& scene, int width, int height, std::size_t storageLimit)
      : current((impl.context.makeCurrent(), ++impl.framesBuilt, true)),
        target(impl.gl, width, height),
        meshes(impl.gl, scene),
        buffer(impl.gl, impl.illustration, impl.pool, width, height, storageLimit) {
    target.bind();
  }
  bool current;
  detail::OffscreenTarget target;
  detail::GpuScene meshes;
  detail::IllustrationBuffer buffer;
};

FragmentLayers Renderer::captureFragments(const Scene& scene, const Camera& camera, int width,
                                          int height, std::size_t initialCapacity) {
  Frame frame(*impl_, scene, width, height, maxStorageBlockBytes());
  PassTimes times;
  const int passes = frame.buffer.build(scene, frame.meshes, camera, initialCapacity, times);
  FragmentLayers layers = frame.buffer.readLayers();
  layers.fillPasses = passes;
  return layers;
}

TransparentRendering Renderer::renderTransparent(const Scene& scene, const Camera& camera,
                                                 int width, int height,
                                                 const TransparencyParameters& parameters,
                                                 const glm::vec3& background, bool readBack) {
  if (!(parameters.s >= 0.0f && parameters.s <= 1.0f) || parameters.iterations < 0 ||
      !(parameters.lambdaAlpha >= 0.0f && parameters.lambdaAlpha <= 1.0f) || !(parameters.p > 0.0f))
    throw RenderError(
        "transparency parameters out of range (s in [0, 1], iterations >= 0, "
        "lambda_alpha in [0, 1], p > 0)");
  Frame frame(*impl_, scene, width, height, maxStorageBlockBytes());
  auto& buffer = frame.buffer;
  TransparentRendering out;
  const int passes = buffer.build(scene, frame.meshes, camera, 0, out.times);
  buffer.connect(boundingRadius(scene), parameters, out.times);
  buffer.initialiseAndSolve(parameters, out.times);
  std::vector<glm::vec3> meshColours;
  for (const auto& m : scene.meshes) meshColours.push_back(m.colour);
  out.colour = buffer.compose(parameters, meshColours, background, out.times);
  out.image = toImage(out.colour, width, height);
  out.fragmentCount = buffer.fragmentCount();
  if (readBack) {
    out.layers = buffer.readLayers();
    out.layers.fillPasses = passes;
    out.neighbours = buffer.readNeighbours();
    out.fields = buffer.readFields();
  }
  return out;
}

namespace {

// What a continued renderLic compares with the last frame's: the surfaces' geometry, and the
// per-vertex vectors and scalars on them.
template <typename T>
void addVector(ContentHash& h, const std::vector<T>& v) {
  const std::uint64_t count = v.size();
  h.add(&count, sizeof count);
  h.add(v.data(), v.size() * sizeof(T));
}

std::uint64_t surfacesHash(const Scene& scene) {
  ContentHash h;
  for (const auto& m : scene.meshes) {
    addVector(h, m.mesh.pointsLps);
    addVector(h, m.mesh.normals);
    addVector(h, m.mesh.triangles);
    h.add(&m.cuttable, sizeof m.cuttable);
  }
  addVector(h, scene.cutaways);
  return h.value();
}

std::uint64_t fieldsHash(const Scene& scene) {
  ContentHash h;
  for (const auto& m : scene.meshes) {
    addVector(h, m.vectorsLps);
    addVector(h, m.scalars);
  }
  return h.value();
}

}  // namespace

// The frame a continued renderLic carries on from, and what it was drawn with.
struct Renderer::LicFrame {
  std::unique_ptr<Frame> frame;
  std::uint64_t frameNumber = 0;  // Impl::framesBuilt when it was built
  std::uint64_t surfaces = 0, fields = 0;
  detail::LicView view;
  float noisePhase = 0.0f;
  // What placed the noise: the spot size and the density's offset and slope.
  glm::vec3 noisePlacement{0.0f};
  int iterationsDone = 0;
};

namespace {
glm::vec3 noisePlacement(const LicParameters& p) {
  return {p.spotSizePixels, p.densityOffset, p.densityPerLayer};
}
}  // namespace

LicRendering Renderer::renderLic(const Scene& scene, const Camera& camera, int width, int height,
                                 const LicParameters& parameters, const glm::vec3& background,
                                 bool readBack, bool continueLastFrame) {
  checkLicParameters(parameters);
  Impl& impl = *impl_;
  const detail::LicView view = detail::licView(scene, camera, width, height);
  const std::uint64_t surfaces = surfacesHash(scene), fields = fieldsHash(scene);
  LicRendering out;
  auto& last = impl.lastLic;
  out.continued = continueLastFrame && last && last->frameNumber == impl.framesBuilt &&
                  last->surfaces == surfaces && last->view == view;
  // The smart-transparency fields give beta, the distance to the silhouettes (Eq. 37).
  const TransparencyParameters silhouettes;
  if (out.continued) {
    impl.context.makeCurrent();
    if (last->fields != fields) {
      impl.lic.uploadSurfaces(scene);
      impl.lic.computeFlow(last->frame->buffer, view, out.times);
      last->iterationsDone = 0;  // the new field's streaks start here
    }
    const bool placed = last->noisePlacement == noisePlacement(parameters);
    if (!placed) impl.lic.placeNoise(last->frame->buffer, view, parameters, out.times);
    if (!placed || last->noisePhase != parameters.noisePhase)
      impl.lic.seedNoise(last->frame->buffer, parameters, parameters.noiseRenewal, out.times);
  } else {
    last.reset();
    auto frame = std::make_unique<Frame>(impl, scene, width, height, maxStorageBlockBytes());
    frame->buffer.build(scene, frame->meshes, camera, 0, out.times);
    frame->buffer.connect(boundingRadius(scene), silhouettes, out.times);
    frame->buffer.initialiseAndSolve(silhouettes, out.times);
    impl.lic.uploadSurfaces(scene);
    impl.lic.computeFlow(frame->buffer, view, out.times);
    impl.lic.placeNoise(frame->buffer, view, parameters, out.times);
    impl.lic.seedNoise(frame->buffer, parameters, 1.0f, out.times);
    last = std::make_unique<LicFrame>();
    last->frame = std::move(frame);
    last->frameNumber = impl.framesBuilt;
    last->surfaces = surfaces;
    last->view = view;
  }
  last->fields = fields;
  last->noisePhase = parameters.noisePhase;
  last->noisePlacement = noisePlacement(parameters);
  const auto& buffer = last->frame->buffer;
  impl.lic.diffuse(buffer, parameters.iterations, parameters.timeStep, out.times);
  last->iterationsDone += parameters.iterations;
  std::vector<glm::vec3> meshColours;
  for (const auto& m : scene.meshes) meshColours.push_back(m.colour);
  out.colour = impl.lic.compose(buffer, parameters, silhouettes.lambdaBeta, meshColours, background,
                                out.times);
  out.image = toImage(out.colour, width, height);
  out.fragmentCount = buffer.fragmentCount();
  out.iterationsDone = last->iterationsDone;
  if (readBack) {
    out.layers = buffer.readLayers();
    out.neighbours = buffer.readNeighbours();
    out.fragments = impl.lic.read(buffer);
  }
  return out;
}

// Here, where Frame and LicFrame are complete.
Renderer::~Renderer() = default;

struct PreparedObjective::Impl {
  Renderer::Impl& renderer;
  std::size_t ownCutaways;  // the scene's, cut by the fill
  int width, height;
  ObjectiveParameters parameters;
  float sceneRadius;
  detail::LicView view;
  std::unique_ptr<detail::CapturedLayers> layers;
};

PreparedObjective::PreparedObjective(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PreparedObjective::~PreparedObjective() {
  if (impl_) impl_->renderer.context.makeCurrent();  // the captured buffers are the context's
}
PreparedObjective::PreparedObjective(PreparedObjective&&) noexcept = default;

PreparedObjective Renderer::prepareCutawayObjective(const Scene& scene, const Camera& camera,
                                                    int width, int height,
                                                    const ObjectiveParameters& parameters) {
  Impl& impl = *impl_;
  auto prepared = std::make_unique<PreparedObjective::Impl>(PreparedObjective::Impl{
      impl, scene.cutaways.size(), width, height, parameters, boundingRadius(scene),
      detail::licView(scene, camera, width, height), nullptr});
  Frame frame(impl, scene, width, height, maxStorageBlockBytes());
  PassTimes times;
  frame.buffer.build(scene, frame.meshes, camera, 0, times);
  frame.buffer.connect(prepared->sceneRadius, parameters.transparency, times);
  impl.lic.uploadSurfaces(scene, true);
  impl.lic.computeFlow(frame.buffer, prepared->view, times);  // the interest, per fragment
  prepared->layers =
      std::make_unique<detail::CapturedLayers>(impl.gl, impl.pool, frame.buffer, scene);
  return PreparedObjective(std::move(prepared));
}

double PreparedObjective::imageTerm(const std::vector<Cutaway>& cutaways) {
  Impl& p = *impl_;
  if (p.ownCutaways + cutaways.size() > static_cast<std::size_t>(kMaxCutaways))
    throw RenderError("the scene's " + std::to_string(p.ownCutaways) + " cutaways and " +
                      std::to_string(cutaways.size()) + " more: at most " +
                      std::to_string(kMaxCutaways) + " can be drawn");
  Renderer::Impl& r = p.renderer;
  r.context.makeCurrent();
  ++r.framesBuilt;
  detail::IllustrationBuffer buffer(r.gl, r.illustration, r.pool, p.width, p.height,
                                    storageBlockBytes(r.gl));
  p.layers->removeInto(r.objective, r.pool, buffer, cutaways, p.view);
  PassTimes times;
  buffer.connect(p.sceneRadius, p.parameters.transparency, times);
  // Opaque, only the nearest layer counts, at full opacity: the transparency is not needed.
  if (!p.parameters.opaque) buffer.initialiseAndSolve(p.parameters.transparency, times);
  return detail::objectiveImageTerm(r.gl, r.objective, r.pool, buffer, p.parameters);
}

double Renderer::cutawayObjective(const Scene& scene, const Camera& camera, int width, int height,
                                  const ObjectiveParameters& parameters) {
  return prepareCutawayObjective(scene, camera, width, height, parameters).imageTerm({});
}

}  // namespace flowlens::render
