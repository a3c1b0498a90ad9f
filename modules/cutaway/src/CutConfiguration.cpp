#include "flowlens/cutaway/CutConfiguration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "flowlens/core/Error.h"

namespace flowlens::cutaway {

std::string describe(const CutConfiguration& configuration) {
  std::ostringstream out;
  for (std::size_t i = 0; i < configuration.size(); ++i) {
    const auto& p = configuration[i];
    out << (i ? "; " : "") << cutShapeName(p.shape);
    for (int a = 0; a < 3; ++a)
      out << (a ? "x" : " ") << "[" << p.low[a] << "," << p.high[a] << ")";
  }
  return out.str();
}

std::string describeInWords(const CutConfiguration& configuration, const CutGrid& grid) {
  auto mm = [](double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", value);
    return std::string(text);
  };
  std::string words;
  for (std::size_t i = 0; i < configuration.size(); ++i) {
    const PlacedPrimitive p = place(configuration[i], grid);
    const Eigen::Vector3d size = 2.0 * p.halfSizeMm;
    words += i ? " and " : "";
    switch (p.shape) {
      case CutShape::Cuboid:
        words += "a box " + mm(size.x()) + " x " + mm(size.y()) + " x " + mm(size.z()) +
                 " mm (L x P x S)";
        break;
      case CutShape::Sphere:
        words += "a ball of " + mm(p.halfSizeMm.x()) + " mm radius";
        break;
      case CutShape::Cylinder:
        words += "a cylinder along S of " + mm(p.halfSizeMm.x()) + " mm radius and " +
                 mm(size.z()) + " mm long";
        break;
    }
    words += " about L " + mm(p.centreLps.x()) + ", P " + mm(p.centreLps.y()) + ", S " +
             mm(p.centreLps.z()) + " mm";
  }
  return words;
}

std::vector<CutConfiguration> neighbours(const CutConfiguration& configuration,
                                         const CutGrid& grid) {
  std::vector<CutConfiguration> out;
  for (std::size_t i = 0; i < configuration.size(); ++i)
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side)
        for (int step : {-1, 1}) {
          CutConfiguration moved = configuration;
          GridPrimitive& p = moved[i];
          int& face = side == 0 ? p.low[axis] : p.high[axis];
          face += step;
          if (p.low[axis] < 0 || p.high[axis] > grid.cells || p.low[axis] >= p.high[axis]) continue;
          out.push_back(std::move(moved));
        }
  return out;
}

std::vector<GridPrimitive> everyBox(CutShape shape, const CutGrid& grid) {
  // The intervals [low, high) of one axis.
  std::vector<std::pair<int, int>> spans;
  for (int low = 0; low < grid.cells; ++low)
    for (int high = low + 1; high <= grid.cells; ++high) spans.emplace_back(low, high);
  std::vector<GridPrimitive> boxes;
  for (const auto& [x0, x1] : spans)
    for (const auto& [y0, y1] : spans)
      for (const auto& [z0, z1] : spans) boxes.push_back({shape, {x0, y0, z0}, {x1, y1, z1}});
  return boxes;
}

CutGrid refined(const CutGrid& grid, int factor) {
  CutGrid out = grid;
  out.cells = grid.cells * factor;
  return out;
}

CutConfiguration refined(const CutConfiguration& configuration, int factor) {
  CutConfiguration out = configuration;
  for (auto& p : out)
    for (int a = 0; a < 3; ++a) {
      p.low[a] *= factor;
      p.high[a] *= factor;
    }
  return out;
}

PlacedPrimitive place(const GridPrimitive& primitive, const CutGrid& grid) {
  const Eigen::Vector3d cell = grid.cellMm();
  Eigen::Vector3d low, high;
  for (int a = 0; a < 3; ++a) {
    low[a] = grid.lowLps[a] + primitive.low[a] * cell[a];
    high[a] = grid.lowLps[a] + primitive.high[a] * cell[a];
  }
  PlacedPrimitive placed;
  placed.shape = primitive.shape;
  placed.centreLps = 0.5 * (low + high);
  const Eigen::Vector3d half = 0.5 * (high - low);
  switch (primitive.shape) {
    case CutShape::Sphere:
      placed.halfSizeMm = Eigen::Vector3d::Constant(half.minCoeff());
      break;
    case CutShape::Cylinder:
      placed.halfSizeMm = {std::min(half.x(), half.y()), std::min(half.x(), half.y()), half.z()};
      break;
    default:
      placed.halfSizeMm = half;
  }
  return placed;
}

double volumeMm3(const GridPrimitive& primitive, const CutGrid& grid) {
  const PlacedPrimitive p = place(primitive, grid);
  const Eigen::Vector3d h = p.halfSizeMm;
  double mm3 = 0.0;
  switch (p.shape) {
    case CutShape::Cuboid:
      mm3 = 8.0 * h.prod();
      break;
    case CutShape::Sphere:
      mm3 = 4.0 / 3.0 * std::numbers::pi * h.x() * h.x() * h.x();
      break;
    case CutShape::Cylinder:
      mm3 = std::numbers::pi * h.x() * h.x() * 2.0 * h.z();
      break;
    case CutShape::HalfSpace:
      throw InputError("a cutaway configuration holds cuboids, spheres and cylinders, not " +
                       cutShapeName(p.shape));
  }
  return mm3;
}

}  // namespace flowlens::cutaway
