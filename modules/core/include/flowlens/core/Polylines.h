#pragma once
// Polylines in patient coordinates (LPS, mm), e.g. vortex core lines.

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace flowlens {

struct PolylineSet {
  std::vector<Eigen::Vector3f> pointsLps;
  std::vector<std::vector<std::uint32_t>> lines;  // point indices, in order along each line
};

}  // namespace flowlens
