#pragma once
// Internal: fold-over and wrap-around bands at the faces of the field of view, found by the step
// their offset makes at the band's inner edge. Tissue from beyond the field of view carries that
// place's background phase; inside the band that offset is smooth, and a polynomial of order 3
// can bend to follow a band along one face, so the fit's residuals cannot tell it. The step from
// the band to the next layer is what no smooth background makes.

#include <Eigen/Dense>
#include <vector>

#include "flowlens/core/Geometry.h"
#include "flowlens/preprocess/EddyCurrentCorrection.h"

namespace flowlens::preprocess::detail {

// Bands within the outer third of each of the six faces. `voxels` are the static voxels,
// `means` their time-averaged velocity (rows as voxels, cm/s) and `meanVariance` that average's
// noise variance per component.
std::vector<EdgeBand> findEdgeBands(const VolumeGeometry& g, const std::vector<std::size_t>& voxels,
                                    const Eigen::MatrixXd& means,
                                    const std::vector<double>& meanVariance);

// Whether voxel (i, j, k) lies in the band.
bool inBand(const EdgeBand& band, const std::array<int, 3>& size, const std::array<int, 3>& ijk);

}  // namespace flowlens::preprocess::detail
