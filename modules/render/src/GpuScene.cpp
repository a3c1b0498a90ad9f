#include "GpuScene.h"

#include <algorithm>
#include <cstring>
#include <numeric>

#include "flowlens/render/GlContext.h"

namespace flowlens::render::detail {

namespace {

// Connected components of a mesh's vertices through its triangles, numbered from `first`.
std::vector<std::uint32_t> componentOfVertex(const TriangleMesh& mesh, std::uint32_t first,
                                             std::uint32_t& count) {
  std::vector<std::uint32_t> parent(mesh.pointsLps.size());
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& t : mesh.triangles) {
    for (int k = 1; k < 3; ++k) {
      const auto a = find(t[0]), b = find(t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<std::uint32_t> id(parent.size());
  std::vector<std::uint32_t> numberOfRoot(parent.size(), 0xFFFFFFFFu);
  count = 0;
  for (std::uint32_t v = 0; v < parent.size(); ++v) {
    const auto root = find(v);
    if (numberOfRoot[root] == 0xFFFFFFFFu) numberOfRoot[root] = count++;
    id[v] = first + numberOfRoot[root];
  }
  return id;
}

}  // namespace

GpuScene::GpuScene(const GlFunctions& gl, const Scene& scene) : gl_(gl) {
  std::uint32_t nextComponent = 0;
  for (const auto& m : scene.meshes) {
    const auto& mesh = m.mesh;
    if (mesh.normals.size() != mesh.pointsLps.size())
      throw RenderError("mesh '" + m.name + "' needs one normal per point");
    std::vector<float> interleaved;
    interleaved.reserve(6 * mesh.pointsLps.size());
    for (std::size_t p = 0; p < mesh.pointsLps.size(); ++p) {
      for (int c = 0; c < 3; ++c) interleaved.push_back(mesh.pointsLps[p][c]);
      for (int c = 0; c < 3; ++c) interleaved.push_back(mesh.normals[p][c]);
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
      for (auto i : t) {
        if (i >= mesh.pointsLps.size())
          throw RenderError("mesh '" + m.name + "' has a triangle index past its points");
        indices.push_back(i);
      }
    }
    std::uint32_t components = 0;
    const auto component = componentOfVertex(mesh, nextComponent, components);
    nextComponent += components;
    Mesh g;
    g.indexCount = static_cast<GLsizei>(indices.size());
    gl.CreateBuffers(1, &g.components);
    gl.NamedBufferData(g.components,
                       static_cast<GLsizeiptr>(std::max<std::size_t>(component.size(), 1) * 4),
                       component.empty() ? nullptr : component.data(), GL_STATIC_DRAW);
    gl.CreateBuffers(1, &g.vertices);
    gl.NamedBufferData(g.vertices, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                       interleaved.data(), GL_STATIC_DRAW);
    gl.CreateBuffers(1, &g.indices);
    gl.NamedBufferData(g.indices, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                       indices.data(), GL_STATIC_DRAW);
    gl.CreateVertexArrays(1, &g.vertexArray);
    gl.VertexArrayVertexBuffer(g.vertexArray, 0, g.vertices, 0, 6 * sizeof(float));
    gl.VertexArrayElementBuffer(g.vertexArray, g.indices);
    for (GLuint attribute = 0; attribute < 2; ++attribute) {
      gl.EnableVertexArrayAttrib(g.vertexArray, attribute);
      gl.VertexArrayAttribFormat(g.vertexArray, attribute, 3, GL_FLOAT, GL_FALSE,
                                 attribute * 3 * sizeof(float));
      gl.VertexArrayAttribBinding(g.vertexArray, attribute, 0);
    }
    gl.VertexArrayVertexBuffer(g.vertexArray, 1, g.components, 0, sizeof(std::uint32_t));
    gl.EnableVertexArrayAttrib(g.vertexArray, 2);
    gl.VertexArrayAttribIFormat(g.vertexArray, 2, 1, GL_UNSIGNED_INT, 0);
    gl.VertexArrayAttribBinding(g.vertexArray, 2, 1);
    meshes_.push_back(g);
  }
}

GpuScene::~GpuScene() {
  for (auto& m : meshes_) {
    gl_.DeleteVertexArrays(1, &m.vertexArray);
    gl_.DeleteBuffers(1, &m.vertices);
    gl_.DeleteBuffers(1, &m.indices);
    gl_.DeleteBuffers(1, &m.components);
  }
}

void GpuScene::draw(std::size_t mesh) const {
  const Mesh& m = meshes_.at(mesh);
  if (m.indexCount == 0) return;
  gl_.BindVertexArray(m.vertexArray);
  gl_.DrawElements(GL_TRIANGLES, m.indexCount, GL_UNSIGNED_INT, nullptr);
}

OffscreenTarget::OffscreenTarget(const GlFunctions& gl, int width, int height)
    : gl_(gl), width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw RenderError("image size must be 1 to 8192 pixels per side");
  gl.CreateRenderbuffers(1, &colour_);
  gl.NamedRenderbufferStorage(colour_, GL_RGBA8, width, height);
  gl.CreateRenderbuffers(1, &depth_);
  gl.NamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT24, width, height);
  gl.CreateFramebuffers(1, &framebuffer_);
  gl.NamedFramebufferRenderbuffer(framebuffer_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  gl.NamedFramebufferRenderbuffer(framebuffer_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (gl.CheckNamedFramebufferStatus(framebuffer_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("the offscreen framebuffer is incomplete");
}

OffscreenTarget::~OffscreenTarget() {
  gl_.DeleteFramebuffers(1, &framebuffer_);
  gl_.DeleteRenderbuffers(1, &colour_);
  gl_.DeleteRenderbuffers(1, &depth_);
}

void OffscreenTarget::bind() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  gl_.Viewport(0, 0, width_, height_);
}

RgbaImage OffscreenTarget::read() const {
  RgbaImage image;
  image.width = width_;
  image.height = height_;
  image.pixels.resize(4 * std::size_t(width_) * height_);
  std::vector<std::uint8_t> bottomUp(image.pixels.size());
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  const std::size_t row = 4 * std::size_t(width_);
  for (int y = 0; y < height_; ++y)
    std::memcpy(&image.pixels[std::size_t(y) * row], &bottomUp[std::size_t(height_ - 1 - y) * row],
                row);
  return image;
}

}  // namespace flowlens::render::detail
