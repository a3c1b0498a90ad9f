#pragma once
// The blood velocity along a surface, for the flow texture (thesis chapter 9) on vessel walls,
// vortex surfaces or any other triangle mesh of the study, and a distance along the surface to
// colour it by.

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/TriangleMesh.h"

namespace flowlens::analysis {

// At each vertex of `mesh`, the velocity at the point `insetMm` inside the surface (against
// the outward normal: for a vessel wall, into the lumen, past the slow layer and the partial
// volume at the wall; 0 for a surface inside the flow), trilinear in space and linear in time
// at the continuous frame index `frame` (cyclic: frame 0 follows the last; frames equally
// spaced), with its component along the normal removed. cm/s, LPS; zero outside the grid.
// Throws InputError for a frame outside [0, frames) or a negative inset.
std::vector<Eigen::Vector3f> surfaceVelocity(const FlowSeries& series, const TriangleMesh& mesh,
                                             double frame, double insetMm);

// Where the CLI and the workstation sample a vessel wall's velocity: one voxel (the grid's
// smallest spacing) inside, mm.
double defaultWallInsetMm(const FlowSeries& series);

// At each vertex, when in the cycle the speed of surfaceVelocity(series, mesh, frame, insetMm)
// peaks: the arrival of the systolic wave, whose delay along a vessel is the pulse wave's. A
// trigger time, ms after the R wave: the largest frame's, moved between frames by the parabola
// through it and its two neighbours (cyclic), within [first trigger time, that + cycleLengthMs).
std::vector<float> peakSpeedTimeMs(const FlowSeries& series, const TriangleMesh& mesh,
                                   double insetMm);
// The cardiac cycle the frames cover: frames x their mean spacing, ms (0 for one frame).
double cycleLengthMs(const FlowSeries& series);

// The vertex of `mesh` nearest to `lps` (mm). Throws InputError for a mesh without points.
std::uint32_t nearestVertex(const TriangleMesh& mesh, const Eigen::Vector3f& lps);

// The shortest distance along the mesh's edges from the nearest of `seeds` (vertex indices) to
// each vertex, mm; +infinity where no edge path reaches. An upper bound of the geodesic
// distance that approaches it as the mesh is refined.
std::vector<float> edgeDistanceMm(const TriangleMesh& mesh,
                                  const std::vector<std::uint32_t>& seeds);

}  // namespace flowlens::analysis
