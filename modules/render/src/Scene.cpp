#include "flowlens/render/Scene.h"

#include <algorithm>

#include "flowlens/render/Renderer.h"

namespace flowlens::render {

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

float Scene::radiusAround(const glm::vec3& point) const {
  const auto [low, high] = bounds();
  return 0.5f * glm::length(high - low) + glm::length(0.5f * (low + high) - point);
}

float boundingRadius(const Scene& scene) {
  const auto [low, high] = scene.bounds();
  return std::max(0.5f * glm::length(high - low), 1e-3f);
}

}  // namespace flowlens::render
