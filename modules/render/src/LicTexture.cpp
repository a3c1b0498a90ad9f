#include "LicTexture.h"

#include <cmath>

#include "BufferBindings.h"
#include "PassTimer.h"
#include "flowlens/render/Annotations.h"
#include "flowlens/render/GlContext.h"

namespace flowlens::render::detail {
namespace {

template <typename T>
void upload(const GlFunctions& gl, GLuint buffer, const std::vector<T>& data) {
  if (!data.empty())
    gl.NamedBufferSubData(buffer, 0, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data());
}

// The flow texture's per-fragment buffers (shaders/buffers_lic.glsl), by pool name.
struct PerFragmentBuffer {
  Binding binding;
  const char* name;
  std::size_t bytes;  // per fragment
};
constexpr PerFragmentBuffer kPerFragment[] = {
    {Binding::LicRho, "licRho", sizeof(float)},
    {Binding::LicFlux, "licFlux", sizeof(std::uint32_t)},
    {Binding::LicInitialNoise, "licInitialNoise", sizeof(float)},
    {Binding::LicDirection, "licDirection", sizeof(glm::vec2)},
    {Binding::LicScalar, "licScalar", sizeof(float)},
    {Binding::LicNoisePoint, "licNoisePoint", sizeof(glm::vec4)},
    {Binding::LicNoiseLowering, "licNoiseLowering", sizeof(float)},
};

// Fragments per work group of lic_contrast.comp.glsl: 64 invocations of 16 fragments each.
constexpr std::size_t kContrastFragmentsPerGroup = 64 * 16;

}  // namespace

LicPrograms::LicPrograms(const GlFunctions& gl)
    : flow(gl, {{GL_COMPUTE_SHADER, "lic_flow.comp.glsl"}}),
      noisePoints(gl, {{GL_COMPUTE_SHADER, "lic_noise_points.comp.glsl"}}),
      noise(gl, {{GL_COMPUTE_SHADER, "lic_noise.comp.glsl"}}),
      flux(gl, {{GL_COMPUTE_SHADER, "lic_flux.comp.glsl"}}),
      update(gl, {{GL_COMPUTE_SHADER, "lic_update.comp.glsl"}}),
      contrast(gl, {{GL_COMPUTE_SHADER, "lic_contrast.comp.glsl"}}),
      compose(gl, {{GL_COMPUTE_SHADER, "lic_compose.comp.glsl"}}) {}

void useWithView(const ShaderProgram& program, const LicView& view) {
  program.use();
  program.set("imageWidth", view.width);
  program.set("imageHeight", view.height);
  program.set("projectionMatrix", view.projection);
  program.set("inverseProjection", glm::inverse(view.projection));
  program.set("inverseView", glm::inverse(view.view));
}

LicView licView(const Scene& scene, const Camera& camera, int width, int height) {
  return {camera.view(),
          camera.projection(float(width) / float(height), scene.radiusAround(camera.targetLps)),
          width, height};
}

void LicTexture::uploadSurfaces(const Scene& scene, bool interest) {
  std::vector<glm::vec4> vertices, vectors;
  std::vector<std::uint32_t> triangles, firstTriangle;
  for (const auto& m : scene.meshes) {
    const std::size_t points = m.mesh.pointsLps.size();
    if (!m.vectorsLps.empty() && m.vectorsLps.size() != points)
      throw RenderError("mesh '" + m.name + "' has " + std::to_string(m.vectorsLps.size()) +
                        " vectors for " + std::to_string(points) + " points");
    const std::vector<float>& scalars = interest ? m.interest : m.scalars;
    if (!scalars.empty() && scalars.size() != points)
      throw RenderError("mesh '" + m.name + "' has " + std::to_string(scalars.size()) +
                        (interest ? " interest values" : " scalars") + " for " +
                        std::to_string(points) + " points");
    const auto base = static_cast<std::uint32_t>(vertices.size());
    firstTriangle.push_back(static_cast<std::uint32_t>(triangles.size() / 3));
    for (std::size_t i = 0; i < points; ++i) {
      const auto& q = m.mesh.pointsLps[i];
      vertices.emplace_back(q[0], q[1], q[2], scalars.empty() ? 0.0f : scalars[i]);
      vectors.emplace_back(m.vectorsLps.empty() ? glm::vec3(0.0f) : m.vectorsLps[i], 0.0f);
    }
    for (const auto& t : m.mesh.triangles)
      for (auto i : t) triangles.push_back(base + i);
  }
  vertices_ = pool_.get("surfaceVertices", vertices.size() * sizeof(glm::vec4));
  vectors_ = pool_.get("surfaceVectors", vectors.size() * sizeof(glm::vec4));
  triangles_ = pool_.get("surfaceTriangles", triangles.size() * sizeof(std::uint32_t));
  meshes_ = pool_.get("surfaceMeshes", firstTriangle.size() * sizeof(std::uint32_t));
  upload(gl_, vertices_, vertices);
  upload(gl_, vectors_, vectors);
  upload(gl_, triangles_, triangles);
  upload(gl_, meshes_, firstTriangle);
}

void LicTexture::bindSurfaces() const {
  bind(gl_, Binding::SurfaceVertices, vertices_);
  bind(gl_, Binding::SurfaceVectors, vectors_);
  bind(gl_, Binding::SurfaceTriangles, triangles_);
  bind(gl_, Binding::SurfaceMeshes, meshes_);
  for (const auto& b : kPerFragment) bind(gl_, b.binding, pool_.get(b.name, 0));
}

void LicTexture::computeFlow(const IllustrationBuffer& buffer, const LicView& view,
                             PassTimes& times) {
  PassTimer timer(gl_, times.connect);
  const std::size_t n = buffer.fragmentCount();
  for (const auto& b : kPerFragment) pool_.get(b.name, n * b.bytes);
  const auto& s = programs_.flow;
  useWithView(s, view);
  s.set("viewMatrix", view.view);
  buffer.bindLayers();
  bindSurfaces();
  gl_.DispatchCompute(pixelGroups(view.width), pixelGroups(view.height), 1);
  gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

void LicTexture::placeNoise(const IllustrationBuffer& buffer, const LicView& view,
                            const LicParameters& p, PassTimes& times) {
  PassTimer timer(gl_, times.connect);
  const auto& s = programs_.noisePoints;
  useWithView(s, view);
  s.set("spotSize", p.spotSizePixels);
  s.set("densityOffset", p.densityOffset);
  s.set("densityPerLayer", p.densityPerLayer);
  s.set("maxLowering", kMaxDensityLowering);
  buffer.bindLayers();
  bindSurfaces();
  gl_.DispatchCompute(pixelGroups(view.width), pixelGroups(view.height), 1);
  gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

void LicTexture::seedNoise(const IllustrationBuffer& buffer, const LicParameters& p, float renewal,
                           PassTimes& times) {
  PassTimer timer(gl_, times.connect);
  const std::size_t n = buffer.fragmentCount();
  const auto& s = programs_.noise;
  s.use();
  s.set("fragmentTotal", static_cast<unsigned>(n));
  s.set("noisePhase", p.noisePhase);
  s.set("renewal", renewal);
  bindSurfaces();
  gl_.DispatchCompute(fragmentGroups(n, 64), 1, 1);
  gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

void LicTexture::diffuse(const IllustrationBuffer& buffer, int iterations, float timeStep,
                         PassTimes& times) {
  PassTimer timer(gl_, times.solve);
  const std::size_t n = buffer.fragmentCount();
  const auto total = static_cast<unsigned>(n);
  buffer.bindLayers();
  bindSurfaces();
  for (int k = 0; k < iterations; ++k) {
    programs_.flux.use();
    programs_.flux.set("fragmentTotal", total);
    gl_.DispatchCompute(fragmentGroups(n, 64), 1, 1);
    gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    programs_.update.use();
    programs_.update.set("fragmentTotal", total);
    programs_.update.set("timeStep", timeStep);
    gl_.DispatchCompute(fragmentGroups(n, 64), 1, 1);
    gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  }
}

float LicTexture::contrastScale(const IllustrationBuffer& buffer) {
  const std::size_t n = buffer.fragmentCount();
  const GLuint groups = fragmentGroups(n, kContrastFragmentsPerGroup);
  const GLuint partials = pool_.get("licPartials", std::max<GLuint>(groups, 1) * sizeof(glm::vec4));
  const auto& s = programs_.contrast;
  s.use();
  s.set("fragmentTotal", static_cast<unsigned>(n));
  bindSurfaces();
  bind(gl_, Binding::Partials, partials);
  gl_.DispatchCompute(groups, 1, 1);
  gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<glm::vec4> sums(groups);
  if (groups > 0)
    gl_.GetNamedBufferSubData(partials, 0, static_cast<GLsizeiptr>(groups * sizeof(glm::vec4)),
                              sums.data());
  double rho = 0.0, noise = 0.0;
  for (const auto& g : sums) {
    rho += g.x;
    noise += g.y;
  }
  return rho > 0.0 ? static_cast<float>(std::sqrt(noise / rho)) : 1.0f;
}

std::vector<glm::vec3> LicTexture::compose(const IllustrationBuffer& buffer, const LicParameters& p,
                                           float lambdaBeta,
                                           const std::vector<glm::vec3>& meshColours,
                                           const glm::vec3& background, PassTimes& times) {
  PassTimer timer(gl_, times.compose);
  const float scale = contrastScale(buffer);
  const std::size_t pixels = std::size_t(buffer.width()) * buffer.height();
  std::vector<glm::vec4> colours(std::max<std::size_t>(meshColours.size(), 1), glm::vec4(1.0f));
  for (std::size_t m = 0; m < meshColours.size(); ++m) colours[m] = glm::vec4(meshColours[m], 1);
  const GLuint meshColourBuffer = pool_.get("meshColours", colours.size() * sizeof(glm::vec4));
  upload(gl_, meshColourBuffer, colours);
  const GLuint out = pool_.get("colours", pixels * sizeof(glm::vec4));
  const auto& s = programs_.compose;
  s.use();
  s.set("imageWidth", buffer.width());
  s.set("imageHeight", buffer.height());
  s.set("contrastScale", scale);
  s.set("contrast", p.contrast);
  s.set("silhouetteStrength", p.silhouetteStrength);
  s.set("silhouetteFalloff", p.silhouetteFalloff);
  s.set("lambdaBeta", lambdaBeta);
  s.set("colourByScalar", p.colouring == LicColouring::Scalar ? 1 : 0);
  s.set("scalarLow", p.scalarLow);
  s.set("scalarHigh", p.scalarHigh);
  s.set("scalarLowColour", kScalarLowColour);
  s.set("scalarMiddleColour", kScalarMiddleColour);
  s.set("scalarHighColour", kScalarHighColour);
  s.set("background", background);
  buffer.bindLayers();
  bindSurfaces();
  bind(gl_, Binding::Fields, buffer.fields());
  bind(gl_, Binding::MeshColours, meshColourBuffer);
  bind(gl_, Binding::Colours, out);
  gl_.DispatchCompute(pixelGroups(buffer.width()), pixelGroups(buffer.height()), 1);
  gl_.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<glm::vec4> rgba(pixels);
  gl_.GetNamedBufferSubData(out, 0, static_cast<GLsizeiptr>(pixels * sizeof(glm::vec4)),
                            rgba.data());
  std::vector<glm::vec3> rgb(pixels);
  for (std::size_t i = 0; i < pixels; ++i) rgb[i] = glm::vec3(rgba[i]);
  return rgb;
}

LicFragments LicTexture::read(const IllustrationBuffer& buffer) const {
  const std::size_t n = buffer.fragmentCount();
  LicFragments out{std::vector<float>(n), std::vector<float>(n), std::vector<glm::vec2>(n),
                   std::vector<float>(n)};
  const auto fetch = [&](const char* name, auto& values) {
    if (n > 0)
      gl_.GetNamedBufferSubData(pool_.get(name, 0), 0,
                                static_cast<GLsizeiptr>(n * sizeof(values.front())), values.data());
  };
  fetch("licRho", out.rho);
  fetch("licInitialNoise", out.initialNoise);
  fetch("licDirection", out.flow);
  fetch("licScalar", out.scalar);
  return out;
}

}  // namespace flowlens::render::detail
