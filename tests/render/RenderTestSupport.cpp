#include "RenderTestSupport.h"

#include <algorithm>
#include <memory>

namespace flowlens::render::test {

Renderer& sharedRenderer() {
  static std::unique_ptr<GlContext> context = createHeadlessContext(ContextKind::EglSurfaceless);
  static Renderer renderer(*context);
  return renderer;
}

RayHits castRay(const Scene& scene, const Camera& camera, int width, int height, int x, int y) {
  const float radius = scene.radiusAround(camera.targetLps);
  const glm::mat4 view = camera.view();
  const glm::mat4 inverse =
      glm::inverse(camera.projection(float(width) / float(height), radius) * view);
  // Pixel centre in normalised device coordinates (GL's y runs upwards).
  const double ndcX = (x + 0.5) / width * 2.0 - 1.0;
  const double ndcY = 1.0 - (y + 0.5) / height * 2.0;
  glm::vec4 nearPoint = inverse * glm::vec4(float(ndcX), float(ndcY), -1.0f, 1.0f);
  glm::vec4 farPoint = inverse * glm::vec4(float(ndcX), float(ndcY), 1.0f, 1.0f);
  const glm::dvec3 origin = glm::dvec3(nearPoint) / double(nearPoint.w);
  const glm::dvec3 direction = glm::normalize(glm::dvec3(farPoint) / double(farPoint.w) - origin);
  RayHits hits;
  for (const auto& m : scene.meshes) {
    for (const auto& t : m.mesh.triangles) {
      // Moeller-Trumbore in double precision.
      const auto p = [&](int k) {
        const auto& v = m.mesh.pointsLps[t[k]];
        return glm::dvec3(v[0], v[1], v[2]);
      };
      const glm::dvec3 a = p(0), e1 = p(1) - a, e2 = p(2) - a;
      const glm::dvec3 q = glm::cross(direction, e2);
      const double det = glm::dot(e1, q);
      if (std::abs(det) < 1e-12) continue;
      const glm::dvec3 s = origin - a;
      const double u = glm::dot(s, q) / det;
      const glm::dvec3 r = glm::cross(s, e1);
      const double v = glm::dot(direction, r) / det;
      const double distance = glm::dot(e2, r) / det;
      const double w = 1.0 - u - v;
      const double margin = std::min({u, v, w});
      if (std::abs(margin) < 1e-4) hits.ambiguous = true;
      if (margin < 0.0 || distance <= 0.0) continue;
      const glm::dvec3 hit = origin + distance * direction;
      const glm::dvec4 inView = glm::dmat4(view) * glm::dvec4(hit, 1.0);
      hits.depthsMm.push_back(static_cast<float>(-inView.z));
    }
  }
  std::sort(hits.depthsMm.begin(), hits.depthsMm.end());
  return hits;
}

}  // namespace flowlens::render::test
