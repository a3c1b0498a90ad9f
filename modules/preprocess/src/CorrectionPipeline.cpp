#include "flowlens/preprocess/CorrectionPipeline.h"

#include <chrono>

namespace flowlens::preprocess {

CorrectionReport correctStudy(FlowSeries& series, const CorrectionOptions& options,
                              const Progress& progress) {
  using Clock = std::chrono::steady_clock;
  CorrectionReport report;
  const auto t0 = Clock::now();
  report.unwrap = unwrapPhase(series, options.unwrap, progress);
  const auto t1 = Clock::now();
  if (!options.eddy) {
    report.eddyNotAppliedReason = "not asked for (eddy-current order -1)";
  } else {
    try {
      report.eddy = fitEddyCurrents(series, *options.eddy, progress);
      subtractEddyCurrents(series, *report.eddy);
    } catch (const EddyFitRefused& refused) {
      if (options.requireEddyFit) throw;
      report.eddyNotAppliedReason = refused.what();
    }
  }
  report.unwrapSeconds = std::chrono::duration<double>(t1 - t0).count();
  report.eddySeconds = std::chrono::duration<double>(Clock::now() - t1).count();
  return report;
}

}  // namespace flowlens::preprocess
