#pragma once
// Scoring phase unwrapping against a phantom's ground truth.

#include <string>

#include "TestSupport.h"
#include "flowlens/phantom/GroundTruth.h"
#include "flowlens/preprocess/CorrectionPipeline.h"
#include "flowlens/preprocess/PhaseUnwrapping.h"

namespace flowlens::test {

// A phantom at about 2 mm voxels (enough for the vessel's velocity profile: below one VENC of
// change per voxel at v_peak = 2 VENC), 16 frames, sized to hold the whole vessel.
inline SmallStudySpec unwrapSpec(const std::string& shape, double ratio, double snr) {
  SmallStudySpec spec;
  spec.shape = shape;
  spec.frames = 16;
  spec.snr = snr;
  spec.peakCmS = ratio * spec.vencCmS;
  spec.spacingMm = {2.0, 2.0, 2.2};
  const bool arch = shape.rfind("aorta", 0) == 0;  // aorta, aorta-plug, aorta-jet
  spec.size = arch ? std::array<int, 3>{52, 72, 14} : std::array<int, 3>{36, 64, 14};
  spec.seed = 11;
  return spec;
}

using phantom::UnwrapScore;

inline UnwrapScore scoreUnwrap(const phantom::SimulatedAcquisition& acq,
                               const preprocess::UnwrapResult& result) {
  return phantom::scoreUnwrap(acq, result.wrapCount);
}

// The whole correction with the defaults (auto unwrap, robust fit) and an eddy-current fit of
// `order`, in place.
inline preprocess::CorrectionReport correctWithDefaults(FlowSeries& s, int order) {
  preprocess::CorrectionOptions options;
  options.eddy = preprocess::EddyOptions{};
  options.eddy->order = order;
  return preprocess::correctStudy(s, options);
}

inline FlowSeries toFlowSeries(const phantom::SimulatedAcquisition& acq) {
  return phantom::measuredSeries(acq);
}

}  // namespace flowlens::test
