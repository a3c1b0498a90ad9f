#pragma once
// Phase-wrap (aliasing) correction of a 4D flow study. Works on the components along the
// encoding directions (where wrapping happens): phase phi = pi v / VENC.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Progress.h"

namespace flowlens::preprocess {

enum class UnwrapMethod { None, Temporal, Laplacian4D, Auto };

std::string methodName(UnwrapMethod method);
UnwrapMethod parseUnwrapMethod(const std::string& name);  // throws InputError

struct UnwrapOptions {
  UnwrapMethod method = UnwrapMethod::Auto;
  // Laplacian: weight of the time axis relative to one spatial axis (Loecher's ts).
  double temporalWeight = 2.0;
  // Temporal: a frame-to-frame change beyond this many VENC is taken as a wrap (0.75 * 2 VENC).
  double temporalJumpVenc = 1.5;
  // Auto: voxels whose time-averaged magnitude is below this fraction of the 99th percentile
  // are noise and are never changed.
  double signalFraction = 0.15;
  // Auto: passes of the spatial consistency clean-up.
  int spatialPasses = 2;
};

// The integer wrap count n per voxel: corrected phase = measured + 2 pi n.
struct UnwrapResult {
  UnwrapMethod method = UnwrapMethod::None;
  std::vector<std::array<std::vector<std::int8_t>, 3>> wrapCount;  // [frame][encoding axis][voxel]
  std::vector<std::size_t> changedPerFrame;  // voxel components with n != 0, per frame
  std::size_t signalVoxels = 0;              // auto: voxels in the signal mask
};

// Unwraps `series` in place (velocity stays in cm/s along L, P, S on return) and returns the
// wrap counts. Throws InputError on bad options.
UnwrapResult unwrapPhase(FlowSeries& series, const UnwrapOptions& options,
                         const Progress& progress = {});

namespace detail {
// The building blocks work on one encoding component as a contiguous 4D array in units of VENC
// (p = v / VENC in [-1, 1), index t * voxels + voxel) and add their wrap counts to `n` (same
// layout): corrected p = p + 2 n. `mask` (per voxel, optional) limits where counts may change.
struct Component4D {
  const VolumeGeometry* grid;
  std::size_t frames;
  const FloatVolume* p;
  std::vector<std::int8_t>* n;
};
void temporalUnwrap(const Component4D& c, double jumpVenc, const std::vector<std::uint8_t>* mask);
// Its work arrays (the right-hand side, 4 bytes per sample, and sin and cos of the phase for
// three frames) live only during the call: the clean-up passes after it need the memory.
void laplacianUnwrap(const Component4D& c, double temporalWeight);
void removeTemporalSpikes(const Component4D& c, const std::vector<std::uint8_t>& mask);
// Moves a voxel more than one VENC from its 6-neighbours' median by the nearest multiple of 2 VENC,
// unless its course is smooth at that frame (both frames next to it within half a VENC).
// unanimousOnly: only voxels whose 6 neighbours are all in the mask and agree within one VENC,
// and then whatever the course.
void spatialConsistency(const Component4D& c, const std::vector<std::uint8_t>& mask,
                        bool unanimousOnly = false);
// Undoes the changes since `before` (earlier counts, same layout) that leave a voxel more than one
// VENC from its 6-neighbours' median where the earlier count was nearer it, unless two or more
// neighbours lie within one VENC of the new value.
void revertSpatialOutliers(const Component4D& c, const std::vector<std::int8_t>& before,
                           const std::vector<std::uint8_t>& mask);
}  // namespace detail

}  // namespace flowlens::preprocess
