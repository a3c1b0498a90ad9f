#pragma once
// The correction stage in its only valid order: unwrap first, then fit and remove the eddy-current
// background (a fit on wrapped data is ruined by the wrapped voxels).

#include <optional>
#include <string>

#include "flowlens/preprocess/EddyCurrentCorrection.h"
#include "flowlens/preprocess/PhaseUnwrapping.h"

namespace flowlens::preprocess {

struct CorrectionOptions {
  UnwrapOptions unwrap;
  std::optional<EddyOptions> eddy;  // none: no background correction
  // When the study cannot carry the fit (EddyFitRefused): true refuses the study (QA use);
  // false goes on without background correction and says why (CorrectionReport).
  bool requireEddyFit = false;
};

struct CorrectionReport {
  UnwrapResult unwrap;
  std::optional<EddyFit> eddy;       // the fit applied; none when not asked for or refused
  std::string eddyNotAppliedReason;  // why there is no fit (empty when one was applied)
  double unwrapSeconds = 0.0;
  double eddySeconds = 0.0;
};

// Corrects `series` in place. Throws InputError (bad options; the eddy fit refused with
// requireEddyFit).
CorrectionReport correctStudy(FlowSeries& series, const CorrectionOptions& options,
                              const Progress& progress = {});

}  // namespace flowlens::preprocess
