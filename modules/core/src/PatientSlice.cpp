#include "flowlens/core/PatientSlice.h"

#include <cmath>
#include <limits>

namespace flowlens {
namespace {

// The screen's right and down directions in LPS for each orientation.
struct ScreenAxes {
  Eigen::Vector3d right, down;
  std::array<std::string, 4> labels;  // left, right, top, bottom
};

ScreenAxes screenAxes(SliceOrientation o) {
  switch (o) {
    case SliceOrientation::Axial:  // from the feet: +L to the right, +P down
      return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), {"R", "L", "A", "P"}};
    case SliceOrientation::Coronal:  // from the front: +L to the right, -S down
      return {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ(), {"R", "L", "S", "I"}};
    case SliceOrientation::Sagittal:  // from the left: +P to the right, -S down
      return {Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ(), {"A", "P", "S", "I"}};
  }
  return {};
}

}  // namespace

std::string sliceOrientationName(SliceOrientation o) {
  switch (o) {
    case SliceOrientation::Axial:
      return "axial";
    case SliceOrientation::Coronal:
      return "coronal";
    case SliceOrientation::Sagittal:
      return "sagittal";
  }
  return "";
}

Eigen::Vector3d PatientSlice::lpsAt(double column, double row) const {
  return topLeftLps + column * columnStepLps + row * rowStepLps;
}

Eigen::Vector2d PatientSlice::pixelOf(const Eigen::Vector3d& lps) const {
  const Eigen::Vector3d d = lps - topLeftLps;
  return {d.dot(columnStepLps) / columnStepLps.squaredNorm(),
          d.dot(rowStepLps) / rowStepLps.squaredNorm()};
}

std::array<std::string, 4> PatientSlice::edgeLabels() const {
  return screenAxes(orientation).labels;
}

Eigen::Vector3d PatientSlice::awayLps() const {
  return columnStepLps.cross(rowStepLps).normalized();
}

std::string PatientSlice::awayLabel() const {
  switch (orientation) {
    case SliceOrientation::Axial:
      return "S";
    case SliceOrientation::Coronal:
      return "P";
    case SliceOrientation::Sagittal:
      return "R";
  }
  return "";
}

SliceVelocity sampleSliceVelocity(const VolumeGeometry& grid,
                                  const std::array<const float*, 3>& velocityLps,
                                  const PatientSlice& slice) {
  std::array<std::vector<float>, 3> lps;
  for (int a = 0; a < 3; ++a) lps[a] = sampleSlice(grid, velocityLps[a], slice);
  const Eigen::Vector3d right = slice.columnStepLps.normalized();
  const Eigen::Vector3d down = slice.rowStepLps.normalized();
  const Eigen::Vector3d away = slice.awayLps();
  SliceVelocity out;
  const std::size_t n = lps[0].size();
  out.right.resize(n);
  out.down.resize(n);
  out.away.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const Eigen::Vector3d v(lps[0][p], lps[1][p], lps[2][p]);
    out.right[p] = static_cast<float>(v.dot(right));
    out.down[p] = static_cast<float>(v.dot(down));
    out.away[p] = static_cast<float>(v.dot(away));
  }
  return out;
}

PatientSlice slicePlane(const VolumeGeometry& grid, SliceOrientation orientation,
                        const Eigen::Vector3d& cursorLps) {
  const ScreenAxes axes = screenAxes(orientation);
  PatientSlice s;
  s.orientation = orientation;
  s.pixelMm = grid.spacingMm.minCoeff();
  // The extent of the grid's corners along the screen's axes.
  double lowRight = std::numeric_limits<double>::infinity(), highRight = -lowRight;
  double lowDown = lowRight, highDown = -lowRight;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d ijk((corner & 1) ? grid.size[0] - 1 : 0,
                              (corner & 2) ? grid.size[1] - 1 : 0,
                              (corner & 4) ? grid.size[2] - 1 : 0);
    const Eigen::Vector3d p = grid.lpsFromIjk(ijk);
    lowRight = std::min(lowRight, p.dot(axes.right));
    highRight = std::max(highRight, p.dot(axes.right));
    lowDown = std::min(lowDown, p.dot(axes.down));
    highDown = std::max(highDown, p.dot(axes.down));
  }
  s.width = static_cast<int>(std::floor((highRight - lowRight) / s.pixelMm)) + 1;
  s.height = static_cast<int>(std::floor((highDown - lowDown) / s.pixelMm)) + 1;
  s.columnStepLps = axes.right * s.pixelMm;
  s.rowStepLps = axes.down * s.pixelMm;
  const Eigen::Vector3d normal = axes.right.cross(axes.down);
  s.topLeftLps = lowRight * axes.right + lowDown * axes.down + cursorLps.dot(normal) * normal;
  return s;
}

std::vector<float> sampleSlice(const VolumeGeometry& g, const float* values,
                               const PatientSlice& slice) {
  std::vector<float> out(static_cast<std::size_t>(slice.width) * slice.height,
                         std::numeric_limits<float>::quiet_NaN());
  for (int row = 0; row < slice.height; ++row) {
    for (int column = 0; column < slice.width; ++column) {
      const Eigen::Vector3d x = g.ijkFromLps(slice.lpsAt(column, row));
      bool inside = true;
      std::array<int, 3> base{};
      std::array<double, 3> t{};
      for (int a = 0; a < 3; ++a) {
        // Within half a voxel of the outer centres counts as inside (clamped to the edge).
        if (x[a] < -0.5 || x[a] > g.size[a] - 0.5) inside = false;
        const double c = std::clamp(x[a], 0.0, static_cast<double>(g.size[a] - 1));
        base[a] = std::min(static_cast<int>(std::floor(c)), std::max(g.size[a] - 2, 0));
        t[a] = g.size[a] > 1 ? c - base[a] : 0.0;
      }
      if (!inside) continue;
      double sum = 0.0;
      for (int corner = 0; corner < 8; ++corner) {
        double w = 1.0;
        std::array<int, 3> at{};
        for (int a = 0; a < 3; ++a) {
          const int step = (corner >> a) & 1;
          at[a] = std::min(base[a] + step, g.size[a] - 1);
          w *= step ? t[a] : 1.0 - t[a];
        }
        if (w != 0.0) sum += w * values[g.linearIndex(at[0], at[1], at[2])];
      }
      out[static_cast<std::size_t>(row) * slice.width + column] = static_cast<float>(sum);
    }
  }
  return out;
}

std::vector<std::int64_t> nearestVoxels(const VolumeGeometry& g, const PatientSlice& slice) {
  std::vector<std::int64_t> out(static_cast<std::size_t>(slice.width) * slice.height, -1);
  for (int row = 0; row < slice.height; ++row)
    for (int column = 0; column < slice.width; ++column) {
      const Eigen::Vector3d x = g.ijkFromLps(slice.lpsAt(column, row));
      std::array<int, 3> ijk{};
      bool inside = true;
      for (int a = 0; a < 3; ++a) {
        ijk[a] = static_cast<int>(std::lround(x[a]));
        inside = inside && ijk[a] >= 0 && ijk[a] < g.size[a];
      }
      if (inside)
        out[static_cast<std::size_t>(row) * slice.width + column] =
            static_cast<std::int64_t>(g.linearIndex(ijk[0], ijk[1], ijk[2]));
    }
  return out;
}

}  // namespace flowlens
