#pragma once
// Slices through a volume in patient orientation, as radiologists read them, whatever the
// acquisition's grid: axial seen from the feet (the patient's right on the screen's left,
// anterior up), coronal seen from the front (right on the left, superior up), sagittal seen
// from the patient's left (anterior on the left, superior up).

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "flowlens/core/Geometry.h"

namespace flowlens {

enum class SliceOrientation { Axial, Coronal, Sagittal };

std::string sliceOrientationName(SliceOrientation o);  // "axial", "coronal", "sagittal"

// A plane of square pixels in LPS: pixel (column, row) is at topLeftLps + column * columnStepLps +
// row * rowStepLps (pixel centres, row 0 at the top of the screen).
struct PatientSlice {
  SliceOrientation orientation = SliceOrientation::Axial;
  int width = 0, height = 0;
  double pixelMm = 1.0;
  Eigen::Vector3d topLeftLps = Eigen::Vector3d::Zero();
  Eigen::Vector3d columnStepLps = Eigen::Vector3d::UnitX();  // pixelMm long
  Eigen::Vector3d rowStepLps = Eigen::Vector3d::UnitY();

  Eigen::Vector3d lpsAt(double column, double row) const;
  // The (column, row) where `lps` projects onto the plane.
  Eigen::Vector2d pixelOf(const Eigen::Vector3d& lps) const;
  // The patient direction at the screen's left, right, top and bottom edges ("R", "L", "A",
  // "P" for axial).
  std::array<std::string, 4> edgeLabels() const;
  // The unit normal away from the viewer (S for axial, P for coronal, R for sagittal) and its
  // patient direction's letter.
  Eigen::Vector3d awayLps() const;
  std::string awayLabel() const;
};

// The slice of `orientation` through `cursorLps` that covers the grid's bounding box, with
// pixels as large as the grid's smallest spacing.
PatientSlice slicePlane(const VolumeGeometry& grid, SliceOrientation orientation,
                        const Eigen::Vector3d& cursorLps);

// A scalar volume (i fastest, grid.voxelCount() values) sampled on the slice by trilinear
// interpolation; NaN outside the grid.
std::vector<float> sampleSlice(const VolumeGeometry& grid, const float* values,
                               const PatientSlice& slice);

// The velocity (three LPS component volumes, cm/s) sampled on the slice like sampleSlice, as
// components along the screen's right, down and away from the viewer (awayLps), cm/s.
struct SliceVelocity {
  std::vector<float> right, down, away;
};
SliceVelocity sampleSliceVelocity(const VolumeGeometry& grid,
                                  const std::array<const float*, 3>& velocityLps,
                                  const PatientSlice& slice);

// The linear index of each pixel's nearest voxel (row by row), -1 outside the grid.
std::vector<std::int64_t> nearestVoxels(const VolumeGeometry& grid, const PatientSlice& slice);

}  // namespace flowlens
