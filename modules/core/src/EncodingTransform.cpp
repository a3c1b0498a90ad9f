#include "flowlens/core/EncodingTransform.h"

#include <cmath>

#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"

namespace flowlens {
namespace {

// Applies m to the three components of every voxel of every frame (identity: nothing to do).
void transformComponents(FlowSeries& series, const Eigen::Matrix3d& m) {
  if ((m - Eigen::Matrix3d::Identity()).norm() < 1e-12) return;
  const Eigen::Matrix3f mf = m.cast<float>();
  const std::size_t n = series.geometry.voxelCount();
  for (auto& frame : series.velocityCmS) {
    parallelFor(0, n, [&](std::size_t v) {
      const Eigen::Vector3f in(frame[0][v], frame[1][v], frame[2][v]);
      const Eigen::Vector3f out = mf * in;
      for (int c = 0; c < 3; ++c) frame[c][v] = out[c];
    });
  }
}

}  // namespace

Eigen::Matrix3d encodingMatrix(const std::array<EncodingAxis, 3>& encoding) {
  Eigen::Matrix3d d;
  for (int e = 0; e < 3; ++e) d.row(e) = encoding[e].directionLps.transpose();
  return d;
}

void convertEncodedToLps(FlowSeries& series) {
  const Eigen::Matrix3d d = encodingMatrix(series.encoding);
  if (std::abs(d.determinant()) < 0.1) {
    throw InputError("the three velocity-encoding directions are not independent");
  }
  transformComponents(series, d.inverse());
}

}  // namespace flowlens
