#pragma once
// The correction stage in its only valid order: unwrap first, then fit and remove the eddy-current
// background (a fit on wrapped data is ruined by the wrapped voxels).

#include <optional>

#include "flowlens/preprocess/EddyCurrentCorrection.h"
#include "flowlens/preprocess/PhaseUnwrapping.h"

namespace flowlens::preprocess {

struct CorrectionOptions {
  UnwrapOptions unwrap;
  std::optional<EddyOptions> eddy;  // none: no background correction
};

struct CorrectionReport {
  UnwrapResult unwrap;
  std::optional<EddyFit> eddy;
  double unwrapSeconds = 0.0;
  double eddySeconds = 0.0;
};

// Corrects `series` in place. Throws InputError (bad options, eddy fit refused).
CorrectionReport correctStudy(FlowSeries& series, const CorrectionOptions& options,
                              const Progress& progress = {});

}  // namespace flowlens::preprocess
