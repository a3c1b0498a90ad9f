#pragma once
// Pathlines as moving particles: at one time of the cycle, each pathline's particle where it is
// then and the short tail it left behind, the way the workstation animates them and `render
// --particle-tail-ms` draws a still of it. docs/methods/particle-traces.md.

#include "flowlens/analysis/ParticleTraces.h"

namespace flowlens::review {

// How long a particle's tail is by default, ms: a few voxels at systolic speeds (30 mm at
// 100 cm/s), short enough that particles read as particles.
inline constexpr double kParticleTailMs = 30.0;

// Of each line of `traces` (pathlines: times counted from the cycle's start, on past the period),
// the part from `timeMs - tailMs` to `timeMs`, the time of the cycle read also a period (and two)
// later for a particle that crossed the cycle's end, its ends interpolated between the points
// around them (time, speed and seed with them). A line with no point at that time (released
// later, stopped earlier) gives nothing.
analysis::TracePolylines particleTails(const analysis::TracePolylines& traces, double timeMs,
                                       double tailMs, double cycleMs);

}  // namespace flowlens::review
