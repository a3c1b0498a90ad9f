#pragma once
// Converting a study's velocity between components along L, P, S and components along its three
// encoding directions (where phase wrapping happens), in place.

#include "flowlens/core/FlowSeries.h"

namespace flowlens {

// Rows: the unit encoding directions (LPS). Encoded components are D v.
Eigen::Matrix3d encodingMatrix(const std::array<EncodingAxis, 3>& encoding);

// velocityCmS[f] holds the components along encoding[0..2] (cm/s) -> holds L, P, S components:
// v = D^-1 (v1, v2, v3). Throws InputError when the directions are not independent.
void convertEncodedToLps(FlowSeries& series);

}  // namespace flowlens
