#pragma once
// Image regression against stored baselines (tests/render/baselines/NAME.png).
//
// Metric: for each pixel d = the largest absolute difference over R, G, B (0..255). An image
// matches when at most 0.5 % of its pixels have d > 24 and the mean d is at most 2. The two
// thresholds let llvmpipe's rounding and tiny geometric shifts at silhouettes pass (a one-pixel
// shift of every edge of a 160 x 120 image of these scenes changes about 2 % of its pixels),
// but not a wrong colour, a missing surface or a different transparency.
//
// A failing comparison writes the produced image and an amplified difference image to
// FLOWLENS_RENDER_FAILURES (set by CMake to build/render-failures/) and names them. With the
// environment variable FLOWLENS_UPDATE_BASELINES=1 the baseline is (re)written instead, after
// which the images must be looked at before they are committed.

#include <string>

#include "flowlens/render/Scene.h"

namespace flowlens::render::test {

struct ImageDifference {
  double fractionOver = 0.0;  // pixels with d > 24
  double meanDifference = 0.0;
  bool matches() const { return fractionOver <= 0.005 && meanDifference <= 2.0; }
};

ImageDifference compareImages(const RgbaImage& produced, const RgbaImage& baseline);

// Compares with the baseline NAME; returns an empty string on a match, else the reason (with
// the paths of the kept images). Writes the baseline when FLOWLENS_UPDATE_BASELINES=1.
std::string checkAgainstBaseline(const std::string& name, const RgbaImage& produced);

}  // namespace flowlens::render::test
