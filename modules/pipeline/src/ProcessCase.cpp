#include "flowlens/pipeline/ProcessCase.h"

#include <chrono>

#include "Stages.h"
#include "flowlens/analysis/EncodingCheck.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"

namespace fs = std::filesystem;

namespace flowlens::pipeline {
namespace {

nlohmann::json stageJson(const detail::StageRun& run) {
  return {{"from_cache", run.fromCache}, {"seconds", run.seconds}, {"cache_key", run.key}};
}

}  // namespace

CaseResult processCase(const fs::path& input, const fs::path& outputDirectory,
                       const CaseParameters& p, const StageCache& cache, const Progress& progress) {
  CaseResult result;
  std::vector<ProtectedPath> keep = {{input, "input"}};
  if (cache.directory()) {
    requireApart({*cache.directory(), "cache directory"}, {input, "input"});
    keep.push_back({*cache.directory(), "cache directory"});
  }
  StagedDirectory out(outputDirectory, keep);
  const fs::path dir = out.path();
  writeTextFileAtomically(dir / "parameters.json", toJson(p).dump(2) + "\n");
  nlohmann::json& m = result.metrics;
  m = {{"format", "FlowLens case metrics"},
       {"input", fs::absolute(input).string()},
       {"units",
        {{"velocity", "cm/s along patient L, P, S"},
         {"lambda2", "1/s^2"},
         {"residual_vorticity", "1/s"},
         {"volume", "ml"},
         {"kinetic_energy", "mJ"},
         {"time", "ms (trigger time), s (stage durations)"},
         {"positions", "LPS mm"}}}};
  auto note = [&](const std::string& name, const detail::StageRun& run) {
    result.stages.push_back({name, run.fromCache, run.seconds});
    m["stages"][name] = stageJson(run);
    if (!run.cacheWarning.empty()) result.warnings.push_back(run.cacheWarning);
    if (run.cacheStoreFailed)
      result.warnings.push_back("could not store the " + name + " stage in the cache");
  };

  auto corrected = detail::correctionStage(input, p, cache, dir, progress);
  note("correction", corrected.run);
  m["correction"] = {{"unwrap", corrected.report.at("unwrap")},
                     {"eddy", corrected.report.at("eddy")}};
  // On the corrected velocity: aliasing no longer adds divergence of its own.
  const analysis::EncodingCheck encoding = analysis::checkEncoding(corrected.series);
  m["encoding_check"] = encoding.toJson();
  if (encoding.anotherIsBetter) {
    if (p.strictEncodingCheck) throw InputError(encoding.summary() + " (strict_encoding_check)");
    result.warnings.push_back(encoding.summary());
  }
  if (p.lastStage != LastStage::Correction) {
    progress.throwIfCancelled();
    const auto vessel =
        detail::segmentationStage(corrected.series, corrected.run.key, p, cache, dir, progress);
    note("segmentation", vessel.run);
    m["vessel"] = vessel.report;
    if (p.lastStage == LastStage::All) {
      progress.throwIfCancelled();
      const auto start = std::chrono::steady_clock::now();
      const auto analysis =
          detail::analysisStage(std::move(corrected.series), vessel.mask, p, dir, progress);
      m.update(analysis);
      detail::StageRun run;
      run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      note("analysis", run);
    }
  }
  writeTextFileAtomically(dir / "metrics.json", m.dump(2) + "\n");
  progress.throwIfCancelled();
  out.commit();
  return result;
}

}  // namespace flowlens::pipeline
