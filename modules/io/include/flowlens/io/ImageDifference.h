#pragma once
// The image metric of FlowLens' image regression (docs/rendering.md, docs/regression.md): for
// each pixel d = the largest absolute difference over R, G, B (0..255). Two images match when at
// most 0.5 % of the pixels have d > 24 and the mean d is at most 2: llvmpipe's rounding and tiny
// shifts at silhouettes pass, a wrong colour, a missing surface or another transparency do not.

#include "flowlens/io/PngFile.h"

namespace flowlens::io {

struct ImageDifference {
  static constexpr int kPixelThreshold = 24;  // d above this counts as a differing pixel
  static constexpr double kMaxFractionOver = 0.005;
  static constexpr double kMaxMeanDifference = 2.0;
  double fractionOver = 0.0;  // pixels with d > kPixelThreshold
  double meanDifference = 0.0;
  bool matches() const {
    return fractionOver <= kMaxFractionOver && meanDifference <= kMaxMeanDifference;
  }
};

// Images of different sizes differ entirely (fraction 1, mean 255).
ImageDifference imageDifference(const PngImage& a, const PngImage& b);

}  // namespace flowlens::io
