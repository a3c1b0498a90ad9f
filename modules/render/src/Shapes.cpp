#include "flowlens/render/Shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flowlens::render {
namespace {

// Two unit vectors perpendicular to `a` and to each other.
std::pair<Eigen::Vector3f, Eigen::Vector3f> perpendiculars(const Eigen::Vector3f& a) {
  const Eigen::Vector3f helper =
      std::abs(a.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f u = a.cross(helper).normalized();
  return {u, a.cross(u)};
}

void addGridTriangles(TriangleMesh& m, int columns, int rows, bool wrapColumns) {
  const int stride = wrapColumns ? columns : columns + 1;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const auto at = [&](int rr, int cc) {
        return static_cast<std::uint32_t>(rr * stride + (wrapColumns ? cc % columns : cc));
      };
      m.triangles.push_back({at(r, c), at(r, c + 1), at(r + 1, c + 1)});
      m.triangles.push_back({at(r, c), at(r + 1, c + 1), at(r + 1, c)});
    }
  }
}

}  // namespace

TriangleMesh openCylinder(const Eigen::Vector3f& centre, const Eigen::Vector3f& axisIn,
                          float radius, float length, int segments, int rings) {
  const Eigen::Vector3f axis = axisIn.normalized();
  const auto [u, v] = perpendiculars(axis);
  TriangleMesh m;
  for (int r = 0; r <= rings; ++r) {
    const float along = length * (static_cast<float>(r) / static_cast<float>(rings) - 0.5f);
    for (int s = 0; s < segments; ++s) {
      const float angle =
          2.0f * std::numbers::pi_v<float> * static_cast<float>(s) / static_cast<float>(segments);
      const Eigen::Vector3f radial = std::cos(angle) * u + std::sin(angle) * v;
      m.pointsLps.push_back(centre + along * axis + radius * radial);
      m.normals.push_back(radial);
    }
  }
  addGridTriangles(m, segments, rings, true);
  return m;
}

TriangleMesh tubeAlong(const std::vector<Eigen::Vector3f>& pointsIn, float radius, int sides) {
  std::vector<Eigen::Vector3f> points;
  for (const auto& p : pointsIn)
    if (points.empty() || (p - points.back()).norm() > 1e-4f) points.push_back(p);
  TriangleMesh m;
  if (points.size() < 2 || sides < 3) return m;
  const std::size_t n = points.size();
  Eigen::Vector3f u = Eigen::Vector3f::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f tangent =
        (points[std::min(i + 1, n - 1)] - points[i == 0 ? 0 : i - 1]).normalized();
    // The last ring's side, turned square to this tangent: the tube does not twist.
    u -= u.dot(tangent) * tangent;
    if (u.norm() < 1e-3f) u = perpendiculars(tangent).first;
    u.normalize();
    const Eigen::Vector3f v = tangent.cross(u);
    for (int s = 0; s < sides; ++s) {
      const float angle =
          2.0f * std::numbers::pi_v<float> * static_cast<float>(s) / static_cast<float>(sides);
      const Eigen::Vector3f radial = std::cos(angle) * u + std::sin(angle) * v;
      m.pointsLps.push_back(points[i] + radius * radial);
      m.normals.push_back(radial);
    }
  }
  addGridTriangles(m, sides, static_cast<int>(n) - 1, true);
  return m;
}

Scene concentricCylinders(int segments, int rings) {
  Scene s;
  s.meshes.push_back({"inner",
                      openCylinder({0, 0, 0}, {0, 0, 1}, 20.0f, 100.0f, segments, rings),
                      {0.9f, 0.35f, 0.2f}});
  s.meshes.push_back({"outer",
                      openCylinder({0, 0, 0}, {0, 0, 1}, 35.0f, 100.0f, segments, rings),
                      {0.6f, 0.7f, 0.9f}});
  return s;
}

TriangleMesh sphere(const Eigen::Vector3f& centre, float radius, int segments, int rings) {
  TriangleMesh m;
  for (int r = 0; r <= rings; ++r) {
    const float polar =
        std::numbers::pi_v<float> * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float azimuth =
          2.0f * std::numbers::pi_v<float> * static_cast<float>(s) / static_cast<float>(segments);
      const Eigen::Vector3f n(std::sin(polar) * std::cos(azimuth),
                              std::sin(polar) * std::sin(azimuth), std::cos(polar));
      m.pointsLps.push_back(centre + radius * n);
      m.normals.push_back(n);
    }
  }
  addGridTriangles(m, segments, rings, false);
  return m;
}

}  // namespace flowlens::render
