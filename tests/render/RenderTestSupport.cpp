#include "RenderTestSupport.h"

#include <algorithm>
#include <memory>
#include <tuple>

namespace flowlens::render::test {

namespace {

struct Ray {
  glm::dvec3 origin, direction;  // LPS mm, unit
};

// The ray through the image point (px, py) of a width x height image (pixels from the top-left
// corner, rows running down; pixel centres at k + 0.5), `inverse` undoing projection * view.
Ray rayThrough(const glm::dmat4& inverse, int width, int height, double px, double py) {
  // Normalised device coordinates (GL's y runs upwards).
  const double ndcX = px / width * 2.0 - 1.0;
  const double ndcY = 1.0 - py / height * 2.0;
  const glm::dvec4 nearPoint = inverse * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
  const glm::dvec4 farPoint = inverse * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
  const glm::dvec3 origin = glm::dvec3(nearPoint) / nearPoint.w;
  return {origin, glm::normalize(glm::dvec3(farPoint) / farPoint.w - origin)};
}

}  // namespace

Renderer& sharedRenderer() {
  static std::unique_ptr<GlContext> context = createHeadlessContext(ContextKind::EglSurfaceless);
  static Renderer renderer(*context);
  return renderer;
}

RayHits castRay(const Scene& scene, const Camera& camera, int width, int height, int x, int y) {
  const float radius = scene.radiusAround(camera.targetLps);
  // The matrices the renderer uploads (float), combined and inverted in double.
  const glm::dmat4 view(camera.view());
  const glm::dmat4 inverse =
      glm::inverse(glm::dmat4(camera.projection(float(width) / float(height), radius)) * view);
  const glm::dmat3 rotation(view);  // rigid: it turns normals too
  const double cx = x + 0.5, cy = y + 0.5;
  const Ray ray = rayThrough(inverse, width, height, cx, cy);
  // The pixel's 2 x 2 quad: columns 2i and 2i + 1, and GL rows 2j and 2j + 1 counted from the
  // bottom edge, i.e. image rows `quadBottom` and `quadBottom - 1`.
  const double quadLeft = (x & ~1) + 0.5;
  const double quadBottom = (height - 1 - ((height - 1 - y) & ~1)) + 0.5;
  RayHits hits;
  for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    const auto& mesh = scene.meshes[mi].mesh;
    for (std::size_t ti = 0; ti < mesh.triangles.size(); ++ti) {
      const auto& t = mesh.triangles[ti];
      // Moeller-Trumbore in double precision.
      const auto p = [&](int k) {
        const auto& v = mesh.pointsLps[t[k]];
        return glm::dvec3(v[0], v[1], v[2]);
      };
      const glm::dvec3 a = p(0), e1 = p(1) - a, e2 = p(2) - a;
      const glm::dvec3 q = glm::cross(ray.direction, e2);
      const double det = glm::dot(e1, q);
      if (std::abs(det) < 1e-12) continue;
      const glm::dvec3 s = ray.origin - a;
      const double u = glm::dot(s, q) / det;
      const glm::dvec3 r = glm::cross(s, e1);
      const double v = glm::dot(ray.direction, r) / det;
      const double distance = glm::dot(e2, r) / det;
      const double w = 1.0 - u - v;
      const double margin = std::min({u, v, w});
      if (std::abs(margin) < 1e-4) hits.ambiguous = true;
      if (margin < 0.0 || distance <= 0.0) continue;
      const glm::dvec3 inView =
          glm::dvec3(view * glm::dvec4(ray.origin + distance * ray.direction, 1.0));
      RayHit hit;
      hit.depthMm = static_cast<float>(-inView.z);
      // Barycentric weights: w for vertex 0, u for vertex 1, v for vertex 2.
      const auto n = [&](int k) {
        const auto& m = mesh.normals[t[k]];
        return glm::dvec3(m[0], m[1], m[2]);
      };
      const glm::dvec3 normal = rotation * glm::normalize(w * n(0) + u * n(1) + v * n(2));
      hit.normalView = glm::vec3(normal);
      hit.facing = static_cast<float>(std::abs(glm::dot(normal, -glm::normalize(inView))));
      // The depth of the triangle's plane along the ray through any image point.
      const glm::dvec3 planeNormal = glm::cross(e1, e2);
      const auto planeDepth = [&](double px, double py) {
        const Ray through = rayThrough(inverse, width, height, px, py);
        const double along =
            glm::dot(planeNormal, a - through.origin) / glm::dot(planeNormal, through.direction);
        return -(view * glm::dvec4(through.origin + along * through.direction, 1.0)).z;
      };
      hit.depthGradient = glm::vec2((planeDepth(cx + 1, cy) - planeDepth(cx - 1, cy)) / 2.0,
                                    (planeDepth(cx, cy + 1) - planeDepth(cx, cy - 1)) / 2.0);
      hit.quadDepthGradient =
          glm::vec2(planeDepth(quadLeft + 1, cy) - planeDepth(quadLeft, cy),
                    planeDepth(cx, quadBottom) - planeDepth(cx, quadBottom - 1));
      hit.mesh = static_cast<std::uint32_t>(mi);
      hit.triangle = static_cast<std::uint32_t>(ti);
      hits.hits.push_back(hit);
    }
  }
  std::sort(hits.hits.begin(), hits.hits.end(), [](const RayHit& l, const RayHit& r) {
    return std::tie(l.depthMm, l.mesh, l.triangle) < std::tie(r.depthMm, r.mesh, r.triangle);
  });
  for (const auto& hit : hits.hits) hits.depthsMm.push_back(hit.depthMm);
  return hits;
}

}  // namespace flowlens::render::test
