// The main window's measurement planes: placing them (a line in a slice, or square to the vessel
// at the cursor), editing them (turned by a handle, renamed, their lumen contour dragged or found
// again, removed), showing them in the slices, the table and the cross-section, and the table's
// CSV. Every change is an edit of the review (review/EditHistory.h), so Edit > Undo takes it back.
// Also what is measured on the results beside them, off the GUI thread: the planes' pathlines and
// the wall shear stress.

#include <QDockWidget>
#include <QFileDialog>
#include <QSlider>
#include <QStatusBar>
#include <QtConcurrent/QtConcurrentRun>

#include "CrossSectionView.h"
#include "MainWindow.h"
#include "PlaneFlowView.h"
#include "SliceView.h"
#include "View3D.h"
#include "flowlens/core/BackgroundPriority.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/CasePulseWave.h"
#include "flowlens/pipeline/CaseWallShear.h"
#include "flowlens/pipeline/PlaneFlow.h"
#include "flowlens/review/CrossSection.h"
#include "flowlens/review/PathlineParticles.h"
#include "flowlens/review/PlanePlacement.h"
#include "flowlens/review/PlaneTable.h"

namespace flowlens::workstation {

void MainWindow::connectPlaneViews() {
  connect(planeFlow_, &PlaneFlowView::planeSelected, this, &MainWindow::selectPlane);
  connect(planeFlow_, &PlaneFlowView::planeRenamed, this, &MainWindow::renamePlane);
  connect(planeFlow_, &PlaneFlowView::removeRequested, this,
          [this](int index) { applyEdit(review::removePlane(static_cast<std::size_t>(index))); });
  connect(planeFlow_, &PlaneFlowView::perpendicularRequested, this,
          &MainWindow::placePerpendicularPlane);
  connect(planeFlow_, &PlaneFlowView::exportRequested, this, &MainWindow::choosePlaneTableFile);
  connect(crossSection_, &CrossSectionView::contourEdited, this,
          [this](int index, const std::vector<Eigen::Vector2d>& contour) {
            if (index < 0 || index >= static_cast<int>(state_.planes.size())) return;
            auto plane = state_.planes[static_cast<std::size_t>(index)];
            plane.lumenContourMm = contour;
            editPlane(index, plane, "edit the lumen of");
          });
  connect(crossSection_, &CrossSectionView::outlineRequested, this, &MainWindow::outlinePlane);
  for (auto* slice : slices_)
    connect(slice, &SliceView::planeHandleDragged, this, &MainWindow::turnPlane);
}

void MainWindow::raisePanelOf(QWidget* content) {
  for (auto* d : findChildren<QDockWidget*>())
    if (d->isAncestorOf(content)) d->raise();
}

void MainWindow::selectPlane(int index) {
  if (index < -1 || index >= static_cast<int>(state_.planes.size())) return;
  state_.selectedPlane = index;  // where the reader looks: not an edit
  showPlanes();
}

std::optional<MainWindow::PlaneResults> MainWindow::planeResults() {
  PlaneResults r{controller_.correction(), controller_.segmentation(), controller_.analysis()};
  if (r.correction && r.segmentation && r.analysis) return r;
  statusBar()->showMessage("a measurement plane needs the vessels and the analysis: Run (F5)");
  return std::nullopt;
}

void MainWindow::placePlane(const SliceView* view, const Eigen::Vector3d& fromLps,
                            const Eigen::Vector3d& toLps) {
  const auto r = planeResults();
  if (!r) return;
  try {
    applyEdit(review::addPlane(review::planeDrawnAcross(
        view->slice(), fromLps, toLps, *r->correction->series, r->segmentation->segmentation.mask,
        r->analysis->rrIntervalMs, review::unusedPlaneName(state_.planes))));
  } catch (const InputError& e) {
    statusBar()->showMessage(QString("no plane: ") + e.what());
    return;
  }
  raisePanelOf(planeFlow_);
}

void MainWindow::placePerpendicularPlane() {
  const auto r = planeResults();
  if (!r) return;
  try {
    auto plane = review::planePerpendicularToVessel(state_.cursorLps, *r->correction->series,
                                                    r->segmentation->segmentation.mask,
                                                    r->analysis->rrIntervalMs);
    plane.name = review::unusedPlaneName(state_.planes);
    applyEdit(review::addPlane(plane));
    statusBar()->showMessage(QString("%1: square to the vessel at the cursor, its lumen outlined "
                                     "(drag the outline's points in the cross-section to edit it)")
                                 .arg(QString::fromStdString(plane.name)));
  } catch (const InputError& e) {
    statusBar()->showMessage(QString("no plane: ") + e.what());
    return;
  }
  raisePanelOf(crossSection_);
}

void MainWindow::editPlane(int index, const pipeline::MeasurementPlaneParameters& plane,
                           const std::string& how) {
  if (index < 0 || index >= static_cast<int>(state_.planes.size())) return;
  applyEdit(review::changePlane(static_cast<std::size_t>(index), plane, how));
}

void MainWindow::renamePlane(int index, const QString& name) {
  if (index < 0 || index >= static_cast<int>(state_.planes.size())) return;
  for (std::size_t i = 0; i < state_.planes.size(); ++i)
    if (static_cast<int>(i) != index && state_.planes[i].name == name.toStdString()) {
      statusBar()->showMessage("another plane is called " + name + ": each name is one plane's");
      showPlanes();  // the table shows the old name again
      return;
    }
  auto plane = state_.planes[static_cast<std::size_t>(index)];
  plane.name = name.toStdString();
  editPlane(index, plane, "rename");
}

void MainWindow::turnPlane(int index, const Eigen::Vector3d& axisLps,
                           const Eigen::Vector3d& fromLps, const Eigen::Vector3d& toLps) {
  const auto segmentation = controller_.segmentation();
  const auto study = controller_.study();
  if (!segmentation || !study || index < 0 || index >= static_cast<int>(state_.planes.size()))
    return;
  editPlane(index,
            review::planeTurned(state_.planes[static_cast<std::size_t>(index)], axisLps, fromLps,
                                toLps, study->geometry, segmentation->segmentation.mask),
            "turn");
}

void MainWindow::outlinePlane(int index) {
  const auto segmentation = controller_.segmentation();
  const auto study = controller_.study();
  if (!segmentation || !study || index < 0 || index >= static_cast<int>(state_.planes.size()))
    return;
  auto plane = state_.planes[static_cast<std::size_t>(index)];
  try {
    plane.lumenContourMm =
        review::lumenContour(plane, study->geometry, segmentation->segmentation.mask);
  } catch (const InputError& e) {
    statusBar()->showMessage(QString("no outline: ") + e.what());
    return;
  }
  editPlane(index, plane, "outline the lumen of");
}

void MainWindow::showPlanes() {
  const int selected = state_.selectedPlane;
  for (auto* v : slices_) v->setPlanes(state_.planes, selected);
  view3d_->setPlanes(state_.planes, selected);
  const auto correction = controller_.correction();
  const auto flows =
      pipeline::planeFlows(state_.planes, correction.get(), controller_.segmentation().get(),
                           controller_.analysis().get());
  planeFlow_->setPlanes(state_.planes, flows,
                        correction ? correction->series->triggerTimesMs : std::vector<double>{},
                        selected);
  planeFlow_->setFrame(time_->value());
  tracePathlines();  // the planes or the results they are traced on changed
  std::string consistency = review::planeConsistencyText(shownParameters_, state_.planes, flows);
  if (const auto segmentation = controller_.segmentation();
      segmentation && correction && flows.size() == state_.planes.size()) {
    pipeline::CaseParameters p = shownParameters_;
    p.quantification.planes = state_.planes;
    const auto& series = *correction->series;
    const auto analysis = controller_.analysis();
    const std::string wave = review::pulseWaveText(
        pipeline::casePulseWave(p, flows, series.geometry, segmentation->segmentation.mask,
                                series.triggerTimesMs, analysis ? analysis->rrIntervalMs : 0.0));
    if (!wave.empty()) consistency += (consistency.empty() ? "" : "\n") + wave;
  }
  planesSummary_ = QString::fromStdString(consistency);
  planeFlow_->setConsistency(planesSummary_);
  computePressureDrops();
  crossSection_->setPlane(selected >= 0
                              ? std::optional(state_.planes[static_cast<std::size_t>(selected)])
                              : std::nullopt,
                          selected);
}

void MainWindow::tracePathlines() {
  if (!pathlinesAction_) return;  // before the menus are built
  const auto segmentation = controller_.segmentation();
  const auto analysis = controller_.analysis();
  const bool fromSelection = fromSelectionAction_ && fromSelectionAction_->isChecked();
  if (!pathlinesAction_->isChecked() || !segmentation || !analysis ||
      (state_.planes.empty() && !fromSelection)) {
    view3d_->setPathlines({}, {});
    if (pathlinesAction_->isChecked())
      statusBar()->showMessage("pathlines: place a measurement plane on the results first");
    return;
  }
  pipeline::CaseParameters p = shownParameters_;
  p.quantification.planes = state_.planes;  // the review's planes, as the export measures them
  if (fromSelection) {
    const auto f = static_cast<std::size_t>(std::max(frame(), 0));
    auto voxels = selectionShown().voxels;  // empty: the whole vessel
    pathlineTracer_.setFuture(
        QtConcurrent::run([p, segmentation, analysis, voxels = std::move(voxels), f] {
          lowerThisThreadsPriority();
          return analysis::tracePolylines(
              pipeline::regionPathlines(p, segmentation.get(), analysis.get(), voxels, f));
        }));
    return;
  }
  pathlineTracer_.setFuture(QtConcurrent::run([p, segmentation, analysis] {
    lowerThisThreadsPriority();
    return analysis::tracePolylines(
        pipeline::planePathlines(p, segmentation.get(), analysis.get()));
  }));
}

void MainWindow::showPathlines() {
  if (!pathlinesAction_->isChecked()) return;
  const auto analysis = controller_.analysis();
  const int f = frame();
  if (!particlesAction_->isChecked() || !analysis || f < 0 ||
      f >= static_cast<int>(analysis->filtered->frameCount())) {
    view3d_->setPathlines(tracedPathlines_.lines, tracedPathlines_.speedsCmS);
    return;
  }
  auto particles = review::particleTails(
      tracedPathlines_, analysis->filtered->triggerTimesMs[static_cast<std::size_t>(f)],
      review::kParticleTailMs, analysis->rrIntervalMs);
  view3d_->setPathlines(std::move(particles.lines), std::move(particles.speedsCmS),
                        &tracedPathlines_.speedsCmS);
}

void MainWindow::computeWallShear() {
  const auto segmentation = controller_.segmentation();
  const auto analysis = controller_.analysis();
  const pipeline::CaseParameters p = shownParameters_;
  if (analysis == wallShearOf_ && pipeline::wallShearInputs(p) == wallShearInputs_) return;
  wallShearOf_ = analysis;
  wallShearInputs_ = pipeline::wallShearInputs(p);
  view3d_->setWallShear(nullptr);
  if (!segmentation || !analysis) return;
  wallShearComputer_.setFuture(QtConcurrent::run([p, segmentation, analysis] {
    lowerThisThreadsPriority();
    return std::make_shared<const analysis::WallShear>(
        pipeline::caseWallShear(p, segmentation.get(), analysis.get()));
  }));
}

void MainWindow::computePressureDrops() {
  const int request = ++pressureRequest_;
  const auto segmentation = controller_.segmentation();
  const auto analysis = controller_.analysis();
  if (!segmentation || !analysis || state_.planes.size() < 2) return;
  pipeline::CaseParameters p = shownParameters_;
  p.quantification.planes = state_.planes;  // the review's planes, as the export measures them
  pressureComputer_.setFuture(QtConcurrent::run([p, segmentation, analysis, request] {
    lowerThisThreadsPriority();
    return std::pair(request, pipeline::pressureDrops(p, segmentation.get(), analysis.get()));
  }));
}

void MainWindow::choosePlaneTableFile() {
  const QString file = QFileDialog::getSaveFileName(this, "Export the planes' table", QString(),
                                                    "CSV tables (*.csv)");
  if (!file.isEmpty()) exportPlaneTable(file.endsWith(".csv") ? file : file + ".csv");
}

bool MainWindow::exportPlaneTable(const QString& file) {
  const auto correction = controller_.correction();
  const auto flows =
      pipeline::planeFlows(state_.planes, correction.get(), controller_.segmentation().get(),
                           controller_.analysis().get());
  if (state_.planes.empty() || flows.size() != state_.planes.size()) {
    statusBar()->showMessage("no planes measured: place one on a case that has run");
    return false;
  }
  try {
    review::writePlaneTable(state_.planes, flows, file.toStdString());
    const auto curves = review::curvesFileBeside(file.toStdString());
    review::writePlaneCurves(state_.planes, flows, correction->series->triggerTimesMs, curves);
    statusBar()->showMessage("the planes' table is in " + file + ", their curves in " +
                             QString::fromStdString(curves.string()));
    return true;
  } catch (const std::exception& e) {
    statusBar()->showMessage(QString("the table was not written: ") + e.what());
    return false;
  }
}

}  // namespace flowlens::workstation
