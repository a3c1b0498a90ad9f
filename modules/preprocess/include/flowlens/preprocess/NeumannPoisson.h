#pragma once
// The discrete Poisson equation on a grid of cells with mirrored (Neumann) faces, solved exactly
// by FFTW's DCT-II, optionally with a periodic fourth axis (time) by a real DFT.
//
// L f = sum over the spatial axes d of w_d (f[+1] + f[-1] - 2 f) (a neighbour beyond a face is
// the cell itself) + w_t (f[t + 1] + f[t - 1] - 2 f) (periodic). It is diagonal in the
// transforms' basis with eigenvalues sum_d w_d (2 cos(pi k / N_d) - 2) + w_t (2 cos(2 pi k_t /
// N_t) - 2), so one forward transform, a division and one inverse transform invert it. The
// constant mode is undetermined: the solution has mean 0, and the right-hand side's mean is
// ignored (a Neumann problem has a solution only for a right-hand side of mean 0).

#include <array>
#include <cstddef>

namespace flowlens::preprocess {

struct PoissonGrid {
  std::array<int, 3> size{1, 1, 1};             // x fastest, then y, z (VolumeGeometry's order)
  std::array<double, 3> weight{1.0, 1.0, 1.0};  // per neighbour, e.g. 1 / spacing^2
  int frames = 1;                               // the periodic axis, slowest
  double frameWeight = 0.0;                     // per neighbour in time
};

// Replaces `values` (frames x size[2] x size[1] x size[0] floats) by the solution f of L f =
// values. Uses every core (FFTW's threads); safe to call from several threads.
void solveNeumannPoissonInPlace(float* values, const PoissonGrid& grid);

}  // namespace flowlens::preprocess
