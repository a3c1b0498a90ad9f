#pragma once
// One case in memory: an input study, its parameters, and the typed result of each stage
// (StageResults.h). run() brings the stages up to date with the parameters: a stage runs again
// only when its parameters, its input or an earlier stage changed, and takes its result from the
// stage cache when the cache has it. The CLI's `process` is a Case run and exported
// (CaseExport.h); the workstation keeps one Case and reruns it as parameters change.

#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "flowlens/analysis/RelativePressure.h"
#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/ParameterSchema.h"
#include "flowlens/pipeline/StageCache.h"
#include "flowlens/pipeline/StageResults.h"

namespace flowlens::pipeline {

// The stage cache's key of each stage: a hash of the input's fingerprint (inputFingerprint) and
// of the parameters of the stage and of every stage before it (each parameter's stage: the
// parameter schema).
struct StageKeys {
  std::string correction, segmentation, analysis;
};
StageKeys stageKeys(const std::string& inputFingerprint, const CaseParameters& parameters);

class Case {
 public:
  // `input`: a DICOM directory or a study exported by `import` / `process`.
  explicit Case(std::filesystem::path input, CaseParameters parameters = {});

  const std::filesystem::path& input() const { return input_; }
  const CaseParameters& parameters() const { return parameters_; }
  // Stages whose result no longer matches become out of date; results stay readable until a
  // run replaces them.
  void setParameters(CaseParameters parameters) { parameters_ = std::move(parameters); }
  // The measurement planes alone: no stage goes out of date (planeFlows). Not during a run.
  void setPlanes(std::vector<MeasurementPlaneParameters> planes) {
    parameters_.quantification.planes = std::move(planes);
  }

  // Runs every stage up to parameters().lastStage that is out of date, in order; `stageDone`
  // (if any) is called, on the running thread, as each stage's new result is in place. Throws
  // InputError (bad input or parameters) or CancelledError; a stage that throws leaves its
  // previous result (and the later ones) as they were, and the stages before it keep their new
  // results. `warnings` gains what the user should know (encoding check, cache problems).
  // Other threads may read the results and warnings while a run is on; only one run at a time,
  // and setParameters() not during one.
  void run(const StageCache& cache, const Progress& progress = {},
           const std::function<void(ParameterStage)>& stageDone = {});

  // The study as read from the input, before any correction: what the workstation shows as soon
  // as a case is opened, while (or whether or not) the stages run. Reads the input once per
  // import options and keeps the study until the correction stage has its own result, which
  // then starts from it instead of reading the input again. Throws InputError or
  // CancelledError; not during a run.
  std::shared_ptr<const FlowSeries> importStudy(const Progress& progress = {});
  // The last study importStudy read (null before, or once the correction took it over).
  std::shared_ptr<const FlowSeries> imported() const;

  // The latest results (null before the stage first ran); a holder keeps a result alive after a
  // run replaced it.
  std::shared_ptr<const CorrectionResult> correction() const;
  std::shared_ptr<const SegmentationResult> segmentation() const;
  std::shared_ptr<const AnalysisResult> analysis() const;
  // Whether a stage's result matches the current parameters and input.
  bool upToDate(ParameterStage stage) const;
  // The flow through each of parameters().quantification.planes, measured now on the latest
  // results (empty before the analysis ran). The planes are not part of any stage's key: they
  // can be moved, added or removed without running a stage again.
  std::vector<analysis::FlowThroughPlane> planeFlows() const;
  // The planes' pathlines (quantification.pathlines), traced now on the latest results.
  std::vector<analysis::ParticleTrace> planePathlines(const Progress& progress = {}) const;
  // The wall shear stress (quantification.wall_shear) on the latest results, computed once for
  // them and these parameters (no frames before the analysis ran). Not during a run.
  std::shared_ptr<const analysis::WallShear> wallShear(const Progress& progress = {}) const;
  // The relative pressure in the vessel (quantification.blood) on the latest results, computed
  // once for them and these parameters (null before the analysis ran). Not during a run.
  std::shared_ptr<const analysis::RelativePressure> relativePressure(
      const Progress& progress = {}) const;

  std::vector<std::string> warnings() const;  // of the last run

 private:
  StageKeys keys() const;

  std::filesystem::path input_;
  CaseParameters parameters_;
  std::shared_ptr<const FlowSeries> imported_;
  dicom::ImportOptions importedWith_;  // the import options imported_ was read with
  std::shared_ptr<const CorrectionResult> correction_;
  std::shared_ptr<const SegmentationResult> segmentation_;
  std::shared_ptr<const AnalysisResult> analysis_;
  std::vector<std::string> warnings_;
  // A quantity measured on the latest results, kept while they and its parameters stay the same.
  template <class Value, class Parameters>
  struct Memo {
    std::shared_ptr<const SegmentationResult> segmentation;
    std::shared_ptr<const AnalysisResult> analysis;
    Parameters parameters;
    std::shared_ptr<const Value> value;
  };
  template <class Value, class Parameters, class Compute>
  std::shared_ptr<const Value> memoized(Memo<Value, Parameters>& memo, const Parameters& parameters,
                                        const Compute& compute) const;
  // guarded by mutex_
  mutable Memo<analysis::WallShear, WallShearInputs> wallShear_;
  mutable Memo<analysis::RelativePressure, analysis::BloodProperties> relativePressure_;
  mutable std::mutex mutex_;  // guards the results and warnings against readers on other threads
};

}  // namespace flowlens::pipeline
