#include "flowlens/review/CrossSection.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "flowlens/core/Error.h"
#include "flowlens/pipeline/PlaneFlow.h"

namespace flowlens::review {
namespace {

constexpr double kGridRadii = 1.25;          // the cross-section's half width, in disk radii
constexpr double kLumenSearchRadiusMm = 40;  // how far "perpendicular here" looks for the wall

std::string positionText(const Eigen::Vector3d& lps) {
  char text[96];
  std::snprintf(text, sizeof text, "L %.1f, P %.1f, S %.1f mm", lps.x(), lps.y(), lps.z());
  return text;
}

// The mask as 0 and 1, to be read between voxels.
FloatVolume indicatorOf(const std::vector<std::uint8_t>& vessel) {
  return FloatVolume(vessel.begin(), vessel.end());
}

// Whether `lps` is in the vessel: `wall` (0..1, trilinear) is 0.5 or more there.
bool inVessel(const VolumeGeometry& g, const FloatVolume& wall, const Eigen::Vector3d& lps) {
  return sampleTrilinear(g, wall.data(), g.ijkFromLps(lps)) >= 0.5;
}

// The outline along rays from the plane's centre where `wall` (0..1, trilinear) falls below 0.5.
std::vector<Eigen::Vector2d> outlineOn(const pipeline::MeasurementPlaneParameters& plane,
                                       const VolumeGeometry& g, const FloatVolume& wall,
                                       int points) {
  auto valueAt = [&](const Eigen::Vector3d& lps) {
    return sampleTrilinear(g, wall.data(), g.ijkFromLps(lps));
  };
  if (!inVessel(g, wall, plane.centreLpsMm))
    throw InputError("the plane's centre (" + positionText(plane.centreLpsMm) +
                     ") is not in the vessel: no lumen to outline");
  const auto axes = analysis::planeAxes(plane.normalLps.normalized());
  const double step = 0.25 * g.spacingMm.minCoeff();
  std::vector<Eigen::Vector2d> contour;
  for (int p = 0; p < points; ++p) {
    const double angle = 2.0 * std::numbers::pi * p / points;
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    const Eigen::Vector3d along = direction.x() * axes.u + direction.y() * axes.v;
    double radius = plane.radiusMm, previous = valueAt(plane.centreLpsMm);
    for (double t = step; t <= plane.radiusMm; t += step) {
      const double value = valueAt(plane.centreLpsMm + t * along);
      if (value < 0.5) {  // the wall lies between t - step and t, where the value crosses 0.5
        radius = t - step + step * (previous - 0.5) / (previous - value);
        break;
      }
      previous = value;
    }
    contour.push_back(radius * direction);
  }
  std::vector<Eigen::Vector2d> smoothed(contour.size());
  for (std::size_t p = 0; p < contour.size(); ++p) {
    const auto& before = contour[(p + contour.size() - 1) % contour.size()];
    const auto& after = contour[(p + 1) % contour.size()];
    const double radius = 0.25 * (before.norm() + 2.0 * contour[p].norm() + after.norm());
    smoothed[p] = radius * contour[p].normalized();
  }
  return smoothed;
}

// The main axis of the blood's velocity about `at` (see planePerpendicularToVessel).
Eigen::Vector3d vesselAxisAt(const Eigen::Vector3d& at, const FlowSeries& s,
                             const std::vector<std::uint8_t>& vessel) {
  const auto& g = s.geometry;
  const Eigen::Vector3d centre = g.ijkFromLps(at);
  const int reach = static_cast<int>(std::ceil(kVesselAxisRadiusMm / g.spacingMm.minCoeff()));
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (int k = static_cast<int>(centre[2]) - reach; k <= static_cast<int>(centre[2]) + reach; ++k)
    for (int j = static_cast<int>(centre[1]) - reach; j <= static_cast<int>(centre[1]) + reach; ++j)
      for (int i = static_cast<int>(centre[0]) - reach; i <= static_cast<int>(centre[0]) + reach;
           ++i) {
        if (i < 0 || j < 0 || k < 0 || i >= g.size[0] || j >= g.size[1] || k >= g.size[2]) continue;
        const std::size_t voxel = g.linearIndex(i, j, k);
        if (!vessel[voxel] ||
            (g.lpsFromIjk(Eigen::Vector3d(i, j, k)) - at).norm() > kVesselAxisRadiusMm)
          continue;
        for (std::size_t f = 0; f < s.frameCount(); ++f) {
          const Eigen::Vector3d v(s.velocityCmS[f][0][voxel], s.velocityCmS[f][1][voxel],
                                  s.velocityCmS[f][2][voxel]);
          sum += v * v.transpose();
        }
      }
  if (!(sum.trace() > 0.0))
    throw InputError("no flow in the vessel about " + positionText(at) +
                     ": a plane across the vessel needs the blood's direction");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(sum);
  return eigen.eigenvectors().col(2).normalized();  // the largest eigenvalue's
}

// The centroid of a closed polygon (its area's), or its first point when it has no area.
Eigen::Vector2d centroidOf(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0.0;
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const double cross = polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
    area += cross;
    weighted += cross * (polygon[j] + polygon[i]);
  }
  return std::abs(area) > 1e-12 ? Eigen::Vector2d(weighted / (3.0 * area)) : polygon.front();
}

}  // namespace

std::string directionLabel(const Eigen::Vector3d& lps) {
  const Eigen::Vector3d unit = lps.normalized();
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(unit[a]) > std::abs(unit[b]); });
  const char* letters[3][2] = {{"L", "R"}, {"P", "A"}, {"S", "I"}};
  std::string label;
  for (const int axis : order)
    if (std::abs(unit[axis]) >= 0.25) label += letters[axis][unit[axis] < 0 ? 1 : 0];
  return label;
}

std::vector<Eigen::Vector3d> planeOutlineLps(const pipeline::MeasurementPlaneParameters& plane,
                                             int rimPoints) {
  const auto axes = analysis::planeAxes(plane.normalLps.normalized());
  std::vector<Eigen::Vector2d> outline = plane.lumenContourMm;
  if (outline.empty())
    for (int p = 0; p < rimPoints; ++p) {
      const double angle = 2.0 * std::numbers::pi * p / rimPoints;
      outline.emplace_back(plane.radiusMm * std::cos(angle), plane.radiusMm * std::sin(angle));
    }
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : outline)
    points.push_back(plane.centreLpsMm + p.x() * axes.u + p.y() * axes.v);
  return points;
}

Eigen::Vector2d CrossSectionGrid::inPlaneAtPixel(double column, double row) const {
  const double middle = 0.5 * (sizePixels - 1);
  return {(column - middle) * pixelMm, (middle - row) * pixelMm};
}

Eigen::Vector2d CrossSectionGrid::pixelAt(const Eigen::Vector2d& p) const {
  const double middle = 0.5 * (sizePixels - 1);
  return {middle + p.x() / pixelMm, middle - p.y() / pixelMm};
}

Eigen::Vector3d CrossSectionGrid::lpsAt(const Eigen::Vector2d& p) const {
  return centreLps + p.x() * axes.u + p.y() * axes.v;
}

PatientSlice CrossSectionGrid::slice() const {
  PatientSlice s;
  s.width = s.height = sizePixels;
  s.pixelMm = pixelMm;
  s.topLeftLps = lpsAt(inPlaneAtPixel(0, 0));
  s.columnStepLps = pixelMm * axes.u;  // columns along u, rows down: against v
  s.rowStepLps = -pixelMm * axes.v;
  return s;
}

CrossSectionGrid crossSectionGrid(const pipeline::MeasurementPlaneParameters& plane,
                                  const VolumeGeometry& study) {
  CrossSectionGrid grid;
  grid.centreLps = plane.centreLpsMm;
  grid.axes = analysis::planeAxes(plane.normalLps.normalized());
  grid.pixelMm = 0.5 * study.spacingMm.minCoeff();
  grid.sizePixels = 1 + 2 * static_cast<int>(std::ceil(kGridRadii * plane.radiusMm / grid.pixelMm));
  return grid;
}

std::vector<float> sampleOnGrid(const CrossSectionGrid& grid, const VolumeGeometry& study,
                                const float* values) {
  return sampleSlice(study, values, grid.slice());
}

std::vector<float> throughPlaneVelocityOnGrid(const CrossSectionGrid& grid, const FlowSeries& s,
                                              std::size_t frame, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d n = normal.normalized();
  std::vector<float> out(static_cast<std::size_t>(grid.sizePixels) * grid.sizePixels, 0.0f);
  for (int c = 0; c < 3; ++c) {
    const auto component = sampleOnGrid(grid, s.geometry, s.velocityCmS[frame][c].data());
    for (std::size_t p = 0; p < out.size(); ++p)
      out[p] += static_cast<float>(n[c]) * component[p];  // NaN outside stays NaN
  }
  return out;
}

std::vector<Eigen::Vector2d> lumenContour(const pipeline::MeasurementPlaneParameters& plane,
                                          const VolumeGeometry& study,
                                          const std::vector<std::uint8_t>& vessel, int points) {
  return outlineOn(plane, study, indicatorOf(vessel), points);
}

pipeline::MeasurementPlaneParameters planePerpendicularToVessel(
    const Eigen::Vector3d& cursorLps, const FlowSeries& corrected,
    const std::vector<std::uint8_t>& vessel, double rrIntervalMs) {
  const auto& g = corrected.geometry;
  const FloatVolume wall = indicatorOf(vessel);
  if (!inVessel(g, wall, cursorLps))
    throw InputError("the cursor (" + positionText(cursorLps) +
                     ") is not in the vessel: click in the lumen first");
  pipeline::MeasurementPlaneParameters plane;
  plane.centreLpsMm = cursorLps;
  plane.radiusMm = kLumenSearchRadiusMm;
  // Aimed from the cursor, then again from the middle of the lumen it found.
  for (int pass = 0; pass < 2; ++pass) {
    plane.normalLps = vesselAxisAt(plane.centreLpsMm, corrected, vessel);
    const auto contour = outlineOn(plane, g, wall, kLumenContourPoints);
    const auto axes = analysis::planeAxes(plane.normalLps);
    const Eigen::Vector2d middle = centroidOf(contour);
    const Eigen::Vector3d centred = plane.centreLpsMm + middle.x() * axes.u + middle.y() * axes.v;
    if (inVessel(g, wall, centred)) plane.centreLpsMm = centred;
  }
  plane.radiusMm = kLumenSearchRadiusMm;
  plane.lumenContourMm = outlineOn(plane, g, wall, kLumenContourPoints);
  double widest = 0.0;
  for (const auto& point : plane.lumenContourMm) widest = std::max(widest, point.norm());
  plane.radiusMm = widest + g.spacingMm.maxCoeff();
  return pipeline::alongNetFlow(plane, corrected, vessel, rrIntervalMs);
}

pipeline::MeasurementPlaneParameters planeTurned(const pipeline::MeasurementPlaneParameters& plane,
                                                 const Eigen::Vector3d& axisLps,
                                                 const Eigen::Vector3d& fromLps,
                                                 const Eigen::Vector3d& toLps,
                                                 const VolumeGeometry& study,
                                                 const std::vector<std::uint8_t>& vessel) {
  const Eigen::Vector3d axis = axisLps.normalized();
  auto across = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - plane.centreLpsMm;
    return Eigen::Vector3d(d - d.dot(axis) * axis);
  };
  const Eigen::Vector3d a = across(fromLps), b = across(toLps);
  pipeline::MeasurementPlaneParameters turned = plane;
  if (a.norm() < 1e-9 || b.norm() < 1e-9) return turned;
  const double angle = std::atan2(axis.dot(a.cross(b)), a.dot(b));
  turned.normalLps = (Eigen::AngleAxisd(angle, axis) * plane.normalLps).normalized();
  turned.lumenContourMm.clear();
  try {
    turned.lumenContourMm = lumenContour(turned, study, vessel);
  } catch (const InputError&) {
    // the centre is outside the vessel: the mask is the lumen
  }
  return turned;
}

}  // namespace flowlens::review
