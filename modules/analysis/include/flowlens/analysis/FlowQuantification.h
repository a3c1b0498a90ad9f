#pragma once
// Flow through a plane: flow rate (ml/s) per frame, stroke volume, forward and backward volume
// (ml), the regurgitant fraction over the cycle and the peak through-plane velocity (cm/s).

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <vector>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::analysis {

// The in-plane axes (u, v) of a plane with unit normal n: orthonormal, u x v = n, and fixed by n
// alone (u is n x L, or n x P when n is within 26 degrees of L), so that a contour given in them
// means the same wherever it is read. In-plane coordinates (mm) are along u and v from the
// plane's centre.
struct PlaneAxes {
  Eigen::Vector3d u, v;
};
PlaneAxes planeAxes(const Eigen::Vector3d& unitNormalLps);

// Whether in-plane point `p` (mm) lies inside the closed polygon `contour` (even-odd rule).
bool insideContour(const std::vector<Eigen::Vector2d>& contour, const Eigen::Vector2d& p);

// A measurement plane: a disk with centre and unit normal in LPS (mm). The normal's sign does
// not matter: forward is the way the net flow over the cycle goes. The lumen on it is the
// polygon `lumenContourMm` (in-plane coordinates, planeAxes) when it has 3 points or more; else
// `mask` (optional, per voxel: nearest voxel); else the whole disk.
struct MeasurementPlane {
  Eigen::Vector3d centreLps = Eigen::Vector3d::Zero();
  Eigen::Vector3d normalLps = Eigen::Vector3d::UnitZ();
  double radiusMm = 20.0;
  const std::vector<std::uint8_t>* mask = nullptr;
  const std::vector<Eigen::Vector2d>* lumenContourMm = nullptr;
};

// Below this net flow share (FlowThroughPlane::netFlowShare) a plane's forward direction is not
// to be trusted: it lies along the vessel or across vessels of opposite flow. A plane square to
// a vessel with a regurgitant fraction of 80 % still gives 0.11.
constexpr double kNetFlowWarningFraction = 0.1;

// The points a plane's flow is integrated over: its lumen's points on a square grid of the disk,
// of step min(spacing) / 4, each standing for step^2 of area.
struct PlaneSamples {
  std::vector<Eigen::Vector3d> ijk;           // continuous voxel index of each point
  std::vector<std::array<int, 2>> gridIndex;  // its place on the disk's grid (u, v steps)
  std::vector<std::size_t> nearestVoxel;      // SIZE_MAX off the grid
  double areaPerPointMm2 = 0.0;
};
PlaneSamples planeSamples(const VolumeGeometry& grid, const MeasurementPlane& plane);

struct FlowThroughPlane {
  // Everything below is in the forward sense: along forwardDirectionLps.
  Eigen::Vector3d forwardDirectionLps = Eigen::Vector3d::UnitZ();
  bool forwardAlongGivenNormal = true;  // false: the given normal pointed upstream
  std::vector<double> flowRateMlS;      // per frame, ml/s (negative: backward)
  double lumenAreaMm2 = 0.0;            // of the disk's points in the lumen
  double strokeVolumeMl = 0.0;          // net volume over one RR interval, ml (>= 0)
  double forwardVolumeMl = 0.0;         // over the frames of forward flow, ml
  double backwardVolumeMl = 0.0;        // over the frames of backward flow, ml (>= 0)
  double regurgitantFraction = 0.0;     // backward / forward volume (0 without forward flow)
  double peakFlowRateMlS = 0.0;         // largest forward flow rate (0 when never forward)
  // The largest forward through-plane velocity that at least 3 of a plus-shaped patch of 5
  // points one voxel apart in the lumen reach, each point reading its nearest voxel (the
  // in-plane form of FlowMetrics.h's rule), per frame and over the cycle, cm/s.
  std::vector<double> peakThroughPlaneVelocityCmSPerFrame;
  double peakThroughPlaneVelocityCmS = 0.0;
  // |integral of v . n| / integral of |v| over the disk's points and the cycle: 1 when all the
  // blood there crosses square to the plane one way, cos(angle) when it crosses obliquely, near
  // 0 when it flows along the plane or opposite flows cancel; 0 without flow.
  double netFlowShare = 0.0;
  bool netFlowNearZero() const { return netFlowShare < kNetFlowWarningFraction; }
};

// Integrates v . n over the disk on a square grid of step min(spacing) / 4, with trilinear
// interpolation of the velocity (cm/s); 1 cm/s over 1 mm^2 is 0.01 ml/s. The stroke volume sums
// flow rate x frame duration over the periodic cycle (frame duration from the trigger times and
// `rrIntervalMs`). Throws InputError for a degenerate plane or an RR interval shorter than the
// last trigger time.
FlowThroughPlane flowThroughPlane(const FlowSeries& series, const MeasurementPlane& plane,
                                  double rrIntervalMs);

}  // namespace flowlens::analysis
