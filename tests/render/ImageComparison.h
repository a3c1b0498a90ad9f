#pragma once
// Image regression against stored baselines (tests/render/baselines/NAME.png), with the metric
// of flowlens/io/ImageDifference.h.
//
// A failing comparison writes the produced image and an amplified difference image to
// FLOWLENS_RENDER_FAILURES (set by CMake to build/render-failures/) and names them. With the
// environment variable FLOWLENS_UPDATE_BASELINES=1 the baseline is (re)written instead, after
// which the images must be looked at before they are committed.

#include <string>

#include "flowlens/render/Scene.h"

namespace flowlens::render::test {

// Compares with the baseline NAME; returns an empty string on a match, else the reason (with
// the paths of the kept images). Writes the baseline when FLOWLENS_UPDATE_BASELINES=1.
std::string checkAgainstBaseline(const std::string& name, const RgbaImage& produced);

}  // namespace flowlens::render::test
