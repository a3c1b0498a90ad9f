#include "flowlens/pipeline/Case.h"

#include <unistd.h>

#include <chrono>

#include "Stages.h"
#include "flowlens/analysis/EncodingCheck.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/CasePressure.h"
#include "flowlens/pipeline/CaseWallShear.h"
#include "flowlens/pipeline/PlaneFlow.h"

namespace fs = std::filesystem;

namespace flowlens::pipeline {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The values of the parameters of one stage, by key.
nlohmann::json stageParameters(const CaseParameters& p, ParameterStage stage) {
  nlohmann::json values = nlohmann::json::object();
  for (const auto& s : parameterSchema()) {
    // last_stage says which stages run, not what they compute; the planes are measured on the
    // stages' results when asked (Case::planeFlows), so moving one runs nothing again; so are
    // their pathlines and consistency checks.
    if (s.stage != stage || s.key == "last_stage" || measuredOnResults(s.key) || !hasValue(s, p))
      continue;
    values[s.key] = s.get(p);
  }
  return values;
}

// A cached stage: its result from the cache's entry when there is one, else computed and
// stored (its files written to a scratch folder beside the entries, then moved in).
template <typename Result>
std::shared_ptr<Result> cachedStage(
    const std::string& stage, const std::string& key, const StageCache& cache,
    const std::vector<std::string>& files, const std::function<Result(const fs::path&)>& load,
    const std::function<Result()>& compute,
    const std::function<void(const Result&, const fs::path&)>& write) {
  const auto start = std::chrono::steady_clock::now();
  const CacheLookup lookup = cache.find(stage, key);
  auto result = std::make_shared<Result>();
  if (lookup.entry) {
    *result = load(*lookup.entry);
    result->cacheEntry = lookup.entry;
    result->run.fromCache = true;
  } else {
    *result = compute();
    if (cache.enabled()) {
      const fs::path scratch =
          *cache.directory() / (".writing-" + stage + "-" + key + "-" + std::to_string(::getpid()));
      bool stored = false;
      try {
        fs::create_directories(scratch);
        write(*result, scratch);
        std::vector<std::string> present;
        for (const auto& f : files)
          if (fs::exists(scratch / f)) present.push_back(f);
        stored = cache.store(stage, key, scratch, present);
      } catch (const std::exception&) {
        stored = false;  // a cache that cannot be written is not an error of the run
      }
      std::error_code ignored;
      fs::remove_all(scratch, ignored);
      if (stored) result->cacheEntry = cache.find(stage, key).entry;
      result->run.cacheStoreFailed = !stored;
    }
  }
  result->run.key = key;
  result->run.cacheWarning = lookup.warning;
  result->run.seconds = secondsSince(start);
  return result;
}

}  // namespace

StageKeys stageKeys(const std::string& inputFingerprint, const CaseParameters& p) {
  StageKeys k;
  k.correction =
      stageKey("correction", inputFingerprint, stageParameters(p, ParameterStage::Correction));
  k.segmentation =
      stageKey("segmentation", k.correction, stageParameters(p, ParameterStage::Segmentation));
  k.analysis = stageKey("analysis", k.segmentation, stageParameters(p, ParameterStage::Analysis));
  return k;
}

Case::Case(fs::path input, CaseParameters parameters)
    : input_(std::move(input)), parameters_(std::move(parameters)) {}

std::shared_ptr<const CorrectionResult> Case::correction() const {
  std::lock_guard lock(mutex_);
  return correction_;
}

std::shared_ptr<const SegmentationResult> Case::segmentation() const {
  std::lock_guard lock(mutex_);
  return segmentation_;
}

std::shared_ptr<const AnalysisResult> Case::analysis() const {
  std::lock_guard lock(mutex_);
  return analysis_;
}

std::shared_ptr<const FlowSeries> Case::importStudy(const Progress& progress) {
  const dicom::ImportOptions options = parameters_.import;
  if (const auto kept = imported(); kept && importedWith_ == options) return kept;
  auto study = std::make_shared<const FlowSeries>(detail::importInput(input_, options, progress));
  std::lock_guard lock(mutex_);
  imported_ = study;
  importedWith_ = options;
  return study;
}

std::shared_ptr<const FlowSeries> Case::imported() const {
  std::lock_guard lock(mutex_);
  return imported_;
}

std::vector<std::string> Case::warnings() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

StageKeys Case::keys() const { return stageKeys(inputFingerprint(input_), parameters_); }

bool Case::upToDate(ParameterStage stage) const {
  const StageKeys k = keys();
  switch (stage) {
    case ParameterStage::Correction: {
      const auto r = correction();
      return r && r->run.key == k.correction;
    }
    case ParameterStage::Segmentation: {
      const auto r = segmentation();
      return r && r->run.key == k.segmentation;
    }
    case ParameterStage::Analysis: {
      const auto r = analysis();
      return r && r->run.key == k.analysis;
    }
  }
  return false;
}

void Case::run(const StageCache& cache, const Progress& progress,
               const std::function<void(ParameterStage)>& stageDone) {
  const CaseParameters p = parameters_;
  const StageKeys k = keys();
  {
    std::lock_guard lock(mutex_);
    warnings_.clear();
  }
  // This thread is the only writer: it reads the members without the lock, and writes them
  // (and the warnings) under it.
  auto warn = [&](const std::string& warning) {
    std::lock_guard lock(mutex_);
    warnings_.push_back(warning);
  };
  auto note = [&](const StageRun& run, const std::string& stage) {
    if (!run.cacheWarning.empty()) warn(run.cacheWarning);
    if (run.cacheStoreFailed) warn("could not store the " + stage + " stage in the cache");
  };
  auto publish = [&](auto& member, auto result, ParameterStage stage) {
    {
      std::lock_guard lock(mutex_);
      member = std::move(result);
    }
    if (stageDone) stageDone(stage);
  };
  if (!correction_ || correction_->run.key != k.correction) {
    auto result = cachedStage<CorrectionResult>(
        "correction", k.correction, cache, detail::kCorrectionFiles,
        [](const fs::path& entry) { return detail::loadCorrection(entry); },
        [&] {
          // A study importStudy read with these options is corrected as it is (a copy: the
          // imported one stays on screen until the corrected one replaces it).
          const auto study = imported();
          return study && importedWith_ == p.import
                     ? detail::computeCorrection(*study, p, progress)
                     : detail::computeCorrection(input_, p, progress);
        },
        [&](const CorrectionResult& r, const fs::path& dir) {
          detail::writeCorrectionFiles(r, dir, progress);
        });
    // On the corrected velocity: aliasing no longer adds divergence of its own.
    result->encoding = analysis::checkEncoding(*result->series);
    if (result->encoding.anotherIsBetter) {
      if (p.strictEncodingCheck)
        throw InputError(result->encoding.summary() + " (strict_encoding_check)");
      warn(result->encoding.summary());
    }
    if (const std::string skipped = detail::eddyNotAppliedWarning(result->reportJson);
        !skipped.empty())
      warn(skipped);
    note(result->run, "correction");
    {
      std::lock_guard lock(mutex_);
      imported_.reset();  // the corrected study holds all it had
    }
    publish(correction_, std::shared_ptr<const CorrectionResult>(result),
            ParameterStage::Correction);
  }
  if (p.lastStage == LastStage::Correction) return;
  progress.throwIfCancelled();
  if (!segmentation_ || segmentation_->run.key != k.segmentation) {
    const VolumeGeometry grid = correction_->series->geometry;
    auto result = cachedStage<SegmentationResult>(
        "segmentation", k.segmentation, cache, detail::kSegmentationFiles,
        [&](const fs::path& entry) { return detail::loadSegmentation(entry, grid); },
        [&] { return detail::computeSegmentation(*correction_->series, p, progress); },
        [&](const SegmentationResult& r, const fs::path& dir) {
          detail::writeSegmentationFiles(r, grid, dir);
        });
    if (const std::string coverage = detail::segmentationCoverageWarning(*result);
        !coverage.empty())
      warn(coverage);
    note(result->run, "segmentation");
    publish(segmentation_, std::shared_ptr<const SegmentationResult>(result),
            ParameterStage::Segmentation);
  }
  if (p.lastStage == LastStage::Segmentation) return;
  progress.throwIfCancelled();
  if (!analysis_ || analysis_->run.key != k.analysis) {
    const auto start = std::chrono::steady_clock::now();
    auto result = std::make_shared<AnalysisResult>(detail::computeAnalysis(
        correction_->series, segmentation_->segmentation.mask, p, progress));
    result->run.key = k.analysis;
    result->run.seconds = secondsSince(start);
    publish(analysis_, std::shared_ptr<const AnalysisResult>(result), ParameterStage::Analysis);
  }
  const auto flows = planeFlows();
  for (std::size_t i = 0; i < flows.size(); ++i)
    if (flows[i].netFlowNearZero())
      warn("plane " + p.quantification.planes[i].name + ": " + planeFlowWarning(flows[i]));
  for (const auto& name : planesWithoutPathlineSeeds(p, segmentation_.get(), analysis_.get()))
    warn("plane " + name +
         ": no pathline seed lies in the vessel on it, so none is traced from it");
  for (const auto& check : planeConsistency(p, flows))
    if (check.flagged) warn(consistencyWarning(check, p.quantification.consistencyWarningFraction));
}

std::vector<analysis::FlowThroughPlane> Case::planeFlows() const {
  return pipeline::planeFlows(parameters_.quantification.planes, correction().get(),
                              segmentation().get(), analysis().get());
}

std::vector<analysis::ParticleTrace> Case::planePathlines(const Progress& progress) const {
  return pipeline::planePathlines(parameters_, segmentation().get(), analysis().get(), progress);
}

template <class Value, class Parameters, class Compute>
std::shared_ptr<const Value> Case::memoized(Memo<Value, Parameters>& memo,
                                            const Parameters& parameters,
                                            const Compute& compute) const {
  const auto vessel = segmentation();
  const auto flow = analysis();
  {
    std::lock_guard lock(mutex_);
    if (memo.value && memo.segmentation == vessel && memo.analysis == flow &&
        memo.parameters == parameters)
      return memo.value;
  }
  std::shared_ptr<const Value> value = compute(vessel.get(), flow.get());
  std::lock_guard lock(mutex_);
  memo = {vessel, flow, parameters, value};
  return value;
}

std::shared_ptr<const analysis::WallShear> Case::wallShear(const Progress& progress) const {
  return memoized(wallShear_, wallShearInputs(parameters_),
                  [&](const SegmentationResult* vessel, const AnalysisResult* flow) {
                    return std::make_shared<const analysis::WallShear>(
                        caseWallShear(parameters_, vessel, flow, progress));
                  });
}

std::shared_ptr<const analysis::RelativePressure> Case::relativePressure(
    const Progress& progress) const {
  return memoized(
      relativePressure_, parameters_.quantification.blood,
      [&](const SegmentationResult* vessel,
          const AnalysisResult* flow) -> std::shared_ptr<const analysis::RelativePressure> {
        auto field = caseRelativePressure(parameters_, vessel, flow, progress);
        if (!field) return nullptr;
        return std::make_shared<const analysis::RelativePressure>(std::move(*field));
      });
}

}  // namespace flowlens::pipeline
