#include "CaseController.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>
#include <utility>

#include "flowlens/core/BackgroundPriority.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/CaseExport.h"

namespace flowlens::workstation {
namespace {

constexpr qint64 kProgressIntervalMs = 50;

}  // namespace

CaseController::CaseController(QObject* parent)
    : QObject(parent), cache_(pipeline::defaultCacheDirectory()) {
  connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, [this] {
    const Outcome outcome = watcher_.result();
    emit finished(outcome.error.isEmpty(), outcome.error, outcome.warnings);
  });
  connect(&importWatcher_, &QFutureWatcher<QString>::finished, this, [this] {
    const QString error = importWatcher_.result();
    if (case_) imported_ = case_->imported();
    emit imported(error.isEmpty(), error);
    if (std::exchange(runWhenImported_, false)) run();
  });
  connect(&exportWatcher_, &QFutureWatcher<QString>::finished, this, [this] {
    const QString error = exportWatcher_.result();
    emit exported(error.isEmpty(), error.isEmpty() ? exportDirectory_ : error);
  });
}

CaseController::~CaseController() {
  if (running()) {
    progress_.requestCancel();
    watcher_.waitForFinished();
    exportWatcher_.waitForFinished();
    importWatcher_.waitForFinished();
  }
}

void CaseController::open(const QString& input) {
  if (running()) return;
  case_ = std::make_unique<pipeline::Case>(input.toStdString(), parameters_);
  imported_.reset();
  correction_.reset();
  segmentation_.reset();
  analysis_.reset();
  runWhenImported_ = false;
  progress_ = throttledProgress();
  const Progress progress = progress_;
  pipeline::Case* c = case_.get();
  importWatcher_.setFuture(QtConcurrent::run([c, progress]() -> QString {
    lowerThisThreadsPriority();
    try {
      c->importStudy(progress);
      return {};
    } catch (const std::exception& e) {
      return QString::fromStdString(e.what());
    }
  }));
}

std::shared_ptr<const FlowSeries> CaseController::study() const {
  return correction_ ? correction_->series : imported_;
}

QString CaseController::input() const {
  return case_ ? QString::fromStdString(case_->input().string()) : QString();
}

Progress CaseController::throttledProgress() {
  // At most one report per kProgressIntervalMs (and every change of stage): a flood of queued
  // reports would keep the GUI thread from anything else.
  auto lastStage = std::make_shared<std::string>();
  auto sinceLast = std::make_shared<QElapsedTimer>();
  return Progress([this, lastStage, sinceLast](std::string_view stage, double fraction) {
    if (stage == *lastStage && sinceLast->isValid() && sinceLast->elapsed() < kProgressIntervalMs &&
        fraction < 1.0)
      return;
    *lastStage = std::string(stage);
    sinceLast->start();
    emit progress(QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size())), fraction);
  });
}

void CaseController::exportCase(const QString& directory,
                                const std::vector<pipeline::MeasurementPlaneParameters>& planes) {
  if (!case_ || running()) return;
  if (!analysis_) {
    emit exported(false, "run the case (F5) before exporting it");
    return;
  }
  parameters_.quantification.planes = planes;
  case_->setPlanes(planes);  // no stage depends on them: nothing runs again
  exportDirectory_ = directory;
  progress_ = throttledProgress();
  const Progress progress = progress_;
  const pipeline::Case* c = case_.get();
  exportWatcher_.setFuture(
      QtConcurrent::run([c, progress, out = directory.toStdString()]() -> QString {
        lowerThisThreadsPriority();
        try {
          pipeline::exportCase(*c, out, progress);
          return {};
        } catch (const std::exception& e) {
          return QString::fromStdString(e.what());
        }
      }));
}

void CaseController::run() {
  if (importing()) {
    runWhenImported_ = true;
    return;
  }
  if (!case_ || running()) return;
  case_->setParameters(parameters_);
  progress_ = throttledProgress();
  pipeline::Case* c = case_.get();
  // The worker publishes each stage's result to the GUI thread as it is in place.
  auto stageDone = [this, c](pipeline::ParameterStage stage) {
    auto correction = c->correction();
    auto segmentation = c->segmentation();
    auto analysis = c->analysis();
    QMetaObject::invokeMethod(
        this,
        [this, stage, correction, segmentation, analysis] {
          // A stage's new result makes the later ones' out of date: they are dropped until
          // their own new results come, so that no view mixes old and new.
          using Stage = pipeline::ParameterStage;
          correction_ = correction;
          if (correction_) imported_.reset();  // the corrected study replaces it
          segmentation_ = stage == Stage::Correction ? nullptr : segmentation;
          analysis_ = stage == Stage::Analysis ? analysis : nullptr;
          emit stageFinished(static_cast<int>(stage));
        },
        Qt::QueuedConnection);
  };
  const Progress progress = progress_;
  watcher_.setFuture(QtConcurrent::run([this, c, progress, stageDone]() -> Outcome {
    Outcome outcome;
    lowerThisThreadsPriority();  // the window stays responsive on a 2-core machine
    try {
      c->run(cache_, progress, stageDone);
    } catch (const std::exception& e) {
      outcome.error = QString::fromStdString(e.what());
    }
    for (const auto& w : c->warnings()) outcome.warnings << QString::fromStdString(w);
    return outcome;
  }));
}

void CaseController::cancel() { progress_.requestCancel(); }

}  // namespace flowlens::workstation
