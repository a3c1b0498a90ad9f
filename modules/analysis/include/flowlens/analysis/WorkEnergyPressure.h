#pragma once
// The pressure drop between two measurement planes from the work-energy balance of the blood
// between them (WERP, Donati et al. 2015): the work the pressure does on it, Q (p_in - p_out),
// is what its kinetic energy gains over time, what the flow carries out of it more than in, and
// what viscosity turns into heat. One number per frame for the two planes, steadier against noise
// and coarse voxels than the pressure field itself. docs/methods/relative-pressure.md.

#include <cstdint>
#include <vector>

#include "flowlens/analysis/BloodProperties.h"
#include "flowlens/analysis/FlowQuantification.h"
#include "flowlens/core/FlowSeries.h"

namespace flowlens::analysis {

// Below this share of the largest |flow rate| over the cycle a frame's drop is not measured:
// the balance divides by the flow rate, and its noise then dominates.
inline constexpr double kWorkEnergyFewestFlowShare = 0.2;

struct WorkEnergyDrop {
  // p(inlet) - p(outlet), Pa, per frame; NaN where the flow is below kWorkEnergyFewestFlowShare.
  std::vector<double> dropPaPerFrame;
  // The balance's terms per frame, W: the kinetic energy's rate of change in the region, the
  // advected kinetic energy (out less in) and the viscous dissipation; and the flow rate, the
  // mean of the two planes' in the forward sense, m^3/s.
  std::vector<double> kineticRateW, advectedW, dissipatedW, flowRateM3S;
  double regionVolumeMl = 0.0;  // of the lumen between the planes
};

// Between `inlet` and `outlet` (their normals' sign does not matter: forward is the net flow's
// way) over the lumen voxels (`lumen`, one byte per voxel) that join the inlet's disk to the
// outlet's without crossing either. Throws InputError when the lumen does not join the two disks
// or when what joins them is open (it reaches the grid's faces, or passes round a disk narrower
// than the lumen: blood would enter or leave elsewhere than through the disks), for fewer than 3
// frames or an RR interval not past the last trigger time.
WorkEnergyDrop workEnergyDrop(const FlowSeries& series, const std::vector<std::uint8_t>& lumen,
                              const MeasurementPlane& inlet, const MeasurementPlane& outlet,
                              double rrIntervalMs, const BloodProperties& blood = {});

}  // namespace flowlens::analysis
