#pragma once
// Particle traces through the measured velocity (docs/methods/particle-traces.md): streamlines
// of one frame and pathlines over the cardiac cycle. Both integrate with the classic fourth-order
// Runge-Kutta method in LPS mm. The velocity is tricubic (or trilinear) in space and, for
// pathlines, linear in
// time between frames, periodic over the RR interval (the last frame joins the first of the
// next beat). A trace stops at the vessel wall (its points all lie in the lumen), after its
// duration or length, where the flow stands still, or at its point budget, which bounds the work.

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "flowlens/analysis/FlowQuantification.h"
#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Polylines.h"
#include "flowlens/core/Progress.h"

namespace flowlens::analysis {

// How the velocity is read between voxel centres: tricubic (Catmull-Rom, the default), exact for
// quadratic profiles, or trilinear, which reads a curved profile low between voxel centres (on
// an oblique Womersley tube its particles fall 0.7 voxel behind over a cycle, the tricubic ones
// under 0.1 but within a voxel of the wall; docs/methods/particle-traces.md).
enum class SpatialInterpolation { Cubic, Trilinear };

// A study's velocity (cm/s, LPS) at any point of its grid and any time of the cycle.
class VelocityField {
 public:
  // `lumen`: per voxel, nonzero inside (nullptr: the whole grid is lumen). The series must
  // outlive the field; the frames' trigger times are read as given, the period is rrIntervalMs.
  VelocityField(const FlowSeries& series, double rrIntervalMs,
                const std::vector<std::uint8_t>* lumen = nullptr,
                SpatialInterpolation interpolation = SpatialInterpolation::Cubic);
  Eigen::Vector3d inFrameCmS(const Eigen::Vector3d& lps, std::size_t frame) const;
  // Between the two frames around `timeMs` (taken modulo the period), linearly.
  Eigen::Vector3d atTimeCmS(const Eigen::Vector3d& lps, double timeMs) const;
  // Inside the grid's voxel centres and, with a lumen, where its trilinear value is 1/2 or more.
  bool inLumen(const Eigen::Vector3d& lps) const;
  double periodMs() const { return periodMs_; }
  const VolumeGeometry& grid() const { return series_.geometry; }
  std::size_t frameCount() const { return series_.frameCount(); }

 private:
  const FlowSeries& series_;
  double periodMs_;
  SpatialInterpolation interpolation_;
  std::vector<float> lumen_;  // the mask as 0/1 floats, for trilinear sampling (empty: none)
};

// Why a trace ended.
enum class TraceEnd { Duration, Wall, Still, Points };

// One trace: its points in order, with the time at each (pathlines: ms since the cycle's start,
// counting on past the period; streamlines: the time a particle would take along it in the
// frozen field, ms, negative upstream of the seed), the speed there (cm/s) and its seed.
struct ParticleTrace {
  std::vector<Eigen::Vector3d> pointsLps;
  std::vector<double> timesMs;
  std::vector<double> speedsCmS;
  std::size_t seed = 0;  // the index of its seed
  TraceEnd end = TraceEnd::Duration;
};

// A particle released at a point and a time of the cycle (ms).
struct PathlineSeed {
  Eigen::Vector3d lps;
  double timeMs = 0.0;
};

struct PathlineParameters {
  double stepMs = 5.0;      // the fixed Runge-Kutta step
  double durationMs = 0.0;  // how long each particle is followed; 0: one period
  std::size_t maxPoints = 4096;
};

struct StreamlineParameters {
  // Each step moves this far (mm) along the field's direction (the step adapts to the speed).
  double stepMm = 0.5;
  double maxLengthMm = 400.0;  // each way from the seed
  double stillCmS = 0.5;       // slower than this, the line stops
  std::size_t maxPoints = 4096;
};

// A seed outside the lumen gives a trace of no point. Progress reports per seed; cancellable.
std::vector<ParticleTrace> pathlines(const VelocityField& field,
                                     const std::vector<PathlineSeed>& seeds,
                                     const PathlineParameters& parameters,
                                     const Progress& progress = {});
// Through each seed both ways in frame `frame`, upstream points first.
std::vector<ParticleTrace> streamlines(const VelocityField& field, std::size_t frame,
                                       const std::vector<Eigen::Vector3d>& seeds,
                                       const StreamlineParameters& parameters,
                                       const Progress& progress = {});

// Pathlines from a measurement plane: seeds on a square lattice `seedSpacingMm` apart on the
// plane's axes (planeAxes), within its radius and its lumen outline when it has one, where the
// field has lumen; each released `releases` times, evenly over the cycle from the first frame.
struct PlanePathlineParameters {
  double seedSpacingMm = 2.0;  // 0: no pathlines
  int releases = 5;
  PathlineParameters tracing;
};
std::vector<PathlineSeed> planeSeeds(const MeasurementPlane& plane,
                                     const PlanePathlineParameters& parameters, double firstFrameMs,
                                     const VelocityField& field);

// Pathlines from a region of the grid (brushed voxels, a vortex, the whole lumen): a seed at every
// voxel of `voxels` (linear indices) on a lattice about `spacingMm` apart (every n-th voxel along
// each axis, n the spacing over the axis' voxel size, at least 1), where the field has lumen, all
// released at `timeMs`.
std::vector<PathlineSeed> regionSeeds(const std::vector<std::uint32_t>& voxels, double spacingMm,
                                      double timeMs, const VelocityField& field);

// The traces as polylines (those of fewer than two points left out) and their point arrays, in the
// order time_ms, speed_cm_per_s, seed.
struct TracePolylines {
  PolylineSet lines;
  std::vector<float> timesMs, speedsCmS, seeds;
};
TracePolylines tracePolylines(const std::vector<ParticleTrace>& traces);

}  // namespace flowlens::analysis
