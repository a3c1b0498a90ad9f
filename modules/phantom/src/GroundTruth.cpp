#include "flowlens/phantom/GroundTruth.h"

#include <cmath>

#include "flowlens/core/EncodingTransform.h"

namespace flowlens::phantom {

FlowSeries measuredSeries(const SimulatedAcquisition& acq) {
  FlowSeries s;
  s.allocate(acq.geometry, acq.triggerTimesMs.size());
  s.triggerTimesMs = acq.triggerTimesMs;
  s.encoding = acq.encoding;
  for (std::size_t f = 0; f < acq.triggerTimesMs.size(); ++f) {
    s.magnitude[f].assign(acq.magnitude[f].begin(), acq.magnitude[f].end());
    for (int e = 0; e < 3; ++e) {
      s.velocityCmS[f][e].assign(acq.encodedVelocityCmS[f][e].begin(),
                                 acq.encodedVelocityCmS[f][e].end());
    }
  }
  convertEncodedToLps(s);
  s.provenance.vendorStyle = "phantom";
  return s;
}

std::vector<std::array<std::vector<std::int8_t>, 3>> trueWrapCounts(
    const SimulatedAcquisition& acq) {
  const std::size_t voxels = acq.geometry.voxelCount();
  std::vector<std::array<std::vector<std::int8_t>, 3>> counts(acq.triggerTimesMs.size());
  for (std::size_t f = 0; f < counts.size(); ++f) {
    for (int e = 0; e < 3; ++e) {
      const auto& axis = acq.encoding[e];
      counts[f][e].resize(voxels);
      for (std::size_t v = 0; v < voxels; ++v) {
        Eigen::Vector3d truth;
        for (int c = 0; c < 3; ++c)
          truth[c] = acq.trueVelocityCmS[f][c][v] + acq.backgroundVelocityCmS[c][v];
        const double measured = acq.encodedVelocityCmS[f][e][v] / axis.vencCmS;
        counts[f][e][v] = static_cast<std::int8_t>(
            std::lround((axis.directionLps.dot(truth) / axis.vencCmS - measured) / 2.0));
      }
    }
  }
  return counts;
}

UnwrapScore scoreUnwrap(const SimulatedAcquisition& acq,
                        const std::vector<std::array<std::vector<std::int8_t>, 3>>& estimated) {
  const auto truth = trueWrapCounts(acq);
  UnwrapScore score;
  for (std::size_t f = 0; f < truth.size(); ++f) {
    for (int e = 0; e < 3; ++e) {
      for (std::size_t v = 0; v < acq.geometry.voxelCount(); ++v) {
        const int t = truth[f][e][v], n = estimated[f][e][v];
        if (t != 0 && acq.tissueClass[v] == static_cast<std::uint8_t>(TissueClass::Blood)) {
          ++score.wrappedInLumen;
          score.correctedInLumen += n == t;
        }
        score.madeWrong += t == 0 && n != 0;
      }
    }
  }
  return score;
}

}  // namespace flowlens::phantom
