#pragma once
// Vortex core lines by the parallel-vectors method (Peikert and Roth 1999) with the
// Sujudi-Haimes pair: the velocity v parallel to its acceleration w = J v, where J has complex
// eigenvalues (swirling motion).

#include <array>
#include <cstdint>
#include <vector>

#include "flowlens/analysis/VelocityGradient.h"
#include "flowlens/core/Polylines.h"

namespace flowlens::analysis {

struct CoreLineOptions {
  std::size_t minPoints = 3;  // shorter lines (isolated noise detections) are dropped
};

// Core lines of one frame: v (cm/s, L P S) and its gradient field; only cells whose eight
// corners lie in `mask` (null: all) are searched. Each cell face is split into two triangles;
// on a triangle, linear v and w are parallel where the barycentric coordinates are a real
// eigenvector of W^-1 V (V, W: the vertex vectors as columns) inside the triangle. A cell with
// exactly two such face points holds a segment; segments sharing a face point are chained.
// Points where J has only real eigenvalues are discarded. LPS mm.
PolylineSet vortexCoreLines(const VolumeGeometry& grid, const std::array<FloatVolume, 3>& velocity,
                            const GradientField& gradient,
                            const std::vector<std::uint8_t>* mask = nullptr,
                            const CoreLineOptions& options = {});

}  // namespace flowlens::analysis
