#pragma once
// Voxel grid geometry in DICOM patient coordinates (LPS, millimetres).

#include <Eigen/Dense>
#include <array>
#include <cstddef>
#include <utility>

namespace flowlens {

// A regular grid: origin is the centre of voxel (0,0,0); the columns of `direction` are the unit
// vectors of the i, j and k voxel axes in LPS; spacing is in mm along i, j, k.
struct VolumeGeometry {
  std::array<int, 3> size{0, 0, 0};
  Eigen::Vector3d spacingMm{1.0, 1.0, 1.0};
  Eigen::Vector3d originLps{0.0, 0.0, 0.0};
  Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();

  std::size_t voxelCount() const { return static_cast<std::size_t>(size[0]) * size[1] * size[2]; }
  // Linear index with i fastest (the order of .vti files and of DICOM rows within a slice).
  std::size_t linearIndex(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(size[0]) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(size[1]) * k);
  }
  // The voxel index (i, j, k) of a linear index: the inverse of linearIndex.
  std::array<int, 3> ijkOf(std::size_t index) const {
    const auto nx = static_cast<std::size_t>(size[0]), ny = static_cast<std::size_t>(size[1]);
    return {static_cast<int>(index % nx), static_cast<int>((index / nx) % ny),
            static_cast<int>(index / (nx * ny))};
  }
  // Position (mm, LPS) of a continuous voxel index.
  Eigen::Vector3d lpsFromIjk(const Eigen::Vector3d& ijk) const;
  // Position (mm, LPS) of the centre of the voxel at a linear index.
  Eigen::Vector3d lpsOfVoxel(std::size_t index) const {
    const auto ijk = ijkOf(index);
    return lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2]));
  }
  // Continuous voxel index of a position (mm, LPS).
  Eigen::Vector3d ijkFromLps(const Eigen::Vector3d& lps) const;
  // Axis-aligned bounding box in LPS of the voxel centres: {lowest corner, highest corner}.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> boundingBoxLps() const;
};

// A volume (i fastest, grid.voxelCount() values) at a continuous voxel index, by trilinear
// interpolation; corners outside the grid count as 0.
double sampleTrilinear(const VolumeGeometry& grid, const float* values, const Eigen::Vector3d& ijk);

// The corners of a continuous voxel index's cell on the grid with their trilinear weights
// (those off the grid or of weight 0 left out): for a sample that reads only some voxels (those
// of a mask) and renormalises the weights.
struct TrilinearCorner {
  std::size_t voxel;
  double weight;
};
struct TrilinearCorners {
  std::array<TrilinearCorner, 8> corners;
  int count = 0;
};
TrilinearCorners trilinearCorners(const VolumeGeometry& grid, const Eigen::Vector3d& ijk);

// A rotation from Euler angles in degrees about the L, P and S axes (applied in that order).
Eigen::Matrix3d rotationFromLpsAnglesDeg(double aboutL, double aboutP, double aboutS);

}  // namespace flowlens
