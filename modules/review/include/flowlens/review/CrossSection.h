#pragma once
// A measurement plane seen face on: the reformatted (oblique) slice of a volume on the plane,
// the lumen's outline on it found from the vessel segmentation, and the plane a reader asks for
// with "perpendicular to the vessel here". In-plane coordinates are mm along the plane's axes
// (analysis::planeAxes) from its centre, the frame the lumen contour is stored in.

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "flowlens/analysis/FlowQuantification.h"
#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Geometry.h"
#include "flowlens/core/PatientSlice.h"
#include "flowlens/pipeline/CaseParameters.h"

namespace flowlens::review {

// A square of the plane about its centre, sampled on `sizePixels` x `sizePixels` points
// `pixelMm` apart. Pixel (column, row) 0, 0 is the top left: columns run along u, rows against
// v (v points up on screen).
struct CrossSectionGrid {
  Eigen::Vector3d centreLps = Eigen::Vector3d::Zero();
  analysis::PlaneAxes axes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  double pixelMm = 1.0;
  int sizePixels = 0;

  Eigen::Vector2d inPlaneAtPixel(double column, double row) const;
  Eigen::Vector2d pixelAt(const Eigen::Vector2d& inPlaneMm) const;  // (column, row)
  Eigen::Vector3d lpsAt(const Eigen::Vector2d& inPlaneMm) const;
  // The same pixels as a PatientSlice, for core's slice sampling.
  PatientSlice slice() const;
};

// The patient directions a vector points along, the largest first, for an oblique view's edges:
// the letter (L/R, P/A, S/I) of each component of at least a quarter of its length ("S" for
// (0, 0, 1), "AS" for (0, -0.8, 0.6)).
std::string directionLabel(const Eigen::Vector3d& lps);

// Where a plane's lumen is in the patient (LPS mm), for drawing it in 3D: its contour's points,
// or, without one, `rimPoints` points round its disk.
std::vector<Eigen::Vector3d> planeOutlineLps(const pipeline::MeasurementPlaneParameters& plane,
                                             int rimPoints = 48);

// The grid a cross-section view shows: the plane's disk with a margin (1.25 radii either side of
// the centre), at half the study's finest spacing.
CrossSectionGrid crossSectionGrid(const pipeline::MeasurementPlaneParameters& plane,
                                  const VolumeGeometry& study);

// A volume (one value per voxel of `study`) on the grid's pixels, row after row, as core's
// sampleSlice reads a slice (trilinear; NaN outside the volume).
std::vector<float> sampleOnGrid(const CrossSectionGrid& grid, const VolumeGeometry& study,
                                const float* values);
// The velocity along the plane's normal (cm/s) in `frame` on the grid's pixels (NaN outside).
std::vector<float> throughPlaneVelocityOnGrid(const CrossSectionGrid& grid, const FlowSeries& study,
                                              std::size_t frame, const Eigen::Vector3d& normalLps);

// The lumen's outline on the plane: along `points` rays from the centre (evenly turned, the first
// along u), where the vessel wall is first crossed, but not beyond the plane's radius. The wall
// is where the vessel mask (0 and 1, trilinear) falls below 0.5: halfway between a lumen voxel
// and its neighbour outside, so the area is unbiased. The radii are then smoothed round the
// outline ([1 2 1] / 4), which takes off the voxels' staircase and leaves a circle as it is (a
// Gaussian blur of the mask, as the 3D surface has, would shrink it: 3 % of the area of an
// 11 mm tube at 2 mm voxels). A star-shaped outline: a branch behind the lumen's wall is not
// followed. Throws InputError when the plane's centre is not in the vessel.
constexpr int kLumenContourPoints = 32;
std::vector<Eigen::Vector2d> lumenContour(const pipeline::MeasurementPlaneParameters& plane,
                                          const VolumeGeometry& study,
                                          const std::vector<std::uint8_t>& vessel,
                                          int points = kLumenContourPoints);

// The plane across the vessel at `cursorLps`: its normal the main axis of the blood's velocity
// (the principal direction of v v^T summed over the vessel's voxels within kVesselAxisRadiusMm
// over every frame, so that flow reversal does not cancel it), centred on the lumen's outline
// (once re-aimed from there), its disk a little larger than the lumen, its lumen contour found
// (lumenContour), and its normal along the net flow. Throws InputError when the cursor is not in
// the vessel or the vessel has no flow there.
constexpr double kVesselAxisRadiusMm = 8.0;
pipeline::MeasurementPlaneParameters planePerpendicularToVessel(
    const Eigen::Vector3d& cursorLps, const FlowSeries& corrected,
    const std::vector<std::uint8_t>& vessel, double rrIntervalMs);

// `plane` turned about its centre by the rotation that takes `fromLps` to `toLps` seen from the
// centre about the axis `axisLps` (a slice's normal: a handle dragged in a slice view), with its
// lumen contour found again on the new plane (none, so that the vessel mask is the lumen, when
// the centre is not in the vessel).
pipeline::MeasurementPlaneParameters planeTurned(const pipeline::MeasurementPlaneParameters& plane,
                                                 const Eigen::Vector3d& axisLps,
                                                 const Eigen::Vector3d& fromLps,
                                                 const Eigen::Vector3d& toLps,
                                                 const VolumeGeometry& study,
                                                 const std::vector<std::uint8_t>& vessel);

}  // namespace flowlens::review
