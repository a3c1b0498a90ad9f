#include "flowlens/pipeline/ProcessCase.h"

#include "flowlens/core/AtomicOutput.h"
#include "flowlens/pipeline/Case.h"
#include "flowlens/pipeline/CaseExport.h"

namespace fs = std::filesystem;

namespace flowlens::pipeline {

CaseResult processCase(const fs::path& input, const fs::path& outputDirectory,
                       const CaseParameters& p, const StageCache& cache, const Progress& progress) {
  std::vector<ProtectedPath> keep = {{input, "input"}};
  if (cache.directory()) {
    requireApart({*cache.directory(), "cache directory"}, {input, "input"});
    keep.push_back({*cache.directory(), "cache directory"});
  }
  // Before any work: an output location that cannot be used is refused at once.
  StagedDirectory out(outputDirectory, keep);
  Case c(input, p);
  // Each stage's files go into the output as soon as it is done: a later stage's store may evict
  // the cache entry an earlier one came from.
  c.run(cache, progress,
        [&](ParameterStage stage) { writeStageFiles(c, stage, out.path(), progress); });
  CaseResult result;
  result.metrics = writeCaseSummary(c, out.path());
  progress.throwIfCancelled();
  out.commit();
  auto add = [&](const char* name, const StageRun& run) {
    result.stages.push_back({name, run.fromCache, run.seconds});
  };
  add("correction", c.correction()->run);
  if (p.lastStage != LastStage::Correction) add("segmentation", c.segmentation()->run);
  if (p.lastStage == LastStage::All) add("analysis", c.analysis()->run);
  result.warnings = c.warnings();
  return result;
}

}  // namespace flowlens::pipeline
