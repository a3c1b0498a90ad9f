#pragma once
// A triangle surface in patient coordinates (LPS, mm) with per-vertex unit normals.

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <vector>

namespace flowlens {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> pointsLps;
  std::vector<Eigen::Vector3f> normals;  // per point, unit, pointing out of the enclosed region
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

}  // namespace flowlens
