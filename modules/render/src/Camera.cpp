#include "flowlens/render/Camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "flowlens/core/NameTable.h"
#include "flowlens/render/GlContext.h"

namespace flowlens::render {

namespace {
constexpr std::pair<ViewPreset, const char*> kViewNames[] = {
    {ViewPreset::Anterior, "anterior"}, {ViewPreset::Posterior, "posterior"},
    {ViewPreset::Left, "left"},         {ViewPreset::Right, "right"},
    {ViewPreset::Superior, "superior"}, {ViewPreset::Inferior, "inferior"}};
}  // namespace

ViewPreset parseViewPreset(const std::string& name) {
  if (const auto view = parseIn(kViewNames, name)) return *view;
  throw RenderError("unknown view '" + name + "' (known: " + namesIn(kViewNames) + ")");
}

std::vector<std::string> viewPresetNames() { return nameListIn(kViewNames); }

Camera Camera::fit(ViewPreset preset, const glm::vec3& low, const glm::vec3& high) {
  Camera c;
  const glm::vec3 L(1, 0, 0), P(0, 1, 0), S(0, 0, 1);
  switch (preset) {
    case ViewPreset::Anterior:
      c.eyeDirection = -P, c.up = S;
      break;
    case ViewPreset::Posterior:
      c.eyeDirection = P, c.up = S;
      break;
    case ViewPreset::Left:
      c.eyeDirection = L, c.up = S;
      break;
    case ViewPreset::Right:
      c.eyeDirection = -L, c.up = S;
      break;
    case ViewPreset::Superior:
      c.eyeDirection = S, c.up = -P;
      break;
    case ViewPreset::Inferior:
      c.eyeDirection = -S, c.up = -P;
      break;
  }
  c.targetLps = 0.5f * (low + high);
  const float radius = std::max(0.5f * glm::length(high - low), 1.0f);
  c.distanceMm = 1.05f * radius / std::sin(glm::radians(0.5f * c.fieldOfViewDeg));
  return c;
}

void Camera::orbit(float azimuthDeg, float elevationDeg) {
  const glm::mat4 yaw = glm::rotate(glm::mat4(1.0f), glm::radians(azimuthDeg), up);
  eyeDirection = glm::normalize(glm::vec3(yaw * glm::vec4(eyeDirection, 0.0f)));
  const glm::vec3 right = glm::normalize(glm::cross(up, eyeDirection));
  const glm::mat4 pitch = glm::rotate(glm::mat4(1.0f), glm::radians(elevationDeg), right);
  eyeDirection = glm::normalize(glm::vec3(pitch * glm::vec4(eyeDirection, 0.0f)));
  up = glm::normalize(glm::vec3(pitch * glm::vec4(up, 0.0f)));
}

void Camera::zoom(float factor) {
  if (factor > 0.0f) distanceMm /= factor;
}

void Camera::pan(float dxPixels, float dyPixels, float height) {
  const float mm = mmPerPixelAt(targetLps, height);
  targetLps += mm * (-dxPixels * imageRight() + dyPixels * imageUp());
}

glm::mat4 Camera::view() const { return glm::lookAt(eyeLps(), targetLps, up); }

glm::vec3 Camera::imageRight() const { return glm::normalize(glm::cross(-eyeDirection, up)); }

glm::vec3 Camera::imageUp() const {
  return glm::cross(imageRight(), -eyeDirection);  // as lookAt orthogonalises it
}

glm::vec2 Camera::imagePointOf(const glm::vec3& lps, float width, float height) const {
  const glm::vec3 d = lps - eyeLps();
  const float depth = glm::dot(d, -eyeDirection);
  const float halfHeight = std::tan(glm::radians(fieldOfViewDeg) / 2.0f) * depth;
  const float ndcX = glm::dot(d, imageRight()) / (halfHeight * (width / height));
  const float ndcY = glm::dot(d, imageUp()) / halfHeight;
  return {0.5f * (ndcX + 1.0f) * width, 0.5f * (1.0f - ndcY) * height};
}

float Camera::mmPerPixelAt(const glm::vec3& lps, float height) const {
  const float depth = glm::dot(lps - eyeLps(), -eyeDirection);
  return 2.0f * std::tan(glm::radians(fieldOfViewDeg) / 2.0f) * depth / height;
}

glm::vec3 Camera::rayThrough(float x, float y, float width, float height) const {
  const glm::vec3 forward = -eyeDirection;
  const glm::vec3 right = imageRight();
  const glm::vec3 trueUp = imageUp();
  const float halfHeight = std::tan(glm::radians(fieldOfViewDeg) / 2.0f);
  const float ndcX = 2.0f * x / width - 1.0f, ndcY = 1.0f - 2.0f * y / height;
  return glm::normalize(forward + ndcX * halfHeight * (width / height) * right +
                        ndcY * halfHeight * trueUp);
}

glm::mat4 Camera::projection(float aspect, float sceneRadiusMm) const {
  const float nearPlane = std::max(0.01f * distanceMm, distanceMm - 1.5f * sceneRadiusMm);
  const float farPlane = distanceMm + 1.5f * sceneRadiusMm;
  return glm::perspective(glm::radians(fieldOfViewDeg), aspect, nearPlane, farPlane);
}

}  // namespace flowlens::render
