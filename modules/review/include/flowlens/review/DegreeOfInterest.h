#pragma once
// What the user marked as of interest: voxels of one frame with a weight each, from brushing
// per-voxel attributes in a scatterplot. The coming cutaway optimiser reads this set (it keeps
// these voxels in sight); the workstation's scatterplot writes it.

#include <cstdint>
#include <string>
#include <vector>

#include "flowlens/pipeline/StageResults.h"

namespace flowlens::review {

struct DegreeOfInterest {
  std::size_t frame = 0;
  std::vector<std::uint32_t> voxels;  // ascending linear indices into the study's grid
  std::vector<float> weights;         // per voxel, in (0, 1]: 1 is fully of interest
  bool empty() const { return voxels.empty(); }
};

// Per-voxel attributes a scatterplot can show, in the vessel.
enum class VoxelAttribute { Lambda2, ResidualVorticity, Speed, VorticityMagnitude, Pcmra };
std::string attributeName(VoxelAttribute attribute);         // with its unit, e.g. "|v| (cm/s)"
VoxelAttribute parseAttributeName(const std::string& name);  // throws InputError

// How a set was brushed, so that it can be brushed again (a session): the frame, the two
// attributes and the box, in their units.
struct BrushedBox {
  std::size_t frame = 0;
  VoxelAttribute x = VoxelAttribute::Lambda2, y = VoxelAttribute::Speed;
  double xLow = 0.0, xHigh = 0.0, yLow = 0.0, yHigh = 0.0;
};

// The vessel's voxels, ascending.
std::vector<std::uint32_t> vesselVoxels(const pipeline::SegmentationResult& segmentation);

// `attribute` of frame `frame` at `voxels`; empty when the results do not have it (e.g.
// residual vorticity not computed).
std::vector<float> voxelAttribute(const pipeline::CorrectionResult& correction,
                                  const pipeline::SegmentationResult& segmentation,
                                  const pipeline::AnalysisResult& analysis,
                                  VoxelAttribute attribute, std::size_t frame,
                                  const std::vector<std::uint32_t>& voxels);

// Brushing a box in the (x, y) plane: the voxels whose values lie in it (bounds included),
// each of weight 1.
DegreeOfInterest brushBox(std::size_t frame, const std::vector<std::uint32_t>& voxels,
                          const std::vector<float>& x, const std::vector<float>& y, double xLow,
                          double xHigh, double yLow, double yHigh);

}  // namespace flowlens::review
