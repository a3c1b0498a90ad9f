#include "flowlens/review/DegreeOfInterest.h"

#include <algorithm>
#include <cmath>

#include "flowlens/core/Error.h"

namespace flowlens::review {
namespace {

std::vector<float> at(const FloatVolume& dense, const std::vector<std::uint32_t>& voxels) {
  std::vector<float> out(voxels.size());
  for (std::size_t i = 0; i < voxels.size(); ++i) out[i] = dense[voxels[i]];
  return out;
}

}  // namespace

std::string attributeName(VoxelAttribute a) {
  switch (a) {
    case VoxelAttribute::Lambda2:
      return "lambda2 (1/s^2)";
    case VoxelAttribute::ResidualVorticity:
      return "residual vorticity (1/s)";
    case VoxelAttribute::Speed:
      return "|v| (cm/s)";
    case VoxelAttribute::VorticityMagnitude:
      return "|vorticity| (1/s)";
    case VoxelAttribute::Pcmra:
      return "PCMRA";
  }
  return "";
}

VoxelAttribute parseAttributeName(const std::string& name) {
  for (auto a : {VoxelAttribute::Lambda2, VoxelAttribute::ResidualVorticity, VoxelAttribute::Speed,
                 VoxelAttribute::VorticityMagnitude, VoxelAttribute::Pcmra})
    if (attributeName(a) == name) return a;
  throw InputError("'" + name + "' is not a voxel attribute");
}

std::vector<std::uint32_t> vesselVoxels(const pipeline::SegmentationResult& s) {
  std::vector<std::uint32_t> out;
  const auto& mask = s.segmentation.mask;
  for (std::size_t v = 0; v < mask.size(); ++v)
    if (mask[v]) out.push_back(static_cast<std::uint32_t>(v));
  return out;
}

std::vector<float> voxelAttribute(const pipeline::CorrectionResult& correction,
                                  const pipeline::SegmentationResult& segmentation,
                                  const pipeline::AnalysisResult& analysis,
                                  VoxelAttribute attribute, std::size_t frame,
                                  const std::vector<std::uint32_t>& voxels) {
  switch (attribute) {
    case VoxelAttribute::Lambda2:
    case VoxelAttribute::ResidualVorticity: {
      const auto* c = analysis.vortices.find(attribute == VoxelAttribute::Lambda2
                                                 ? analysis::Criterion::Lambda2
                                                 : analysis::Criterion::ResidualVorticity);
      return c ? at(c->field.dense(frame), voxels) : std::vector<float>{};
    }
    case VoxelAttribute::VorticityMagnitude:
      return at(analysis.vortices.vorticityMagnitude.dense(frame), voxels);
    case VoxelAttribute::Speed: {
      const auto& v = correction.series->velocityCmS.at(frame);
      std::vector<float> out(voxels.size());
      for (std::size_t i = 0; i < voxels.size(); ++i) {
        const auto x = voxels[i];
        out[i] = std::sqrt(v[0][x] * v[0][x] + v[1][x] * v[1][x] + v[2][x] * v[2][x]);
      }
      return out;
    }
    case VoxelAttribute::Pcmra:
      return at(segmentation.segmentation.pcmra, voxels);
  }
  return {};
}

DegreeOfInterest brushBox(std::size_t frame, const std::vector<std::uint32_t>& voxels,
                          const std::vector<float>& x, const std::vector<float>& y, double xLow,
                          double xHigh, double yLow, double yHigh) {
  DegreeOfInterest doi;
  doi.frame = frame;
  for (std::size_t i = 0; i < voxels.size() && i < x.size() && i < y.size(); ++i) {
    if (x[i] >= xLow && x[i] <= xHigh && y[i] >= yLow && y[i] <= yHigh) {
      doi.voxels.push_back(voxels[i]);
      doi.weights.push_back(1.0f);
    }
  }
  return doi;
}

}  // namespace flowlens::review
