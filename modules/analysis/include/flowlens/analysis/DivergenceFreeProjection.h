#pragma once
// A divergence-free filter: each frame's velocity less its gradient part (a Helmholtz
// projection), over the whole field of view rather than the lumen, so that the vessel wall's
// voxel staircase is not a boundary of the problem (docs/methods/divergence-free-filter.md).
//
// The divergence is taken through the cells' faces (a face's velocity the mean of its two
// cells'), its potential solved exactly with mirrored faces
// (preprocess::solveNeumannPoissonInPlace) and the potential's gradient, by central differences,
// taken away. Exact on the faces, one such projection leaves part of the divergence at the cells'
// centres; kProjectionPasses of them take more of it. The correction is a gradient, so the
// vorticity (central differences) is unchanged: the filter removes only noise that compresses or
// expands (at most a third of white noise's variance).
//
// The potential's gradient is 0 through the grid's faces, so flow in and out of the field of
// view is kept. The divergence is taken away only where it is noise's: not within
// kWallReachVoxels of the grid's faces (a vessel that leaves the field of view obliquely makes
// its face voxels sources: a one-sided difference is not its divergence), of noise-only voxels
// (air, lung: phase noise of the order of the VENC, which would spread into the vessel; their
// velocity counts as 0 and is left as it was), or of the vessel's wall (`vessel`'s boundary: a
// shear layer sampled on voxels has a divergence of its own, and the segmentation's wall may lie
// a voxel inside the true one).

#include <cstdint>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Progress.h"

namespace flowlens::analysis {

// The voxels a projection reads: those of `vessel` and those whose time-averaged magnitude is
// at least kSignalNoiseRatio times the complex images' noise (preprocess::magnitudeStatistics;
// every voxel when the noise cannot be measured).
inline constexpr double kSignalNoiseRatio = 5.0;
std::vector<std::uint8_t> signalVoxels(const FlowSeries& series,
                                       const std::vector<std::uint8_t>& vessel);

// Three: the arch phantom's error against its truth at SNR 15 fell most (1 pass: 5 %; 3: 7 %;
// 10: 6 %, the truth itself moving more with each pass; measured with the wall's voxels only
// left out).
inline constexpr int kProjectionPasses = 3;
// Two: with one, the arch phantom's truth moved 0.36 cm/s and the noiseless oblique Womersley
// tube's centre 1.8 cm/s (its wall's kink a voxel beyond the segmentation's); with two, 0.21 and
// 0.33; with three the filter removes almost nothing (docs/methods/divergence-free-filter.md).
inline constexpr int kWallReachVoxels = 2;

// Projects every frame of `series` in place (the velocity of the `signal` voxels; see above).
// Progress per frame; cancellable between frames.
void projectDivergenceFree(FlowSeries& series, const std::vector<std::uint8_t>& signal,
                           const std::vector<std::uint8_t>& vessel, const Progress& progress = {});

}  // namespace flowlens::analysis
