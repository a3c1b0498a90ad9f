#pragma once
// Relative pressure in the lumen from the measured velocity. The Navier-Stokes momentum balance
// gives the pressure gradient the flow needs, grad p = -rho (du/dt + (u . grad) u) + mu lap u;
// the pressure is the field whose gradient comes closest to it over the lumen (the pressure
// Poisson equation in its least-squares form, with the wall's Neumann condition). Pressure is
// known only up to a constant: each connected piece of the lumen has its own.
// A research quantity: docs/methods/relative-pressure.md has the method and its accuracy.

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "flowlens/analysis/BloodProperties.h"
#include "flowlens/analysis/MaskedField.h"
#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Progress.h"

namespace flowlens::analysis {

inline constexpr double kPaPerMmHg = 133.322387415;

// Each frame's relative pressure at the voxels of `lumen` (one byte per voxel), Pa, each
// 6-connected piece of the lumen with mean 0. The time derivative is the central difference of
// the neighbouring frames over the periodic cycle of `rrIntervalMs`; the space derivatives are
// central differences within the lumen (one-sided at its wall). Throws InputError for a lumen
// that does not fit the grid, fewer than 3 frames, or an RR interval not past the last trigger
// time. Cancellable.
struct RelativePressure {
  MaskedField pressurePa;             // [frame] at the lumen's voxels
  std::vector<std::int32_t> pieceOf;  // per voxel: its piece of the lumen, -1 outside it
};
RelativePressure relativePressure(const FlowSeries& series, const std::vector<std::uint8_t>& lumen,
                                  double rrIntervalMs, const BloodProperties& blood = {},
                                  const Progress& progress = {});

// The piece of the lumen at a position (LPS mm): its nearest voxel's; -1 outside the lumen.
std::int32_t lumenPieceAt(const VolumeGeometry& grid, const RelativePressure& pressure,
                          const Eigen::Vector3d& lps);

// The pressure of one frame at a position (LPS mm): trilinear over the corners of its cell that
// are in `piece` of the lumen, their weights renormalised; NaN where none is.
double pressureAtPa(const VolumeGeometry& grid, const RelativePressure& pressure, std::size_t frame,
                    std::int32_t piece, const Eigen::Vector3d& lps);

}  // namespace flowlens::analysis
