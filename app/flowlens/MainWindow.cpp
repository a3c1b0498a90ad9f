#include "MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QBuffer>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QScopedValueRollback>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "CohortView.h"
#include "CrossSectionView.h"
#include "CurvesView.h"
#include "CutawayPanel.h"
#include "ParameterPanel.h"
#include "PlaneFlowView.h"
#include "PodSpectrumView.h"
#include "ScatterPlot.h"
#include "SliceView.h"
#include "StudyBrowser.h"
#include "View3D.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/PhantomCase.h"
#include "flowlens/report/CaseReport.h"
#include "flowlens/report/CaseReportRenders.h"
#include "flowlens/review/PatientBanner.h"
#include "flowlens/review/PlanePlacement.h"
#include "flowlens/review/PlaneTable.h"
#include "flowlens/review/VortexPicking.h"

namespace flowlens::workstation {
namespace {

constexpr int kRecentCases = 8;
constexpr int kCineIntervalMs = 120;

QDockWidget* dock(QMainWindow* window, const QString& title, QWidget* content,
                  Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, window);
  d->setObjectName(title);  // saveState() needs names
  d->setWidget(content);
  window->addDockWidget(area, d);
  return d;
}

// A panel of the tabbed group beside the slices: it scrolls when the dock is smaller than it
// needs, so that the panels' minimum sizes do not make the window taller than a 720-line screen.
QDockWidget* panelDock(QMainWindow* window, const QString& title, QWidget* content) {
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(content);
  return dock(window, title, scroll, Qt::RightDockWidgetArea);
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("FlowLens");
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  auto* placeholder = new QWidget;
  placeholder->setMaximumSize(0, 0);
  setCentralWidget(placeholder);

  view3d_ = new View3D;
  dock(this, "3D", view3d_, Qt::LeftDockWidgetArea);
  const SliceOrientation orientations[] = {SliceOrientation::Axial, SliceOrientation::Coronal,
                                           SliceOrientation::Sagittal};
  for (int i = 0; i < 3; ++i) {
    slices_[i] = new SliceView(orientations[i]);
    const QString name = QString::fromStdString(sliceOrientationName(orientations[i]));
    dock(this, name.left(1).toUpper() + name.mid(1), slices_[i],
         i == 0 ? Qt::LeftDockWidgetArea : Qt::RightDockWidgetArea);
    connect(slices_[i], &SliceView::cursorPicked, this,
            [this](const Eigen::Vector3d& lps) { applyEdit(review::moveCursor(lps)); });
    // Each view's own window and level, unless the reader links them.
    connect(slices_[i], &SliceView::windowDragged, this, [this, i](double low, double high) {
      if (!linkWindows_->isChecked()) return;
      for (int other = 0; other < 3; ++other)
        if (other != i) slices_[other]->setWindow(low, high);
    });
    connect(slices_[i], &SliceView::windowMenuRequested, this,
            [this, view = slices_[i]](const QPoint& at) {
              QMenu menu;
              addWindowPresets(&menu, {view});
              menu.exec(at);
            });
    connect(slices_[i], &SliceView::lineDrawn, this,
            [this, view = slices_[i]](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
              placePlane(view, from, to);
            });
  }

  curves_ = new CurvesView;
  connect(curves_, &CurvesView::frameHovered, this, [this](int f) { time_->setValue(f); });

  auto* side = new QWidget;
  auto* sideLayout = new QVBoxLayout(side);
  // Shown when a case opens with the parameters edited for the one before: kept, unless reset.
  keptParameters_ = new QWidget;
  keptParameters_->setObjectName("keptParameters");
  auto* keptLayout = new QHBoxLayout(keptParameters_);
  keptLayout->setContentsMargins(0, 0, 0, 0);
  auto* keptText = new QLabel("The parameters edited for the previous case are kept.");
  keptText->setWordWrap(true);
  keptLayout->addWidget(keptText, 1);
  auto* reset = new QPushButton("Reset to the defaults");
  reset->setObjectName("resetParameters");
  connect(reset, &QPushButton::clicked, this, [this] {
    applyEdit(review::changeParameters(shownParameters_, pipeline::CaseParameters{}));
    keptParameters_->hide();
  });
  keptLayout->addWidget(reset);
  keptParameters_->hide();
  sideLayout->addWidget(keptParameters_);
  panel_ = new ParameterPanel;
  // Each change of a field is an edit: Undo sets it back.
  connect(panel_, &ParameterPanel::changed, this, [this] {
    if (showingEdit_) return;  // the panel is being set, not edited
    pipeline::CaseParameters now;
    try {
      now = panel_->parameters();
    } catch (const InputError&) {
      return;  // not valid together yet: the panel says why
    }
    review::ReviewSession before = session();
    before.parameters = shownParameters_;
    recordEdit(before, review::changeParameters(shownParameters_, now));
    shownParameters_ = now;
  });
  sideLayout->addWidget(panel_);
  auto* runButton = new QPushButton("Run (F5)");
  runButton->setObjectName("run");
  runButton->setToolTip(
      "Run the stages whose parameters changed; the others come from memory or the cache");
  connect(runButton, &QPushButton::clicked, this, &MainWindow::run);
  sideLayout->addWidget(runButton);
  // Parameters before a run, curves after it: they share a place, as tabs.
  QDockWidget* parameters = dock(this, "Parameters", side, Qt::RightDockWidgetArea);
  QDockWidget* curvesDock = panelDock(this, "Curves", curves_);
  tabifyDockWidget(parameters, curvesDock);
  planeFlow_ = new PlaneFlowView;
  connect(planeFlow_, &PlaneFlowView::frameHovered, this, [this](int f) { time_->setValue(f); });
  QDockWidget* planeDock = panelDock(this, "Planes", planeFlow_);
  tabifyDockWidget(curvesDock, planeDock);
  crossSection_ = new CrossSectionView;
  tabifyDockWidget(planeDock, panelDock(this, "Cross-section", crossSection_));
  connectPlaneViews();
  pod_ = new PodSpectrumView;
  QDockWidget* podDock = panelDock(this, "POD spectrum", pod_);
  tabifyDockWidget(planeDock, podDock);
  scatter_ = new ScatterPlot;
  QDockWidget* scatterDock = panelDock(this, "Scatterplot", scatter_);
  tabifyDockWidget(podDock, scatterDock);
  cutaways_ = new CutawayPanel(view3d_);
  tabifyDockWidget(scatterDock, panelDock(this, "Cutaways", cutaways_));
  connect(cutaways_, &CutawayPanel::edited, this,
          [this](const review::SessionCutaways& before, const review::Edit& edit) {
            review::ReviewSession s = session();
            s.cutaways = before;
            recordEdit(s, edit);
          });
  // Brushed voxels light up in the slices and the 3D view.
  connect(scatter_, &ScatterPlot::brushed, this, [this](const review::DegreeOfInterest& doi) {
    if (!showingEdit_) recordEdit(session(), review::brushBox(scatter_->lastBrush()));
    state_.brush = scatter_->lastBrush();
    state_.selectedTrack = 0;
    brushed_ = doi;
    const auto correction = controller_.correction();
    brushedSurface_ = correction ? review::voxelSetSurface(correction->series->geometry, doi.voxels)
                                 : TriangleMesh{};
    showSelection();
  });
  connect(view3d_, &View3D::rayPicked, this, &MainWindow::pickVortex);
  parameters->raise();

  auto* patient = addToolBar("Patient");
  patient->setObjectName("Patient");
  banner_ = new QLabel("no case open");
  banner_->setObjectName("patientBanner");
  banner_->setToolTip("Whom and what the case is (View > Anonymise hides it)");
  // Beside the banner, in sight whatever the status bar says: why a run stopped, what the
  // results' warnings are (the whole text in the tooltip).
  warningLabel_ = new QLabel;
  warningLabel_->setObjectName("warnings");
  warningLabel_->setStyleSheet("color: #b00020; font-weight: bold");
  warningLabel_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  auto* identity = new QWidget;
  identity->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  auto* identityLayout = new QHBoxLayout(identity);
  identityLayout->setContentsMargins(0, 0, 0, 0);
  identityLayout->setSpacing(16);
  identityLayout->addWidget(banner_);
  identityLayout->addWidget(warningLabel_, 1);
  patient->addWidget(identity);
  addToolBarBreak();
  auto* bar = addToolBar("Time");
  bar->setObjectName("Time");
  quantity_ = new QComboBox;
  quantity_->setObjectName("quantity");
  for (auto q : review::sliceQuantities()) quantity_->addItem(quantityName(q), static_cast<int>(q));
  quantity_->setToolTip(
      "What the slice views show: the study's images as soon as it is read (magnitude, velocity "
      "components, speed, each encoding's phase, where aliasing shows as a jump from +pi to "
      "-pi), then what the analysis adds");
  connect(quantity_, &QComboBox::currentIndexChanged, this, [this] {
    for (auto* s : slices_)
      s->setQuantity(static_cast<SliceQuantity>(quantity_->currentData().toInt()));
  });
  bar->addWidget(quantity_);
  // Window presets of the quantity shown (review::windowPresets), for every slice view; a
  // right click in one view offers them for that view alone.
  auto* presets = new QToolButton;
  presets->setObjectName("windowPresets");
  presets->setText("Window");
  presets->setToolTip(
      "Window and level presets of the quantity the slices show, for every view (right-click a "
      "view for its own)");
  presets->setPopupMode(QToolButton::InstantPopup);
  auto* presetMenu = new QMenu(presets);
  presets->setMenu(presetMenu);
  linkWindows_ = new QAction("Same window in every view", this);
  linkWindows_->setObjectName("linkWindows");
  linkWindows_->setCheckable(true);
  linkWindows_->setToolTip("A window dragged in one slice view is set in the others");
  connect(presetMenu, &QMenu::aboutToShow, this, [this, presetMenu] {
    presetMenu->clear();
    addWindowPresets(presetMenu, {std::begin(slices_), std::end(slices_)});
  });
  bar->addWidget(presets);
  overlay_ = new QComboBox;
  overlay_->setObjectName("overlay");
  for (auto o : {VelocityOverlay::None, VelocityOverlay::Arrows, VelocityOverlay::ThroughPlane})
    overlay_->addItem(overlayName(o), static_cast<int>(o));
  overlay_->setToolTip(
      "The corrected velocity over the slices, in the vessel: in-plane arrows or the "
      "through-plane component in colour");
  connect(overlay_, &QComboBox::currentIndexChanged, this, [this] {
    for (auto* s : slices_)
      s->setOverlay(static_cast<VelocityOverlay>(overlay_->currentData().toInt()));
  });
  bar->addWidget(overlay_);
  auto* style = new QComboBox;
  style->setObjectName("style3d");
  for (auto s : render::displayStyles()) {
    style->addItem(QString::fromStdString(render::displayStyleLabel(s)), static_cast<int>(s));
    style->setItemData(style->count() - 1,
                       QString::fromStdString("render --style " + render::displayStyleName(s)),
                       Qt::ToolTipRole);
  }
  style->setCurrentIndex(style->findData(static_cast<int>(render::DisplayStyle::Smart)));
  style->setToolTip(
      "How the 3D view draws the surfaces: solid (Phong or Gooch shading), see-through (plain "
      "blending, or the illustration buffer's constant, angle-based and normal-variation "
      "transparency), smart transparency, or the flow texture (LIC); solid while the camera "
      "moves");
  auto* colouring = new QComboBox;
  colouring->setObjectName("flowColouring");
  for (auto c : analysis::surfaceColourings())
    colouring->addItem(QString::fromStdString(analysis::surfaceColouringName(c)),
                       static_cast<int>(c));
  colouring->setToolTip(
      "What colours the flow texture: the surface speed of the frame (cm/s), when in the cycle "
      "it peaks (ms), the distance along each surface from the cursor (mm), or the vessel wall's "
      "shear stress: of the frame (wss, Pa), averaged over the cycle (tawss, Pa) or its "
      "oscillatory shear index (osi, 0 to 0.5)");
  colouring->setEnabled(false);
  connect(colouring, &QComboBox::currentIndexChanged, this, [this, colouring] {
    view3d_->setFlowColouring(
        static_cast<analysis::SurfaceColouring>(colouring->currentData().toInt()));
  });
  connect(style, &QComboBox::currentIndexChanged, this, [this, style, colouring] {
    const auto chosen = static_cast<render::DisplayStyle>(style->currentData().toInt());
    view3d_->setStyle(chosen);
    colouring->setEnabled(chosen == render::DisplayStyle::Lic);
  });
  bar->addWidget(style);
  bar->addWidget(colouring);
  // An action of the window, so that Space plays wherever the focus is (but in a text field).
  playAction_ = new QAction("Play", this);
  playAction_->setObjectName("play");
  playAction_->setCheckable(true);
  playAction_->setShortcut(Qt::Key_Space);
  playAction_->setToolTip("Cine playback over the cardiac cycle (Space)");
  connect(playAction_, &QAction::toggled, this, [this](bool on) {
    on ? cine_.start() : cine_.stop();
    view3d_->setPlaying(on);
    playAction_->setText(on ? "Pause" : "Play");
  });
  addAction(playAction_);
  auto* play = new QToolButton;
  play->setObjectName("playButton");
  play->setDefaultAction(playAction_);
  play->setToolButtonStyle(Qt::ToolButtonTextOnly);
  play->setMinimumWidth(play->fontMetrics().horizontalAdvance("Pause") + 24);
  bar->addWidget(play);
  time_ = new QSlider(Qt::Horizontal);
  time_->setObjectName("time");
  time_->setRange(0, 0);
  time_->setToolTip("Time in the cardiac cycle (Left / Right: previous / next frame)");
  connect(time_, &QSlider::valueChanged, this, &MainWindow::setFrame);
  bar->addWidget(time_);
  timeLabel_ = new QLabel("no case");
  timeLabel_->setMinimumWidth(timeLabel_->fontMetrics().horizontalAdvance("frame 99, 9999 ms"));
  bar->addWidget(timeLabel_);
  // What the voxel under the cursor holds, in this frame (review::valuesAtCursor).
  addToolBarBreak();
  auto* readoutBar = addToolBar("Cursor");
  readoutBar->setObjectName("Cursor");
  readout_ = new QLabel;
  readout_->setObjectName("readout");
  readout_->setToolTip("The voxel under the cursor and what it holds in this frame");
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // However long the line, it never widens the window (it is clipped; the tooltip has it all).
  readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  auto* readoutRow = new QWidget;  // a toolbar gives room only to a widget that asks for it
  readoutRow->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  auto* readoutLayout = new QHBoxLayout(readoutRow);
  readoutLayout->setContentsMargins(4, 0, 4, 0);
  readoutLayout->addWidget(readout_);
  readoutBar->addWidget(readoutRow);
  cine_.setInterval(kCineIntervalMs);
  connect(&cine_, &QTimer::timeout, this, [this] {
    time_->setValue(time_->maximum() > 0 ? (time_->value() + 1) % (time_->maximum() + 1) : 0);
  });

  stageLabel_ = new QLabel;
  progressBar_ = new QProgressBar;
  progressBar_->setRange(0, 100);
  progressBar_->setMaximumWidth(220);
  progressBar_->hide();
  cancelButton_ = new QPushButton("Cancel");
  cancelButton_->setObjectName("cancel");
  cancelButton_->hide();
  connect(cancelButton_, &QPushButton::clicked, &controller_, &CaseController::cancel);
  statusBar()->addPermanentWidget(stageLabel_);
  statusBar()->addPermanentWidget(progressBar_);
  statusBar()->addPermanentWidget(cancelButton_);

  connect(&controller_, &CaseController::progress, this, [this](const QString& stage, double f) {
    stageLabel_->setText(stage);
    progressBar_->setValue(static_cast<int>(100.0 * f));
  });
  connect(&controller_, &CaseController::stageFinished, this, &MainWindow::showResults);
  connect(&controller_, &CaseController::imported, this, &MainWindow::studyRead);
  connect(&controller_, &CaseController::finished, this,
          [this](bool ok, const QString& message, const QStringList& warnings) {
            progressBar_->hide();
            cancelButton_->hide();
            stageLabel_->clear();
            view3d_->setBusy(false);
            statusBar()->showMessage(ok ? "done" : "stopped: " + message);
            restoreSelection();
            // Warnings stay in sight (the encoding check may say the velocity axes are wrong),
            // and so does why a run stopped: the images stay on screen without the analysis.
            QStringList shown = warnings;
            if (!ok) shown.prepend("the analysis stopped: " + message);
            warningLabel_->setText(
                shown.isEmpty() ? QString()
                : ok            ? QString("%1 warning(s): %2").arg(shown.size()).arg(shown.front())
                                : shown.front());
            warningLabel_->setToolTip(shown.join("\n"));
          });
  connect(&controller_, &CaseController::exported, this, [this](bool ok, const QString& message) {
    stageLabel_->clear();
    progressBar_->hide();
    if (pendingReport_) return writeReport(ok, message);
    statusBar()->showMessage(ok ? "exported the case files to " + message
                                : "the case files were not exported: " + message);
  });
  connect(&phantomWriter_, &QFutureWatcher<QString>::finished, this, &MainWindow::phantomWritten);
  connect(&pathlineTracer_, &QFutureWatcher<analysis::TracePolylines>::finished, this, [this] {
    if (!pathlinesAction_->isChecked()) return;
    tracedPathlines_ = pathlineTracer_.result();
    statusBar()->showMessage(QString("%1 pathlines from the %2")
                                 .arg(tracedPathlines_.lines.lines.size())
                                 .arg(fromSelectionAction_->isChecked() ? "selection" : "planes"));
    showPathlines();
  });
  connect(&wallShearComputer_,
          &QFutureWatcher<std::shared_ptr<const analysis::WallShear>>::finished, this, [this] {
            // Only the latest results' (an older computation may finish after a newer started).
            if (wallShearOf_ == controller_.analysis() &&
                wallShearInputs_ == pipeline::wallShearInputs(shownParameters_))
              view3d_->setWallShear(wallShearComputer_.result());
          });
  connect(&pressureComputer_,
          &QFutureWatcher<std::pair<int, std::vector<pipeline::PressureDrop>>>::finished, this,
          [this] {
            const auto [request, drops] = pressureComputer_.result();
            if (request != pressureRequest_) return;  // the planes moved since
            const auto correction = controller_.correction();
            const std::string text = review::pressureDropText(
                drops, correction ? correction->series->triggerTimesMs : std::vector<double>{});
            if (text.empty()) return;
            planeFlow_->setConsistency(planesSummary_ + (planesSummary_.isEmpty() ? "" : "\n") +
                                       QString::fromStdString(text));
          });
  connect(&reportRenderer_, &QFutureWatcher<RenderedReport>::finished, this,
          &MainWindow::reportRendered);
  buildMenus();
  QSettings settings;
  setAnonymised(settings.value("anonymise", false).toBool());
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus() {
  auto* file = menuBar()->addMenu("&File");
  file->addAction("&Open study folder...", QKeySequence::Open, this,
                  &MainWindow::chooseStudyFolder);
  openPhantomAction_ = file->addAction("Open the built-in &phantom", QKeySequence("Ctrl+Shift+O"),
                                       this, &MainWindow::openBuiltInPhantom);
  file->addAction("Open &session...", QKeySequence("Ctrl+Alt+O"), this, &MainWindow::openSession);
  file->addAction("&Save session as...", QKeySequence::Save, this, &MainWindow::saveSessionAs);
  recentMenu_ = file->addMenu("&Recent cases");
  refreshRecentMenu();
  file->addAction("&Export the case files...", QKeySequence("Ctrl+E"), this,
                  &MainWindow::exportCaseFiles);
  file->addAction("Export the &report...", QKeySequence("Ctrl+R"), this,
                  &MainWindow::chooseReportFile);
  file->addAction("Export the planes' &table (CSV)...", this, &MainWindow::choosePlaneTableFile);
  file->addAction("Open a &cohort folder...", this, &MainWindow::chooseCohortFolder);
  auto* shots = file->addMenu("Save screens&hot of");
  shots->addAction("the &window...", QKeySequence("Ctrl+Shift+S"), this,
                   [this] { saveScreenshot(this); });
  shots->addAction("the &3D view...", this, [this] { saveScreenshot(view3d_); });
  for (auto* slice : slices_)
    shots->addAction(
        "the " + QString::fromStdString(sliceOrientationName(slice->orientation())) + " view...",
        this, [this, slice] { saveScreenshot(slice); });
  file->addSeparator();
  file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);
  auto* editMenu = menuBar()->addMenu("&Edit");
  undoAction_ = editMenu->addAction("&Undo", QKeySequence::Undo, this, &MainWindow::undo);
  undoAction_->setObjectName("undo");
  redoAction_ = editMenu->addAction("&Redo", QKeySequence::Redo, this, &MainWindow::redo);
  redoAction_->setObjectName("redo");
  updateEditActions();
  auto* caseMenu = menuBar()->addMenu("&Case");
  caseMenu->addAction("&Run", QKeySequence(Qt::Key_F5), this, &MainWindow::run);
  caseMenu->addAction("&Cancel", QKeySequence(Qt::Key_Escape), &controller_,
                      &CaseController::cancel);
  caseMenu->addAction("Plane &perpendicular to the vessel at the cursor", QKeySequence(Qt::Key_P),
                      this, &MainWindow::placePerpendicularPlane);
  caseMenu->addAction("&Next frame", QKeySequence(Qt::Key_Right), this,
                      [this] { time_->setValue(time_->value() + 1); });
  caseMenu->addAction("&Previous frame", QKeySequence(Qt::Key_Left), this,
                      [this] { time_->setValue(time_->value() - 1); });
  auto* viewMenu = menuBar()->addMenu("&View");
  anonymiseAction_ = viewMenu->addAction("&Anonymise", QKeySequence("Ctrl+Shift+A"), this,
                                         [this](bool on) { setAnonymised(on); });
  anonymiseAction_->setCheckable(true);
  anonymiseAction_->setToolTip(
      "Hide the patient's name, ID, dates and the study's folder in the window and screenshots");
  viewMenu->addAction(playAction_);
  pathlinesAction_ =
      viewMenu->addAction("Path&lines from the planes", this, [this] { tracePathlines(); });
  pathlinesAction_->setObjectName("pathlines");
  pathlinesAction_->setCheckable(true);
  pathlinesAction_->setToolTip(
      "Draw the blood's paths over one cycle from each measurement plane in the 3D view, "
      "coloured by speed (quantification.pathlines; docs/methods/particle-traces.md)");
  fromSelectionAction_ = viewMenu->addAction("Pathlines from the &selection", this, [this] {
    // Choosing it shows pathlines; leaving it goes back to the planes'.
    if (fromSelectionAction_->isChecked()) pathlinesAction_->setChecked(true);
    tracePathlines();
  });
  fromSelectionAction_->setObjectName("pathlinesFromSelection");
  fromSelectionAction_->setCheckable(true);
  fromSelectionAction_->setToolTip(
      "Release the pathlines from the picked vortex or the brushed voxels of the frame shown "
      "(nothing selected: from the whole vessel) instead of the planes; choose it again to "
      "release them from a new selection or frame");
  particlesAction_ =
      viewMenu->addAction("Pathlines as moving &particles", this, [this] { showPathlines(); });
  particlesAction_->setObjectName("pathlineParticles");
  particlesAction_->setCheckable(true);
  particlesAction_->setToolTip(
      "Draw each pathline as its particle at the frame's time with a short tail (30 ms), so that "
      "Play animates the blood's motion");
  viewMenu->addAction("&Reset the slices' zoom", QKeySequence("Ctrl+0"), this, [this] {
    for (auto* v : slices_) v->resetView();
  });
  auto* panels = viewMenu->addMenu("&Panels");  // each panel shown or hidden
  for (QDockWidget* d : findChildren<QDockWidget*>()) panels->addAction(d->toggleViewAction());
  auto* help = menuBar()->addMenu("&Help");
  help->addAction("&Mouse", QKeySequence::HelpContents, this,
                  [this] { QMessageBox::information(this, "Mouse", mouseHelp()); });
  help->addAction("&Keyboard shortcuts", this, [this] {
    QMessageBox::information(this, "Keyboard shortcuts", keyboardShortcutsHelp());
  });
  help->addAction("&About FlowLens", this, [this] {
    QMessageBox::about(this, "About FlowLens",
                       QString("FlowLens %1: a workstation for 4D flow MRI.\nQt %2, OpenGL: %3")
                           .arg(FLOWLENS_VERSION, qVersion(), view3d_->glDescription()));
  });
}

QString MainWindow::mouseHelp() const {
  return "Slice views: click moves the cursor; the wheel moves it to the next slice (forward: away "
         "from you) or the previous one; Ctrl and the wheel zoom about the mouse, Ctrl and a drag "
         "pan; drag with the right button across a vessel places a measurement plane, and a right "
         "click offers the view's window presets; drag with the middle button (or Shift and the "
         "left button) sets the view's window (right: wider) and level (up: higher); double-click "
         "resets it. The bar under the toolbar reads out the cursor's voxel.\n"
         "3D view: drag orbits, the wheel zooms, Ctrl and a drag (or the middle button) pan, a "
         "click picks a vortex (a click beside every "
         "vortex clears the selection); a cutaway added by hand: drag the disc at its centre to "
         "move it, the square on its rim to scale it.\nScatterplot: drag a box to brush voxels.\n"
         "Curves and plots: hovering a point moves the time.\n";
}

// Read from the actions themselves, menu by menu, so that it cannot miss or misname one.
QString MainWindow::keyboardShortcutsHelp() const {
  QString text;
  for (QMenu* menu : menuBar()->findChildren<QMenu*>()) {
    QString keys;
    for (QAction* action : menu->actions())
      if (!action->shortcut().isEmpty())
        keys += "  " + action->shortcut().toString(QKeySequence::NativeText) + "\t" +
                QString(action->text()).remove('&').remove("...") + "\n";
    if (!keys.isEmpty()) text += QString(menu->title()).remove('&') + "\n" + keys;
  }
  return text;
}

SliceView* MainWindow::sliceView(SliceOrientation orientation) const {
  for (auto* s : slices_)
    if (s->orientation() == orientation) return s;
  return nullptr;
}

int MainWindow::frame() const { return time_->value(); }

void MainWindow::openCase(const QString& input) {
  if (controller_.running()) {
    statusBar()->showMessage("a run is on: cancel it (Esc) before opening another case");
    return;
  }
  bool edited = false;
  try {
    edited = pipeline::toJson(panel_->parameters()) != pipeline::toJson(pipeline::CaseParameters{});
  } catch (const InputError&) {
    edited = true;  // an invalid combination is an edit too
  }
  keptParameters_->setVisible(edited && controller_.hasCase());
  controller_.open(input);
  timeLabel_->clear();  // the frame and its time are of the case opened
  time_->setValue(0);
  progressBar_->setValue(0);
  progressBar_->show();
  cancelButton_->show();
  cursorPlaced_ = false;
  state_.planes.clear();  // planes, selections, cuts and their history are of a case
  state_.selectedPlane = -1;
  pendingSelection_.reset();
  restoringCutaways_ = false;
  history_.clear();
  updateEditActions();
  cutaways_->clear();
  warningLabel_->clear();
  showCaseIdentity();
  statusBar()->showMessage("reading " + (anonymised_ ? QString("the case") : input));
  rememberRecent(input);
  showResults();
}

void MainWindow::studyRead(bool ok, const QString& message) {
  if (!controller_.running()) {
    progressBar_->hide();
    cancelButton_->hide();
    stageLabel_->clear();
  }
  if (!ok) {
    statusBar()->showMessage("the study could not be read");
    warningLabel_->setText("the study could not be read: " + message);
    warningLabel_->setToolTip(message);
    return;
  }
  statusBar()->showMessage("read " + (anonymised_ ? QString("the case") : controller_.input()) +
                           ": Run (F5) to process it");
  showResults();
}

void MainWindow::run() {
  if (!controller_.hasCase() || (controller_.running() && !controller_.importing())) return;
  try {
    pipeline::CaseParameters p = panel_->parameters();
    p.quantification.planes = state_.planes;  // measured on the results (Case::planeFlows)
    controller_.setParameters(p);
  } catch (const InputError& e) {
    statusBar()->showMessage(QString("parameters: ") + e.what());
    return;
  }
  progressBar_->setValue(0);
  progressBar_->show();
  cancelButton_->show();
  view3d_->setBusy(true);
  controller_.run();
}

void MainWindow::showResults() {
  const auto correction = controller_.correction();
  const auto segmentation = controller_.segmentation();
  const auto analysis = controller_.analysis();
  if (analysis != shownAnalysis_) {  // tracks and voxels of other results: the selection goes,
    shownAnalysis_ = analysis;       // and the edits' history, whose selections were of them
    review::forgetSelection(state_);
    history_.clear();
    updateEditActions();
    brushed_ = {};
    brushedSurface_ = {};
  }
  if (const auto study = controller_.study()) {
    const auto& s = *study;
    time_->setRange(0, static_cast<int>(s.frameCount()) - 1);
    if (pendingFrame_ >= 0 && pendingFrame_ <= time_->maximum()) {
      time_->setValue(pendingFrame_);
      pendingFrame_ = -1;
    }
    if (!cursorPlaced_) {
      state_.cursorLps = review::startingCursorLps(s.geometry);
      cursorPlaced_ = true;
    }
  }
  for (auto* v : slices_) {
    v->setCursorLps(state_.cursorLps);
    v->setImported(correction ? nullptr : controller_.study());
    v->setResults(correction, segmentation, analysis);
  }
  view3d_->setCursorLps(state_.cursorLps);
  view3d_->setResults(correction, segmentation, analysis);
  showCaseIdentity();
  curves_->setResults(correction, analysis);
  pod_->setResults(analysis);
  scatter_->setResults(correction, segmentation, analysis);
  crossSection_->setStudy(controller_.study());
  showPlanes();
  computeWallShear();
  setFrame(time_->value());
}

void MainWindow::pickVortex(const Eigen::Vector3d& originLps, const Eigen::Vector3d& directionLps) {
  const auto correction = controller_.correction();
  const auto analysis = controller_.analysis();
  const auto f = static_cast<std::size_t>(frame());
  const auto* primary = analysis ? analysis->vortices.primary() : nullptr;
  if (!correction || !primary || f >= primary->regions.size()) return;
  applyEdit(review::selectTrack(review::pickVortexTrack(
      correction->series->geometry, primary->regions[f], originLps, directionLps)));
  statusBar()->showMessage(state_.selectedTrack
                               ? QString("selected %1 vortex track %2")
                                     .arg(QString::fromStdString(primary->name()))
                                     .arg(state_.selectedTrack)
                               : QString("no vortex there: the selection is cleared"));
}

review::DegreeOfInterest MainWindow::selectionShown() const {
  const auto analysis = controller_.analysis();
  const auto f = static_cast<std::size_t>(frame());
  const auto* primary = analysis ? analysis->vortices.primary() : nullptr;
  if (state_.selectedTrack && primary && f < primary->regions.size())
    return review::trackVoxels(primary->regions[f], f, state_.selectedTrack);
  return brushed_;
}

void MainWindow::showSelection() {
  const auto f = static_cast<std::size_t>(frame());
  const review::DegreeOfInterest shown = selectionShown();
  for (auto* v : slices_) v->setHighlight(shown);
  view3d_->setSelectedTrack(state_.selectedTrack);
  view3d_->setHighlight(!brushed_.empty() && brushed_.frame == f ? brushedSurface_
                                                                 : TriangleMesh{});
}

void MainWindow::setAnonymised(bool anonymised) {
  anonymised_ = anonymised;
  anonymiseAction_->setChecked(anonymised);
  QSettings().setValue("anonymise", anonymised);
  showCaseIdentity();
}

QString MainWindow::patientBanner() const { return banner_->text(); }

void MainWindow::showCaseIdentity() {
  if (!controller_.hasCase()) {
    setWindowTitle("FlowLens");
    banner_->setText("no case open");
    return;
  }
  setWindowTitle(anonymised_ ? "FlowLens - anonymised case" : "FlowLens - " + controller_.input());
  const auto study = controller_.study();
  banner_->setText(study ? QString::fromStdString(review::patientBanner(*study, anonymised_))
                   : anonymised_ ? "anonymised"
                                 : "being read");
  // The toolbar keeps the width the banner had when it was laid out ("being read"): ask for
  // the whole text again.
  banner_->setMinimumWidth(banner_->sizeHint().width());
}

bool MainWindow::writeScreenshot(QWidget* what, const QString& file) {
  // QWidget::grab leaves the 3D view's framebuffer out: it is drawn in, in its full style (the
  // transparent image once the background renderer has it, not the stand-in).
  QImage image = what == view3d_ ? view3d_->grabCurrentFrame() : what->grab().toImage();
  if (what != view3d_ && what->isAncestorOf(view3d_) && view3d_->isVisible()) {
    QPainter painter(&image);
    const QPoint at = view3d_->mapTo(what, QPoint(0, 0));
    painter.drawImage(QRect(at, view3d_->size()), view3d_->grabCurrentFrame());
  }
  QSaveFile out(file);
  if (image.isNull() || !out.open(QIODevice::WriteOnly) || !image.save(&out, "PNG") ||
      !out.commit()) {
    statusBar()->showMessage("the screenshot could not be written to " + file + ": " +
                             out.errorString());
    return false;
  }
  statusBar()->showMessage("screenshot saved to " + file);
  return true;
}

void MainWindow::exportCaseFiles() {
  if (controller_.running()) return;
  const QString dir = QFileDialog::getSaveFileName(
      this, "Export the case files into a new folder (as flowlens-cli process --out)");
  if (dir.isEmpty()) return;
  statusBar()->showMessage("exporting the case files to " + dir + " ...");
  controller_.exportCase(dir, state_.planes);
}

void MainWindow::chooseReportFile() {
  const QString file = QFileDialog::getSaveFileName(this, "Export the case report", QString(),
                                                    "HTML pages (*.html)");
  if (!file.isEmpty()) exportReport(file.endsWith(".html") ? file : file + ".html");
}

void MainWindow::exportReport(const QString& htmlFile) {
  if (controller_.running() || pendingReport_) return;  // one report at a time
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  view3d_->grabCurrentFrame().save(&buffer, "PNG");
  pendingReport_ = PendingReport{htmlFile, png, std::make_unique<QTemporaryDir>(), {}};
  statusBar()->showMessage("making the report " + htmlFile + " ...");
  controller_.exportCase(pendingReport_->scratch->path() + "/case", state_.planes);
}

void MainWindow::writeReport(bool exported, const QString& message) {
  if (!exported) return finishReport(message);
  pendingReport_->caseDirectory = message;
  // The report's own pictures, as flowlens-cli report makes them, off the GUI thread.
  statusBar()->showMessage("making the report: rendering its pictures ...");
  const std::string caseDirectory = message.toStdString();
  reportRenderer_.setFuture(QtConcurrent::run([caseDirectory]() -> RenderedReport {
    try {
      return {report::caseReportRenders(caseDirectory, render::ContextKind::EglSurfaceless), {}};
    } catch (const std::exception& e) {
      return {{}, QString::fromStdString(e.what())};
    }
  }));
}

void MainWindow::reportRendered() {
  const RenderedReport rendered = reportRenderer_.result();
  if (!rendered.error.isEmpty()) return finishReport(rendered.error);
  std::vector<report::ReportImage> images{{"3D view",
                                           "As shown in the workstation when the report was made.",
                                           pendingReport_->png.toStdString()}};
  images.insert(images.end(), rendered.images.begin(), rendered.images.end());
  QString error;
  try {
    report::ReportOptions options;
    options.anonymise = anonymised_;
    writeTextFileAtomically(
        pendingReport_->file.toStdString(),
        report::caseReportHtml(pendingReport_->caseDirectory.toStdString(), images, options));
  } catch (const std::exception& e) {
    error = e.what();
  }
  finishReport(error);
}

void MainWindow::finishReport(const QString& error) {
  const QString file = pendingReport_->file;
  pendingReport_.reset();
  statusBar()->showMessage(error.isEmpty() ? "report saved to " + file
                                           : "the report was not made: " + error);
  emit reportExported(error.isEmpty(), error.isEmpty() ? file : error);
}

void MainWindow::chooseCohortFolder() {
  const QString folder = QFileDialog::getExistingDirectory(
      this, "Open a cohort folder (written by flowlens-cli cohort)");
  if (!folder.isEmpty()) openCohort(folder);
}

CohortView* MainWindow::openCohort(const QString& folder) {
  try {
    auto* view = new CohortView(folder.toStdString(), this);
    view->setWindowFlag(Qt::Window);
    view->setAttribute(Qt::WA_DeleteOnClose);
    connect(view, &CohortView::openCaseRequested, this, &MainWindow::openCase);
    view->resize(900, 700);
    view->show();
    return view;
  } catch (const std::exception& e) {
    statusBar()->showMessage("not a cohort folder: " + QString(e.what()));
    return nullptr;
  }
}

void MainWindow::saveScreenshot(QWidget* what) {
  const QString file =
      QFileDialog::getSaveFileName(this, "Save a screenshot", QString(), "PNG images (*.png)");
  if (!file.isEmpty()) writeScreenshot(what, file.endsWith(".png") ? file : file + ".png");
}

void MainWindow::addWindowPresets(QMenu* menu, const std::vector<SliceView*>& views) {
  const auto study = controller_.study();
  const auto segmentation = controller_.segmentation();
  const auto analysis = controller_.analysis();
  const auto sources = review::sliceSources(study.get(), segmentation.get(), analysis.get());
  const auto quantity = static_cast<SliceQuantity>(quantity_->currentData().toInt());
  for (const auto& p : review::windowPresets(quantity, sources))
    menu->addAction(QString("%1 (%2 to %3)")
                        .arg(QString::fromStdString(p.name))
                        .arg(p.low, 0, 'g', 3)
                        .arg(p.high, 0, 'g', 3),
                    this, [views, p] {
                      for (auto* v : views) v->setWindow(p.low, p.high);
                    });
  menu->addSeparator();
  menu->addAction(linkWindows_);
}

void MainWindow::recordEdit(review::ReviewSession before, const review::Edit& edit) {
  history_.apply(before, edit);
  updateEditActions();
}

void MainWindow::applyEdit(const review::Edit& edit) {
  review::ReviewSession s = session();
  history_.apply(s, edit);
  showEdited(s);
}

void MainWindow::undo() {
  review::ReviewSession s = session();
  history_.undo(s);
  showEdited(s);
}

void MainWindow::redo() {
  review::ReviewSession s = session();
  history_.redo(s);
  showEdited(s);
}

void MainWindow::showEdited(const review::ReviewSession& s) {
  const QScopedValueRollback<bool> showing(showingEdit_, true);
  if (s.cursorLps != state_.cursorLps) setCursorLps(s.cursorLps);
  if (pipeline::toJson(s.parameters) != pipeline::toJson(shownParameters_))
    showParameters(s.parameters);
  state_.planes = s.planes;
  state_.selectedPlane = s.selectedPlane;
  showPlanes();
  if (review::toJson(s.cutaways) != review::toJson(cutaways_->sessionCutaways()))
    cutaways_->restore(s.cutaways);
  if (s.brush) {
    pendingSelection_ = s;  // the scatterplot brushes the box again (restoreSelection)
    restoreSelection();
  } else {
    state_.brush.reset();
    brushed_ = {};
    brushedSurface_ = {};
    state_.selectedTrack = s.selectedTrack;
    showSelection();
  }
  updateEditActions();
}

void MainWindow::showParameters(const pipeline::CaseParameters& parameters) {
  const QScopedValueRollback<bool> showing(showingEdit_, true);
  panel_->setParameters(parameters);
  shownParameters_ = parameters;
}

void MainWindow::updateEditActions() {
  if (!undoAction_) return;  // before the menus are built
  undoAction_->setEnabled(history_.canUndo());
  redoAction_->setEnabled(history_.canRedo());
  undoAction_->setText("&Undo " + QString::fromStdString(history_.undoName()));
  redoAction_->setText("&Redo " + QString::fromStdString(history_.redoName()));
}

void MainWindow::setFrame(int frame) {
  const auto study = controller_.study();
  for (auto* v : slices_) v->setFrame(frame);
  view3d_->setFrame(frame);
  showSelection();  // the picked vortex in this frame; brushed voxels in theirs
  if (particlesAction_ && particlesAction_->isChecked()) showPathlines();
  curves_->setFrame(frame);
  planeFlow_->setFrame(frame);
  crossSection_->setFrame(frame);
  scatter_->setFrame(frame);
  showReadout();
  if (study && frame < static_cast<int>(study->frameCount()))
    timeLabel_->setText(
        QString("frame %1, %2 ms").arg(frame).arg(study->triggerTimesMs[frame], 0, 'f', 0));
}

void MainWindow::setCursorLps(const Eigen::Vector3d& lps) {
  state_.cursorLps = lps;
  for (auto* v : slices_) v->setCursorLps(lps);
  view3d_->setCursorLps(lps);
  showReadout();
}

QString MainWindow::readoutText() const { return readout_->text(); }

void MainWindow::showReadout() {
  const auto& lps = state_.cursorLps;
  QString text = QString("cursor L %1, P %2, S %3 mm")
                     .arg(lps.x(), 0, 'f', 1)
                     .arg(lps.y(), 0, 'f', 1)
                     .arg(lps.z(), 0, 'f', 1);
  const auto study = controller_.study();
  if (study) {
    const auto segmentation = controller_.segmentation();
    const auto analysis = controller_.analysis();
    const review::SliceSources sources =
        review::sliceSources(study.get(), segmentation.get(), analysis.get());
    text += " · " + QString::fromStdString(review::readoutText(review::valuesAtCursor(
                        sources, lps, static_cast<std::size_t>(std::max(frame(), 0)))));
  }
  readout_->setText(text);
  readout_->setToolTip(text);
}

review::ReviewSession MainWindow::session() const {
  review::ReviewSession s = state_;  // the cursor, the plane, the selection
  s.input = controller_.input().toStdString();
  try {
    s.parameters = panel_->parameters();
  } catch (const InputError&) {
    s.parameters = controller_.parameters();  // the panel holds an invalid combination
  }
  s.frame = time_->value();
  s.sliceQuantity = quantity_->currentText().toStdString();
  s.sliceOverlay = overlay_->currentIndex() > 0 ? overlay_->currentText().toStdString() : "";
  for (std::size_t i = 0; i < 3; ++i) {
    const auto [low, high] = slices_[i]->window();
    s.sliceWindows[i] = std::array<double, 2>{low, high};
  }
  s.linkedSliceWindows = linkWindows_->isChecked();
  if (brushed_.empty()) s.brush.reset();  // a box that caught no voxel selects nothing
  s.cutaways = cutaways_->sessionCutaways();
  review::keepCamera(s, view3d_->camera());
  s.windowLayout = saveState().toBase64().toStdString();
  return s;
}

void MainWindow::restoreSession(const review::ReviewSession& s) {
  const QString input = QString::fromStdString(s.input);
  const bool sameCase = controller_.hasCase() && controller_.input() == input;
  if (!sameCase && !input.isEmpty()) openCase(input);
  history_.clear();  // a restored session starts a history of its own
  updateEditActions();
  showParameters(s.parameters);
  keptParameters_->hide();  // the session brings its own
  linkWindows_->setChecked(s.linkedSliceWindows);
  const int q = quantity_->findText(QString::fromStdString(s.sliceQuantity));
  if (q >= 0) quantity_->setCurrentIndex(q);
  const int o = overlay_->findText(QString::fromStdString(s.sliceOverlay));
  overlay_->setCurrentIndex(std::max(o, 0));
  state_.planes = s.planes;
  state_.selectedPlane = s.selectedPlane;
  showPlanes();
  if (review::toJson(s.cutaways) != review::toJson(cutaways_->sessionCutaways()))
    cutaways_->restore(s.cutaways);
  pendingSelection_ = s;  // brushed or picked again once the results are in
  restoringCutaways_ = true;
  view3d_->setCamera(review::sessionCamera(s));
  restoreState(QByteArray::fromBase64(QByteArray::fromStdString(s.windowLayout)));
  cursorPlaced_ = true;
  setCursorLps(s.cursorLps);
  if (time_->maximum() >= s.frame && controller_.correction()) {
    time_->setValue(s.frame);
  } else {
    pendingFrame_ = s.frame;
  }
  if (controller_.hasCase() && (!sameCase || !controller_.analysis()))
    run();
  else
    restoreSelection();
}

void MainWindow::restoreSelection() {
  if (!pendingSelection_ || !controller_.analysis()) return;
  // A selection put back (from a session or the history) is not a new edit.
  const QScopedValueRollback<bool> showing(showingEdit_, true);
  const review::ReviewSession s = *pendingSelection_;
  pendingSelection_.reset();
  for (std::size_t i = 0; i < 3; ++i)  // the windows are of the results, which are in now
    if (const auto& w = s.sliceWindows[i]) slices_[i]->setWindow((*w)[0], (*w)[1]);
  if (restoringCutaways_) {  // a session's (the history's edits hold none)
    cutaways_->restore(s.cutaways);
    restoringCutaways_ = false;
  }
  if (s.brush) {
    // The scatterplot brushes the frame it shows.
    const int frame = time_->value();
    time_->setValue(static_cast<int>(s.brush->frame));
    scatter_->setAxes(s.brush->x, s.brush->y);
    scatter_->brush(s.brush->xLow, s.brush->xHigh, s.brush->yLow, s.brush->yHigh);
    time_->setValue(frame);
  } else if (s.selectedTrack) {
    state_.selectedTrack = s.selectedTrack;
    showSelection();
  }
}

void MainWindow::saveSessionAs() {
  const QString file = QFileDialog::getSaveFileName(this, "Save the session", QString(),
                                                    "FlowLens sessions (*.flowlens.json)");
  if (!file.isEmpty()) writeSessionFile(file);
}

bool MainWindow::writeSessionFile(const QString& chosen) {
  const QString file =
      QString::fromStdString(review::sessionFileName(chosen.toStdString()).string());
  try {
    review::writeSession(session(), file.toStdString());
    statusBar()->showMessage("session saved to " + file);
    return true;
  } catch (const std::exception& e) {
    statusBar()->showMessage(QString("the session could not be saved: ") + e.what());
    return false;
  }
}

void MainWindow::openSession() {
  const QString file = QFileDialog::getOpenFileName(this, "Open a session", QString(),
                                                    "FlowLens sessions (*.flowlens.json)");
  if (file.isEmpty()) return;
  try {
    restoreSession(review::readSession(file.toStdString()));
  } catch (const InputError& e) {
    statusBar()->showMessage(QString("the session could not be opened: ") + e.what());
  }
}

void MainWindow::chooseStudyFolder() {
  const QString dir =
      QFileDialog::getExistingDirectory(this, "Open a DICOM folder or an exported study");
  if (dir.isEmpty()) return;
  // An exported study opens at once; a DICOM folder shows what it holds first.
  if (QFileInfo::exists(dir + "/study.pvd")) {
    openCase(dir);
    return;
  }
  auto* browser = new StudyBrowser(this);
  browser->setAttribute(Qt::WA_DeleteOnClose);
  connect(browser, &QDialog::accepted, this, [this, browser] { openCase(browser->folder()); });
  browser->scan(dir);
  browser->open();
}
void MainWindow::openBuiltInPhantom() {
  if (phantomWriter_.isRunning()) return;
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + "/phantom";
  statusBar()->showMessage("writing the built-in phantom to " + dir + " ...");
  openPhantomAction_->setEnabled(false);
  phantomWriter_.setFuture(QtConcurrent::run([dir]() -> QString {
    try {
      pipeline::writePhantomCase(pipeline::PhantomRecipe{}, dir.toStdString());
      return {};
    } catch (const std::exception& e) {
      return QString::fromStdString(e.what());
    }
  }));
}

void MainWindow::phantomWritten() {
  openPhantomAction_->setEnabled(true);
  const QString error = phantomWriter_.result();
  if (!error.isEmpty()) {
    statusBar()->showMessage("the phantom could not be written: " + error);
    return;
  }
  openCase(QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + "/phantom/dicom");
}

void MainWindow::rememberRecent(const QString& input) {
  QSettings settings;
  QStringList recent = settings.value("recent").toStringList();
  recent.removeAll(input);
  recent.prepend(input);
  while (recent.size() > kRecentCases) recent.removeLast();
  settings.setValue("recent", recent);
  refreshRecentMenu();
}

void MainWindow::refreshRecentMenu() {
  recentMenu_->clear();
  for (const QString& input : QSettings().value("recent").toStringList())
    recentMenu_->addAction(input, this, [this, input] { openCase(input); });
  recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (controller_.running()) {  // quitting would throw the run's work away: ask first
    QMessageBox question(QMessageBox::Question, "Quit FlowLens",
                         "A run is on. Quit, and lose what it has not finished?",
                         QMessageBox::NoButton, this);
    question.setObjectName("quitDuringRun");
    QPushButton* quit = question.addButton("Quit", QMessageBox::DestructiveRole);
    question.addButton("Keep running", QMessageBox::RejectRole);
    question.exec();
    if (question.clickedButton() != quit) return event->ignore();
    controller_.cancel();
  }
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  QMainWindow::closeEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile()) openCase(urls.front().toLocalFile());
}

}  // namespace flowlens::workstation
