#pragma once
// Runs a pipeline::Case off the GUI thread and hands each stage's result to the GUI thread as it
// finishes. The GUI never touches the Case while a run is on: it reads the snapshots this
// controller publishes.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>

#include "flowlens/core/Progress.h"
#include "flowlens/pipeline/Case.h"

namespace flowlens::workstation {

class CaseController : public QObject {
  Q_OBJECT
 public:
  explicit CaseController(QObject* parent = nullptr);
  ~CaseController() override;

  // A new case (a DICOM folder or an exported study); the previous results are dropped and the
  // study is read on a worker thread at once (imported() follows), so that its images show
  // before, and whether or not, the stages run.
  void open(const QString& input);
  bool hasCase() const { return case_ != nullptr; }
  QString input() const;
  // A run, the import or an export is on: the Case is the worker's until it ends.
  bool running() const {
    return watcher_.isRunning() || exportWatcher_.isRunning() || importWatcher_.isRunning();
  }
  // The study opened is being read: run() waits for it.
  bool importing() const { return importWatcher_.isRunning(); }
  const pipeline::CaseParameters& parameters() const { return parameters_; }
  // Takes effect at the next run (a run in progress keeps the parameters it started with).
  void setParameters(const pipeline::CaseParameters& p) { parameters_ = p; }

  // The study the views show: the corrected one once the correction ran, else the one read on
  // open (null until it is read, or when it could not be).
  std::shared_ptr<const FlowSeries> study() const;
  // The results the views show: the latest of each stage (null before it first ran).
  std::shared_ptr<const pipeline::CorrectionResult> correction() const { return correction_; }
  std::shared_ptr<const pipeline::SegmentationResult> segmentation() const { return segmentation_; }
  std::shared_ptr<const pipeline::AnalysisResult> analysis() const { return analysis_; }

 public slots:
  void run();     // the out-of-date stages, on a worker thread (after the import, if it is on)
  void cancel();  // asks the running stage (or export) to stop; finished() (exported()) follows
  // Every case file of the last run into a new folder, as `flowlens-cli process --out` writes
  // them (pipeline::exportCase), on a worker thread, with the flow through `planes` (the
  // review's: they become the case's quantification.planes); exported() follows.
  void exportCase(const QString& directory,
                  const std::vector<pipeline::MeasurementPlaneParameters>& planes);

 signals:
  void progress(const QString& stage, double fraction);  // fraction in [0, 1]
  // The study opened has been read (ok) or not (`message` says why); study() has it.
  void imported(bool ok, const QString& message);
  void stageFinished(int stage);  // a pipeline::ParameterStage; its snapshot is in place
  // ok: every stage ran; else `message` says why not (cancelled, or the error). `warnings`:
  // what the user should know about the results (the encoding check, the cache).
  void finished(bool ok, const QString& message, const QStringList& warnings);
  // ok: the folder is complete; else `message` says why not, and nothing was left behind.
  void exported(bool ok, const QString& message);

 private:
  // Progress reports to the GUI thread, at most one per kProgressIntervalMs.
  Progress throttledProgress();

  std::unique_ptr<pipeline::Case> case_;
  pipeline::CaseParameters parameters_;
  pipeline::StageCache cache_;
  Progress progress_;
  struct Outcome {
    QString error;  // "" when every stage ran
    QStringList warnings;
  };
  QFutureWatcher<Outcome> watcher_;
  QFutureWatcher<QString> exportWatcher_;  // the export's error ("" when it worked)
  QFutureWatcher<QString> importWatcher_;  // the import's error ("" when it worked)
  bool runWhenImported_ = false;           // run() was asked for during the import
  std::shared_ptr<const FlowSeries> imported_;
  QString exportDirectory_;
  std::shared_ptr<const pipeline::CorrectionResult> correction_;
  std::shared_ptr<const pipeline::SegmentationResult> segmentation_;
  std::shared_ptr<const pipeline::AnalysisResult> analysis_;
};

}  // namespace flowlens::workstation
