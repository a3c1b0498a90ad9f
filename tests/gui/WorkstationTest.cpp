// The workstation under Xvfb: open a phantom study, run it off the GUI thread, step time, click
// a slice and follow the cursor in the others, cancel a run, and look at what each view draws.
// The CLI's numbers for the same study and defaults are the reference for the GUI's.

#include <QApplication>
#include <QBarSet>
#include <QBoxPlotSeries>
#include <QChart>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDirIterator>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineSeries>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QSet>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QWheelEvent>
#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "CohortView.h"
#include "CrossSectionView.h"
#include "CurvesView.h"
#include "CutawayPanel.h"
#include "MainWindow.h"
#include "ParameterPanel.h"
#include "PlaneFlowView.h"
#include "PodSpectrumView.h"
#include "ScatterPlot.h"
#include "SliceView.h"
#include "StudyBrowser.h"
#include "View3D.h"
#include "flowlens/phantom/Phantoms.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/pipeline/ParameterSchema.h"
#include "flowlens/pipeline/PlaneFlow.h"
#include "flowlens/review/ReviewSession.h"

using namespace flowlens;
using namespace flowlens::workstation;

namespace {

int runCli(const QString& arguments) {
  return std::system(
      (QString(FLOWLENS_CLI) + " " + arguments + " > /dev/null 2>&1").toUtf8().constData());
}

QString readText(const QString& file) {
  QFile f(file);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

bool waitForRun(CaseController& c, int timeoutMs = 240000) {
  QSignalSpy finished(&c, &CaseController::finished);
  return finished.wait(timeoutMs) && finished.front().at(0).toBool();
}

// Pixels of `image` that differ from `background` by more than a little.
int pixelsUnlike(const QImage& image, QColor background) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - background.red()) + std::abs(c.green() - background.green()) +
              std::abs(c.blue() - background.blue()) >
          30)
        ++n;
    }
  return n;
}

// Pixels of `image` in the selection's magenta (render::kSelectionColour, shaded).
int selectionPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (c.red() > 60 && c.green() < 0.35 * c.red() && c.blue() > 0.45 * c.red()) ++n;
    }
  return n;
}

}  // namespace

class WorkstationTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  QString study_;
  std::unique_ptr<MainWindow> window_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    study_ = dir_.path() + "/phantom";
    QCOMPARE(runCli("phantom --out " + study_ +
                    " --size 56x64x18 --spacing 2.5x2.5x2.5 --frames 8 --snr 20 --quiet"),
             0);
    window_ = std::make_unique<MainWindow>();
    window_->resize(1366, 768);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    // Under QT_SCALE_FACTOR=2 (Workstation.GuiAtDevicePixelRatio2) every check runs at a 4K
    // screen's pixel density.
    QCOMPARE(window_->devicePixelRatio(), qEnvironmentVariable("QT_SCALE_FACTOR", "1").toDouble());
    window_->openCase(study_ + "/dicom");
    window_->run();
    QVERIFY(waitForRun(window_->controller()));
  }

  void theRunFillsEveryView() {
    auto& c = window_->controller();
    QVERIFY(c.correction() && c.segmentation() && c.analysis());
    QCOMPARE(window_->timeSlider()->maximum(), 7);
    QVERIFY(window_->progressBar()->isHidden());
    // The phantom's encoding is right: no warning in the status bar.
    QVERIFY(window_->findChild<QLabel*>("warnings")->text().isEmpty());
    for (auto o :
         {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal}) {
      SliceView* v = window_->sliceView(o);
      const QImage shot = v->grab().toImage();
      if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS"))
        shot.save(qEnvironmentVariable("FLOWLENS_GUI_SHOTS") + "/" + v->objectName() + ".png");
      QVERIFY2(pixelsUnlike(shot, Qt::black) > shot.width() * shot.height() / 20,
               qPrintable(QString::fromStdString(sliceOrientationName(o))));
      QVERIFY2(v->contourPixels() > 0, "the vessel contour crosses the slice through the centre");
      // The contour is drawn: some pixels carry its yellow.
      int yellow = 0;
      for (int y = 0; y < shot.height(); ++y)
        for (int x = 0; x < shot.width(); ++x) {
          const QColor p = shot.pixelColor(x, y);
          if (p.red() > 200 && p.green() > 150 && p.blue() < 80) ++yellow;
        }
      QVERIFY(yellow > 10);
    }
    View3D* view = window_->view3d();
    QVERIFY(view->meshCount() >= 1);
    // At rest: smart transparency; its image is not the opaque one.
    const QImage smart = view->grabCurrentFrame();
    QCOMPARE(view->drawnStyle(), render::DisplayStyle::Smart);
    view->setStyle(render::DisplayStyle::Phong);
    const QImage frame = view->grabFramebuffer();
    QCOMPARE(view->drawnStyle(), render::DisplayStyle::Phong);
    QCOMPARE(frame.size(), view->size() * view->devicePixelRatio());  // every device pixel
    QCOMPARE(smart.size(), frame.size());
    QVERIFY(pixelsUnlike(smart, QColor(20, 23, 28)) > smart.width() * smart.height() / 50);
    int differing = 0;
    for (int y = 0; y < frame.height(); ++y)
      for (int x = 0; x < frame.width(); ++x)
        if (frame.pixelColor(x, y) != smart.pixelColor(x, y)) ++differing;
    QVERIFY(differing > frame.width() * frame.height() / 100);
    view->setStyle(render::DisplayStyle::Smart);
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS")) {
      frame.save(qEnvironmentVariable("FLOWLENS_GUI_SHOTS") + "/3d.png");
      smart.save(qEnvironmentVariable("FLOWLENS_GUI_SHOTS") + "/3d_smart.png");
    }
    // The vessel covers part of the view, drawn over the dark background.
    QVERIFY(pixelsUnlike(frame, QColor(20, 23, 28)) > frame.width() * frame.height() / 50);
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS"))
      window_->writeScreenshot(window_.get(),
                               qEnvironmentVariable("FLOWLENS_GUI_SHOTS") + "/window.png");
  }

  void everyStyleOfTheRendererCanBeComparedInThe3DView() {
    // Chosen in the toolbar, each style draws the case, and no two draw it alike.
    View3D* view = window_->view3d();
    auto* styles = window_->findChild<QComboBox*>("style3d");
    QCOMPARE(styles->count(), static_cast<int>(render::displayStyles().size()));
    // The menu says what a reader calls each style; the technical name is in its tooltip.
    QSet<QString> labels;
    for (int i = 0; i < styles->count(); ++i) {
      const auto s = static_cast<render::DisplayStyle>(styles->itemData(i).toInt());
      labels.insert(styles->itemText(i));
      QVERIFY(styles->itemText(i) != QString::fromStdString(render::displayStyleName(s)));
      QVERIFY(styles->itemData(i, Qt::ToolTipRole)
                  .toString()
                  .endsWith("--style " + QString::fromStdString(render::displayStyleName(s))));
    }
    QCOMPARE(labels.size(), styles->count());
    QVERIFY(styles->findText("smart transparency") >= 0 && styles->findText("flow texture") >= 0);
    std::vector<QImage> images;
    for (int i = 0; i < styles->count(); ++i) {
      styles->setCurrentIndex(i);
      const auto style = static_cast<render::DisplayStyle>(styles->itemData(i).toInt());
      QCOMPARE(view->style(), style);
      images.push_back(view->grabCurrentFrame());
      QCOMPARE(view->drawnStyle(), style);
      QVERIFY2(pixelsUnlike(images.back(), QColor(20, 23, 28)) >
                   images.back().width() * images.back().height() / 50,
               qPrintable(styles->itemText(i)));
    }
    for (std::size_t a = 0; a < images.size(); ++a)
      for (std::size_t b = a + 1; b < images.size(); ++b)
        QVERIFY2(images[a] != images[b],
                 qPrintable(styles->itemText(int(a)) + " and " + styles->itemText(int(b))));
    styles->setCurrentIndex(styles->findData(static_cast<int>(render::DisplayStyle::Smart)));
  }

  void theTransparentImageIsMadeOffTheGuiThread() {
    // The paint after a camera move cannot have the new image (it is made on the background
    // renderer's thread and queued back), so it draws the opaque stand-in; the image follows
    // without anything else happening.
    View3D* view = window_->view3d();
    QCOMPARE(view->style(), render::DisplayStyle::Smart);
    const render::Camera original = view->camera();
    const QImage before = view->grabCurrentFrame();
    QCOMPARE(view->drawnStyle(), render::DisplayStyle::Smart);
    render::Camera turned = original;
    turned.orbit(40.0f, 0.0f);
    QSignalSpy arrived(view, &View3D::stillFrameArrived);
    view->setCamera(turned);
    view->grabFramebuffer();
    QCOMPARE(view->drawnStyle(), render::DisplayStyle::Phong);
    QVERIFY(view->stillFramePending());
    QVERIFY(arrived.wait(60000));
    const QImage turnedImage = view->grabFramebuffer();
    QCOMPARE(view->drawnStyle(), render::DisplayStyle::Smart);
    QVERIFY(!view->stillFramePending());
    QVERIFY(turnedImage != before);
    // When only the scene changes (time), the last image stays up until the new one is in: no
    // flash of the stand-in while stepping through the cycle.
    const int frame = window_->frame();
    window_->timeSlider()->setValue(frame == 0 ? 1 : frame - 1);
    const QImage stepping = view->grabFramebuffer();
    QCOMPARE(view->drawnStyle(), render::DisplayStyle::Smart);
    QVERIFY(view->stillFramePending());
    const int label = static_cast<int>(30 * view->devicePixelRatio());
    const QRect belowTheFrameLabel(0, label, stepping.width(), stepping.height() - label);
    QCOMPARE(stepping.copy(belowTheFrameLabel), turnedImage.copy(belowTheFrameLabel));
    window_->timeSlider()->setValue(frame);
    // A style that needs no image ends the wait for one at once (screenshots do not hang).
    view->setCamera(turned);
    view->grabFramebuffer();
    QVERIFY(view->stillFramePending());
    view->setStyle(render::DisplayStyle::Phong);
    QVERIFY(!view->stillFramePending());
    view->setStyle(render::DisplayStyle::Smart);
    view->setCamera(original);
    view->grabCurrentFrame();
    QVERIFY(!view->stillFramePending());
    // Floated out of the window and docked again, the 3D view gets a new OpenGL context from Qt
    // and its renderers are made again on it: it still draws, in its style.
    auto* dock = qobject_cast<QDockWidget*>(view->parentWidget());
    QVERIFY(dock);
    dock->setFloating(true);
    QVERIFY(QTest::qWaitForWindowExposed(dock));
    QImage floating = view->grabCurrentFrame();
    QCOMPARE(view->drawnStyle(), render::DisplayStyle::Smart);
    QVERIFY(pixelsUnlike(floating, QColor(20, 23, 28)) > floating.width() * floating.height() / 50);
    dock->setFloating(false);
    QTest::qWait(50);
    const QImage docked = view->grabCurrentFrame();
    QCOMPARE(view->drawnStyle(), render::DisplayStyle::Smart);
    QVERIFY(pixelsUnlike(docked, QColor(20, 23, 28)) > docked.width() * docked.height() / 50);
    // The opaque shading is the widget's own renderer, made again on the new context.
    view->setStyle(render::DisplayStyle::Phong);
    const QImage phong = view->grabFramebuffer();
    QVERIFY(pixelsUnlike(phong, QColor(20, 23, 28)) > phong.width() * phong.height() / 50);
    view->setStyle(render::DisplayStyle::Smart);
  }

  void theFlowTextureRefinesWhileStillAndAnimatesWhilePlaying() {
    View3D* view = window_->view3d();
    auto* styles = window_->findChild<QComboBox*>("style3d");
    styles->setCurrentIndex(styles->findData(static_cast<int>(render::DisplayStyle::Lic)));
    const QImage first = view->grabCurrentFrame();
    QCOMPARE(view->drawnStyle(), render::DisplayStyle::Lic);
    const int afterFirst = view->licIterations();
    // Each paint carries the texture on until the still's number of steps.
    QTRY_COMPARE_WITH_TIMEOUT(view->licIterations() >= View3D::licStillIterations(), true, 60000);
    QVERIFY(afterFirst < View3D::licStillIterations());
    QVERIFY(view->grabFramebuffer() != first);
    // Playing: the texture is still drawn (not the opaque stand-in), frame after frame.
    view->setPlaying(true);
    view->grabFramebuffer();
    QCOMPARE(view->drawnStyle(), render::DisplayStyle::Lic);
    view->setPlaying(false);
    styles->setCurrentIndex(styles->findData(static_cast<int>(render::DisplayStyle::Smart)));
  }

  void theFlowTextureIsColouredBySpeedPeakTimeOrDistanceFromTheCursor() {
    View3D* view = window_->view3d();
    auto* styles = window_->findChild<QComboBox*>("style3d");
    auto* colouring = window_->findChild<QComboBox*>("flowColouring");
    QVERIFY(!colouring->isEnabled());  // only the flow texture has a colour scale
    QVERIFY(view->colourLegend().isEmpty());
    styles->setCurrentIndex(styles->findData(static_cast<int>(render::DisplayStyle::Lic)));
    QVERIFY(colouring->isEnabled());
    QVERIFY(view->colourLegend().startsWith("speed from 0 (blue) to "));
    QVERIFY(view->colourLegend().endsWith(" (red) cm/s"));
    const QImage speed = view->grabCurrentFrame();
    // The phantom's 8 frames over its 1000 ms RR interval, from trigger time 0.
    colouring->setCurrentIndex(
        colouring->findData(static_cast<int>(analysis::SurfaceColouring::PeakSpeedTime)));
    QCOMPARE(view->flowColouring(), analysis::SurfaceColouring::PeakSpeedTime);
    QCOMPARE(view->colourLegend(), QString("peak-time from 0 (blue) to 1000 (red) ms"));
    const QImage peak = view->grabCurrentFrame();
    QCOMPARE(view->drawnStyle(), render::DisplayStyle::Lic);
    QVERIFY(peak != speed);
    colouring->setCurrentIndex(
        colouring->findData(static_cast<int>(analysis::SurfaceColouring::Distance)));
    QVERIFY(view->colourLegend().startsWith("distance from 0 (blue) to "));
    QVERIFY(view->colourLegend().endsWith(" (red) mm"));
    // The distance is the cursor's: moved 20 mm, the colours move with it, over much more of
    // the picture than the cursor's ball that moves in every colouring.
    const auto pixelsChangedByMovingTheCursor = [&] {
      const Eigen::Vector3d cursor = *view->cursorLps();
      const QImage before = view->grabCurrentFrame();
      view->setCursorLps(cursor + Eigen::Vector3d(0.0, 0.0, 20.0));
      const QImage after = view->grabCurrentFrame();
      view->setCursorLps(cursor);
      // Where the colour map's hue moved (red against blue), not the texture's brightness,
      // which the refinement changes.
      const auto redness = [](const QColor& c) {
        return c.red() + c.blue() > 40 ? double(c.red()) / (c.red() + c.blue()) : -1.0;
      };
      int changed = 0;
      for (int y = 0; y < before.height(); ++y)
        for (int x = 0; x < before.width(); ++x) {
          const double r0 = redness(before.pixelColor(x, y)), r1 = redness(after.pixelColor(x, y));
          if (r0 >= 0.0 && r1 >= 0.0 && std::abs(r0 - r1) > 0.2) ++changed;
        }
      return changed;
    };
    const int byDistance = pixelsChangedByMovingTheCursor();
    colouring->setCurrentIndex(
        colouring->findData(static_cast<int>(analysis::SurfaceColouring::Speed)));
    const int bySpeed = pixelsChangedByMovingTheCursor();
    QVERIFY2(
        byDistance > 3 * bySpeed + 100,
        qPrintable(
            QString("%1 pixels changed by distance, %2 by speed").arg(byDistance).arg(bySpeed)));
    colouring->setCurrentIndex(
        colouring->findData(static_cast<int>(analysis::SurfaceColouring::Speed)));
    styles->setCurrentIndex(styles->findData(static_cast<int>(render::DisplayStyle::Smart)));
    QVERIFY(!colouring->isEnabled());
  }

  // The wall shear stress, computed off the GUI thread on the results, colours the vessel wall
  // in the flow texture; until it is there (or without it) the wall is grey.
  void theWallShearColoursTheVesselWall() {
    View3D* view = window_->view3d();
    auto* styles = window_->findChild<QComboBox*>("style3d");
    auto* colouring = window_->findChild<QComboBox*>("flowColouring");
    styles->setCurrentIndex(styles->findData(static_cast<int>(render::DisplayStyle::Lic)));
    QTRY_VERIFY_WITH_TIMEOUT(view->hasWallShear(), 60000);
    colouring->setCurrentIndex(
        colouring->findData(static_cast<int>(analysis::SurfaceColouring::WallShearStress)));
    QVERIFY(view->colourLegend().startsWith("wss from 0 (blue) to "));
    QVERIFY(view->colourLegend().endsWith(" (red) Pa"));
    const auto colouredPixels = [](const QImage& image) {
      int coloured = 0;
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
          const QColor c = image.pixelColor(x, y);
          coloured += std::abs(c.red() - c.blue()) > 40;
        }
      return coloured;
    };
    const QImage wss = view->grabCurrentFrame();
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS"))
      wss.save(qEnvironmentVariable("FLOWLENS_GUI_SHOTS") + "/3d_wss.png");
    colouring->setCurrentIndex(
        colouring->findData(static_cast<int>(analysis::SurfaceColouring::OscillatoryShearIndex)));
    QCOMPARE(view->colourLegend(), QString("osi from 0 (blue) to 0.5 (red)"));
    colouring->setCurrentIndex(
        colouring->findData(static_cast<int>(analysis::SurfaceColouring::WallShearStress)));
    const auto shear = view->wallShear();
    view->setWallShear(nullptr);
    const QImage grey = view->grabCurrentFrame();
    view->setWallShear(shear);
    QVERIFY2(colouredPixels(wss) > 5 * colouredPixels(grey) + 200,
             qPrintable(QString("%1 coloured pixels with the wall shear, %2 without")
                            .arg(colouredPixels(wss))
                            .arg(colouredPixels(grey))));
    colouring->setCurrentIndex(
        colouring->findData(static_cast<int>(analysis::SurfaceColouring::Speed)));
    styles->setCurrentIndex(styles->findData(static_cast<int>(render::DisplayStyle::Smart)));
  }

  void theCurvesAreTheResultsAndHoverMovesTime() {
    const auto analysis = window_->controller().analysis();
    const auto& times = window_->controller().correction()->series->triggerTimesMs;
    QLineSeries* energy = window_->curves()->energy();
    QCOMPARE(energy->count(), static_cast<int>(analysis->flow.size()));
    for (int f = 0; f < energy->count(); ++f) {
      QCOMPARE(energy->at(f).x(), times[static_cast<std::size_t>(f)]);
      QCOMPARE(energy->at(f).y(), analysis->flow[static_cast<std::size_t>(f)].kineticEnergyMilliJ);
    }
    QLineSeries* volume = window_->curves()->vortexVolume();
    for (int f = 0; f < volume->count(); ++f)
      QCOMPARE(
          volume->at(f).y(),
          analysis->vortices.criteria.front().regions[static_cast<std::size_t>(f)].vortexVolumeMl);
    // Hovering the curve near frame 3's trigger time moves the time there.
    emit energy->hovered(QPointF(times[3] + 1.0, energy->at(3).y()), true);
    QCOMPARE(window_->frame(), 3);
  }

  void brushingTheScatterplotFillsTheDegreeOfInterest() {
    window_->timeSlider()->setValue(2);  // systole
    ScatterPlot* plot = window_->scatterPlot();
    plot->setAxes(review::VoxelAttribute::Lambda2, review::VoxelAttribute::Speed);
    // The truth, counted here from the results themselves: vessel voxels of frame 2 with
    // lambda2 below -100 1/s^2 and |v| between 20 and 80 cm/s.
    const auto& c = window_->controller();
    const auto& series = *c.correction()->series;
    const auto lambda2 = c.analysis()->vortices.criteria.front().field.dense(2);
    const auto& mask = c.segmentation()->segmentation.mask;
    std::size_t expected = 0, first = 0;
    for (std::size_t v = 0; v < mask.size(); ++v) {
      if (!mask[v]) continue;
      const auto& u = series.velocityCmS[2];
      const double speed = std::sqrt(u[0][v] * u[0][v] + u[1][v] * u[1][v] + u[2][v] * u[2][v]);
      if (lambda2[v] <= -100.0 && speed >= 20.0 && speed <= 80.0) {
        if (expected++ == 0) first = v;
      }
    }
    QVERIFY(expected > 0);
    plot->brush(-1e12, -100.0, 20.0, 80.0);
    const auto& doi = plot->degreeOfInterest();
    QCOMPARE(doi.voxels.size(), expected);
    QCOMPARE(doi.frame, std::size_t{2});
    QCOMPARE(static_cast<std::size_t>(doi.voxels.front()), first);
    // The slices light the brushed voxels up: the one through the first brushed voxel shows it.
    const VolumeGeometry& g = series.geometry;
    const auto ijk = g.ijkOf(first);
    window_->setCursorLps(g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])));
    QVERIFY(window_->sliceView(SliceOrientation::Axial)->highlightedPixels() > 0);
    // And the 3D view draws their surface, in their frame only.
    QCOMPARE(window_->view3d()->highlightedMeshes(), 1);
    window_->timeSlider()->setValue(3);
    QCOMPARE(window_->view3d()->highlightedMeshes(), 0);
    window_->timeSlider()->setValue(2);
    QCOMPARE(window_->view3d()->highlightedMeshes(), 1);
    // A drag over the whole plot brushes every vessel voxel.
    QTest::mousePress(plot, Qt::LeftButton, {}, QPoint(45, 35));
    QTest::mouseMove(plot, QPoint(plot->width() - 5, plot->height() - 25));
    QTest::mouseRelease(plot, Qt::LeftButton, {}, QPoint(plot->width() - 5, plot->height() - 25));
    QCOMPARE(plot->degreeOfInterest().voxels.size(), plot->pointCount());
  }

  void findPlacesACutawayThatUncoversTheBrushedVortex() {
    // Phong, zoomed onto the arch: the vessel wall hides most of the brushed vortex voxels
    // (lambda2 below -100 1/s^2) unless cut.
    View3D* view = window_->view3d();
    auto* styles = window_->findChild<QComboBox*>("style3d");
    styles->setCurrentIndex(styles->findData(static_cast<int>(render::DisplayStyle::Phong)));
    window_->timeSlider()->setValue(2);
    window_->scatterPlot()->setAxes(review::VoxelAttribute::Lambda2, review::VoxelAttribute::Speed);
    window_->scatterPlot()->brush(-1e12, -100.0, 0.0, 1e12);
    QCOMPARE(view->highlightedMeshes(), 1);
    const render::Camera original = view->camera();
    render::Camera zoomed = original;
    zoomed.zoom(1.6f);
    view->setCamera(zoomed);
    const int hiddenSelection = selectionPixels(view->grabCurrentFrame());

    CutawayPanel* panel = window_->cutawayPanel();
    // Before Find there is no cut: "Automatic cutaway" is neither ticked nor available.
    QVERIFY(!panel->automaticChoice()->isChecked() && !panel->automaticChoice()->isEnabled());
    panel->gridChoice()->setValue(6);
    QSignalSpy finished(panel, &CutawayPanel::searchFinished);
    // Cancel stops a search at once and leaves no cut.
    panel->find();
    QVERIFY(panel->searching() && !panel->findButton()->isEnabled());
    panel->cancel();
    QVERIFY(finished.wait(20000));
    QCOMPARE(finished.takeFirst().at(0).toBool(), false);
    QVERIFY(view->cutaways().empty());
    // Find: a cut that pays, drawn, uncovering the selection.
    panel->find();
    QVERIFY(finished.wait(300000));
    QVERIFY2(finished.front().at(0).toBool(), qPrintable(panel->status()));
    QVERIFY2(!view->cutaways().empty(), qPrintable(panel->status()));
    QCOMPARE(panel->findChild<QProgressBar*>()->value(), 100);
    QVERIFY(panel->automaticChoice()->isChecked() && panel->automaticChoice()->isEnabled());
    // It says what it opened in mm and patient directions, not in grid cells.
    QVERIFY2(panel->status().startsWith("Opened a ") && panel->status().contains(" mm") &&
                 !panel->status().contains("["),
             qPrintable(panel->status()));
    // And how much of the selection it opened to sight, against none uncut.
    const QRegularExpression share(
        "now (\\d+) % of the selection is in plain sight \\((\\d+) % uncut\\)");
    const auto shares = share.match(panel->status());
    QVERIFY2(shares.hasMatch(), qPrintable(panel->status()));
    QVERIFY2(shares.captured(1).toInt() > shares.captured(2).toInt() + 20,
             qPrintable(panel->status()));
    const int uncovered = selectionPixels(view->grabCurrentFrame());
    qInfo("Find: %d selection pixels with the cut, %d without; %s", uncovered, hiddenSelection,
          qPrintable(panel->status()));
    QVERIFY2(uncovered > hiddenSelection + 50,
             qPrintable(QString("%1 selection pixels with the cut, %2 without; %3")
                            .arg(uncovered)
                            .arg(hiddenSelection)
                            .arg(panel->status())));
    // Off, the whole vessel again; on, the same cut.
    const auto cut = view->cutaways();
    panel->automaticChoice()->setChecked(false);
    QVERIFY(view->cutaways().empty());
    QCOMPARE(selectionPixels(view->grabCurrentFrame()), hiddenSelection);
    panel->automaticChoice()->setChecked(true);
    QCOMPARE(view->cutaways().size(), cut.size());
    QCOMPARE(view->cutaways().front().centreLps, cut.front().centreLps);
    // Find is one step of Edit > Undo: undone, no cut and nothing to tick; redone, the same cut
    // and Find's words.
    QAction* undo = window_->findChild<QAction*>("undo");
    QCOMPARE(undo->text(), QString("&Undo find a cutaway"));
    const QString findWords = panel->status();
    undo->trigger();
    QVERIFY(view->cutaways().empty() && !panel->automaticChoice()->isEnabled());
    window_->findChild<QAction*>("redo")->trigger();
    QVERIFY(panel->automaticChoice()->isChecked());
    QCOMPARE(panel->status(), findWords);
    QCOMPARE(view->cutaways().size(), cut.size());
    QCOMPARE(view->cutaways().front().centreLps, cut.front().centreLps);
    // Turning the camera by 30 degrees: hill climbing follows (5 steps moved, on 2026-12-22), and
    // the selection stays uncovered.
    for (int turn = 0; turn < 6; ++turn) {
      render::Camera c = view->camera();
      c.orbit(5.0f, 0.0f);
      view->setCamera(c);
      QTest::qWait(400);
    }
    QTest::qWait(1000);
    QVERIFY2(selectionPixels(view->grabCurrentFrame()) > hiddenSelection + 50,
             qPrintable(QString("after %1 follow steps").arg(panel->followSteps())));
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS")) {  // the panel's words at 1280 x 720
      const QSize size = window_->size();
      window_->resize(1280, 720);
      for (auto* d : window_->findChildren<QDockWidget*>())
        if (d->windowTitle() == "Cutaways") d->raise();
      QTest::qWait(300);
      window_->writeScreenshot(window_.get(),
                               qEnvironmentVariable("FLOWLENS_GUI_SHOTS") + "/window_cutaways.png");
      window_->resize(size);
    }
    view->setCamera(original);
    panel->clear();
    QVERIFY(view->cutaways().empty());
    styles->setCurrentIndex(styles->findData(static_cast<int>(render::DisplayStyle::Smart)));
  }

  void aPrimitiveAddedByHandMovesAndScalesWithItsHandles() {
    View3D* view = window_->view3d();
    CutawayPanel* panel = window_->cutawayPanel();
    const auto [low, high] = view->scene()->bounds();
    const glm::vec3 middle = 0.5f * (low + high);
    window_->setCursorLps(Eigen::Vector3d(middle.x, middle.y, middle.z));
    const QImage whole = view->grabCurrentFrame();
    const glm::vec3 looking = view->camera().eyeDirection;
    panel->shapeChoice()->setCurrentIndex(panel->shapeChoice()->findText("sphere"));
    panel->addManual();
    QCOMPARE(view->cutaways().size(), std::size_t{1});
    QCOMPARE(view->cutaways().front().shape, CutShape::Sphere);
    QVERIFY(glm::length(view->cutaways().front().centreLps - middle) < 0.1f);
    // Dragging the centre handle 50 pixels right and 20 up moves the sphere under the mouse.
    const auto h = view->handlesOf(0);
    const QPoint from(qRound(h.move.x), qRound(h.move.y)), to = from + QPoint(50, -20);
    QTest::mousePress(view, Qt::LeftButton, {}, from);
    QTest::mouseMove(view, from + QPoint(25, -10));
    QTest::mouseMove(view, to);
    QTest::mouseRelease(view, Qt::LeftButton, {}, to);
    const render::Cutaway moved = view->cutaways().front();
    const glm::vec2 landed =
        view->camera().imagePointOf(moved.centreLps, float(view->width()), float(view->height()));
    QVERIFY2(glm::length(landed - glm::vec2(to.x(), to.y())) < 1.5f,
             qPrintable(QString("landed at %1, %2").arg(landed.x).arg(landed.y)));
    QCOMPARE(panel->manualCutaways().front().centreLps, moved.centreLps);
    // Its rim handle dragged twice as far from the centre doubles it.
    const auto h2 = view->handlesOf(0);
    const QPoint rim(qRound(h2.resize.x), qRound(h2.resize.y));
    const QPoint farther(qRound(h2.move.x + 2.0f * (h2.resize.x - h2.move.x)), rim.y());
    QTest::mousePress(view, Qt::LeftButton, {}, rim);
    QTest::mouseMove(view, farther);
    QTest::mouseRelease(view, Qt::LeftButton, {}, farther);
    QVERIFY2(std::abs(view->cutaways().front().halfSizeMm.x - 2.0f * moved.halfSizeMm.x) <
                 0.1f * moved.halfSizeMm.x,
             qPrintable(QString::number(view->cutaways().front().halfSizeMm.x)));
    QCOMPARE(view->camera().eyeDirection, looking);  // the drags did not orbit the camera
    // It cuts the picture, and Remove takes it away again.
    QVERIFY(view->grabCurrentFrame() != whole);
    panel->removeManual();
    QVERIFY(view->cutaways().empty());
    // Each of these is a step of Edit > Undo: the removal, the scaling, the move, the adding.
    QAction* undo = window_->findChild<QAction*>("undo");
    QAction* redo = window_->findChild<QAction*>("redo");
    QCOMPARE(undo->text(), QString("&Undo remove the cutaways"));
    undo->trigger();
    QCOMPARE(view->cutaways().size(), std::size_t{1});
    QCOMPARE(undo->text(), QString("&Undo scale a cutaway"));
    undo->trigger();
    QCOMPARE(view->cutaways().front().halfSizeMm, moved.halfSizeMm);
    QCOMPARE(undo->text(), QString("&Undo move a cutaway"));
    undo->trigger();
    QVERIFY(glm::length(view->cutaways().front().centreLps - middle) < 0.1f);
    QCOMPARE(panel->manualCutaways().front().centreLps, view->cutaways().front().centreLps);
    QCOMPARE(undo->text(), QString("&Undo add a sphere cutaway"));
    undo->trigger();
    QVERIFY(view->cutaways().empty() && panel->manualCutaways().empty());
    redo->trigger();
    redo->trigger();
    QCOMPARE(view->cutaways().front().centreLps, moved.centreLps);
    panel->removeManual();
    QVERIFY(view->cutaways().empty());
  }

  void clickingAVortexInThe3DViewSelectsItsTrackEverywhere() {
    const auto analysis = window_->controller().analysis();
    const auto& primary = analysis->vortices.criteria.front();
    std::vector<double> volumes;
    for (const auto& r : primary.regions) volumes.push_back(r.vortexVolumeMl);
    const std::size_t f = pipeline::frameOfLargestVortex(volumes);
    QVERIFY(!primary.regions[f].regions.empty());
    window_->timeSlider()->setValue(static_cast<int>(f));
    // The largest region's voxel nearest its centroid, projected as the camera sees it.
    const auto& region = primary.regions[f].regions.front();
    const auto& g = window_->controller().correction()->series->geometry;
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    double nearest = 1e30;
    for (auto v : primary.regions[f].labels.voxels()) {
      if (primary.regions[f].labels.at(v) != region.label) continue;
      const auto ijk = g.ijkOf(v);
      const Eigen::Vector3d p = g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2]));
      if ((p - region.centroidLps).norm() < nearest) {
        nearest = (p - region.centroidLps).norm();
        target = p;
      }
    }
    View3D* view = window_->view3d();
    const auto& camera = view->camera();
    const float aspect = float(view->width()) / float(view->height());
    const glm::vec4 clip = camera.projection(aspect, 100.0f) * camera.view() *
                           glm::vec4(float(target.x()), float(target.y()), float(target.z()), 1);
    const QPoint at(int(std::lround((clip.x / clip.w + 1) / 2 * view->width())),
                    int(std::lround((1 - clip.y / clip.w) / 2 * view->height())));
    QVERIFY(view->rect().contains(at));
    QTest::mouseClick(view, Qt::LeftButton, {}, at);
    QCOMPARE(window_->selectedTrack(), region.track);
    QCOMPARE(view->highlightedMeshes(), 1);  // its surface, in the selection colour
    window_->setCursorLps(target);
    for (auto o : {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal})
      QVERIFY(window_->sliceView(o)->highlightedPixels() > 0);
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS")) {
      auto* quantity = window_->findChild<QComboBox*>("quantity");
      quantity->setCurrentIndex(quantity->findText("lambda2 (1/s^2)"));
      window_->writeScreenshot(window_.get(), qEnvironmentVariable("FLOWLENS_GUI_SHOTS") +
                                                  "/window_selected_vortex.png");
      quantity->setCurrentIndex(0);
    }
    // The selection follows the track through the frames it lives in.
    for (const auto& track : primary.tracks)
      if (track.track == region.track)
        for (int other : track.frames) {
          window_->timeSlider()->setValue(other);
          QCOMPARE(view->highlightedMeshes(),
                   static_cast<int>(
                       std::count(primary.surfaces[std::size_t(other)].trackPerPoint.begin(),
                                  primary.surfaces[std::size_t(other)].trackPerPoint.end(),
                                  float(region.track)) > 0));
        }
    // A click beside every vortex clears the selection.
    window_->timeSlider()->setValue(static_cast<int>(f));
    QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(3, 3));
    QCOMPARE(window_->selectedTrack(), 0);
    QCOMPARE(view->highlightedMeshes(), 0);
    QCOMPARE(window_->sliceView(SliceOrientation::Axial)->highlightedPixels(), std::size_t{0});
    // Undo brings the picked track back, in the 3D view and the slices; Redo clears it again.
    window_->undo();
    QCOMPARE(window_->selectedTrack(), region.track);
    QCOMPARE(view->highlightedMeshes(), 1);
    QVERIFY(window_->sliceView(SliceOrientation::Axial)->highlightedPixels() > 0);
    window_->redo();
    QCOMPARE(window_->selectedTrack(), 0);
    QCOMPARE(view->highlightedMeshes(), 0);
  }

  void steppingTimeMovesEveryView() {
    window_->timeSlider()->setValue(5);
    QCOMPARE(window_->view3d()->frame(), 5);
    for (auto o : {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal})
      QCOMPARE(window_->sliceView(o)->frame(), 5);
    // The arrow keys step time wherever the focus is not in a text field.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    window_->view3d()->setFocus();
    QTest::keyClick(window_->view3d(), Qt::Key_Left);
    QCOMPARE(window_->frame(), 4);
  }

  void aClickInOneSliceMovesTheOthersCursor() {
    SliceView* axial = window_->sliceView(SliceOrientation::Axial);
    SliceView* coronal = window_->sliceView(SliceOrientation::Coronal);
    const Eigen::Vector3d before = window_->cursorLps();
    // 15 mm to the patient's left and 10 mm posterior of the cursor, in the axial plane.
    const Eigen::Vector3d target = before + Eigen::Vector3d(15.0, 10.0, 0.0);
    // As radiologists read an axial slice: the patient's left on the screen's right, posterior
    // at the bottom.
    QVERIFY(axial->widgetPointOf(target).x() > axial->widgetPointOf(before).x() + 10);
    QVERIFY(axial->widgetPointOf(target).y() > axial->widgetPointOf(before).y() + 5);
    QTest::mouseClick(axial, Qt::LeftButton, {}, axial->widgetPointOf(target).toPoint());
    const Eigen::Vector3d picked = coronal->cursorLps();
    QVERIFY2((picked - target).norm() < 2.5,
             "the coronal view's cursor is where the axial click was");
    QVERIFY(std::abs(picked.z() - before.z()) < 1e-6);  // an axial click keeps S
    QCOMPARE(window_->sliceView(SliceOrientation::Sagittal)->cursorLps(), picked);
    QCOMPARE(window_->view3d()->cursorLps().value(), picked);  // and the 3D cursor
    // The coronal slice now passes through the new P; superior is up in it.
    const QPointF shown = coronal->widgetPointOf(picked);
    QVERIFY(coronal->rect().contains(shown.toPoint()));
    QVERIFY(coronal->widgetPointOf(picked + Eigen::Vector3d(0, 0, 20)).y() < shown.y() - 5);
  }

  void aLineDrawnAcrossTheAortaPlacesAPlaneWithItsFlowCurve() {
    // A point deep in the lumen where the flow runs along S at peak flow (the ascending or the
    // descending aorta): a line along L through it in the coronal slice stands for a plane
    // across that segment.
    const auto correction = window_->controller().correction();
    const auto segmentation = window_->controller().segmentation();
    const FlowSeries& s = *correction->series;
    const auto& mask = segmentation->segmentation.mask;
    const auto& g = s.geometry;
    std::size_t peak = 0;
    for (std::size_t f = 0; f < window_->controller().analysis()->flow.size(); ++f)
      if (window_->controller().analysis()->flow[f].kineticEnergyMilliJ >
          window_->controller().analysis()->flow[peak].kineticEnergyMilliJ)
        peak = f;
    double best = 0.0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int k = 2; k < g.size[2] - 2; ++k)
      for (int j = 2; j < g.size[1] - 2; ++j)
        for (int i = 2; i < g.size[0] - 2; ++i) {
          bool deep = true;  // the 5x5x5 voxels about it are all in the vessel
          for (int dk = -2; dk <= 2 && deep; ++dk)
            for (int dj = -2; dj <= 2 && deep; ++dj)
              for (int di = -2; di <= 2 && deep; ++di)
                deep = mask[g.linearIndex(i + di, j + dj, k + dk)] != 0;
          if (!deep) continue;
          const std::size_t v = g.linearIndex(i, j, k);
          const double along = std::abs(s.velocityCmS[peak][2][v]);
          if (along > best) {
            best = along;
            centre = g.lpsFromIjk(Eigen::Vector3d(i, j, k));
          }
        }
    QVERIFY2(best > 20.0, "the phantom's aorta has a segment along S");
    window_->setCursorLps(centre);
    SliceView* coronal = window_->sliceView(SliceOrientation::Coronal);
    const Eigen::Vector3d half(10.0, 0.0, 0.0);
    const QPoint from = coronal->widgetPointOf(centre - half).toPoint();
    const QPoint to = coronal->widgetPointOf(centre + half).toPoint();
    QTest::mousePress(coronal, Qt::RightButton, {}, from);
    QTest::mouseMove(coronal, to);
    QTest::mouseRelease(coronal, Qt::RightButton, {}, to);
    QCOMPARE(window_->planes().size(), std::size_t{1});
    QCOMPARE(window_->selectedPlane(), 0);
    const auto plane = std::optional(window_->planes()[0]);
    QCOMPARE(plane->name, std::string("plane1"));
    QVERIFY2(std::abs(plane->normalLps.z()) > 0.999, "a line along L in a coronal slice: normal S");
    QVERIFY(std::abs(plane->radiusMm - 10.0) < 1.0);  // within a widget pixel of the drawn line
    QVERIFY((plane->centreLpsMm - centre).norm() < 1.0);
    // Its chord shows where the disk crosses a slice: the coronal and sagittal slices through its
    // centre; the axial one is parallel to it.
    QVERIFY(coronal->showsPlane());
    QVERIFY(window_->sliceView(SliceOrientation::Sagittal)->showsPlane());
    QVERIFY(!window_->sliceView(SliceOrientation::Axial)->showsPlane());
    const QLineSeries* rate = window_->planeFlow()->flowRate();
    QCOMPARE(rate->count(), static_cast<int>(s.frameCount()));
    QVERIFY(rate->at(static_cast<int>(peak)).y() > 0.0);  // forward is the way the blood goes
    QVERIFY(window_->planeFlow()->summary().contains("stroke volume"));
    // Edit > Undo takes the plane away (and its flow), Redo brings the same plane back.
    const pipeline::MeasurementPlaneParameters placed = *plane;
    window_->undo();
    QVERIFY(window_->planes().empty());
    QVERIFY(!coronal->showsPlane());
    QCOMPARE(window_->planeFlow()->flowRate()->count(), 0);
    window_->redo();
    QCOMPARE(window_->planes().size(), std::size_t{1});
    QVERIFY((window_->planes()[0].centreLpsMm - placed.centreLpsMm).norm() < 1e-12);
    QVERIFY(coronal->showsPlane());
    QCOMPARE(window_->planeFlow()->flowRate()->count(), static_cast<int>(s.frameCount()));
  }

  void theVelocityOverlayShowsTheFlowAcrossAndThroughTheSlice() {
    // Through the plane's centre the aorta runs along S (the plane test's point).
    const Eigen::Vector3d centre = window_->planes().at(0).centreLpsMm;
    window_->setCursorLps(centre);
    const auto& flow = window_->controller().analysis()->flow;
    const auto peak = std::max_element(flow.begin(), flow.end(), [](const auto& a, const auto& b) {
      return a.kineticEnergyMilliJ < b.kineticEnergyMilliJ;
    });
    window_->timeSlider()->setValue(static_cast<int>(peak - flow.begin()));
    auto* overlay = window_->findChild<QComboBox*>("overlay");
    overlay->setCurrentIndex(overlay->findData(static_cast<int>(VelocityOverlay::Arrows)));
    // In the coronal slice (right L, down I) the arrows run mostly up or down the screen.
    const SliceView* coronal = window_->sliceView(SliceOrientation::Coronal);
    QVERIFY(coronal->arrows().size() > 5);
    double across = 0.0, along = 0.0;
    for (const QLineF& a : coronal->arrows()) {
      across += std::abs(a.dx());
      along += std::abs(a.dy());
    }
    QVERIFY2(along > 2.0 * across, qPrintable(QString("%1 vs %2").arg(along).arg(across)));
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS"))
      window_->writeScreenshot(window_.get(),
                               qEnvironmentVariable("FLOWLENS_GUI_SHOTS") + "/window_arrows.png");
    // In the axial slice the flow goes through it: its colour is saturated at the centre.
    overlay->setCurrentIndex(overlay->findData(static_cast<int>(VelocityOverlay::ThroughPlane)));
    SliceView* axial = window_->sliceView(SliceOrientation::Axial);
    QVERIFY(axial->arrows().empty());
    const QImage shot = axial->grab().toImage();
    const QPoint at = (axial->widgetPointOf(centre) + QPointF(3, 3)).toPoint();
    const QColor c = shot.pixelColor(at * shot.devicePixelRatio());
    QVERIFY2(std::abs(c.red() - c.blue()) > 100, qPrintable(c.name()));
    // One colour map, one meaning: a signed quantity (v_S) is in colour alone, and turns grey
    // under the through-plane overlay, which has its own bar.
    auto* quantity = window_->findChild<QComboBox*>("quantity");
    quantity->setCurrentIndex(quantity->findText("v_S (cm/s)"));
    QVERIFY(!axial->quantityInColour());
    overlay->setCurrentIndex(0);
    QVERIFY(axial->quantityInColour());
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS")) {
      overlay->setCurrentIndex(overlay->findData(static_cast<int>(VelocityOverlay::ThroughPlane)));
      window_->resize(1280, 720);
      QTest::qWait(50);
      window_->writeScreenshot(window_.get(), qEnvironmentVariable("FLOWLENS_GUI_SHOTS") +
                                                  "/window_through_plane_1280.png");
      window_->resize(1366, 768);
      overlay->setCurrentIndex(0);
    }
    quantity->setCurrentIndex(0);
  }

  void windowAndLevelAreEachViewsOwnUnlessLinked() {
    SliceView* axial = window_->sliceView(SliceOrientation::Axial);
    SliceView* coronal = window_->sliceView(SliceOrientation::Coronal);
    SliceView* sagittal = window_->sliceView(SliceOrientation::Sagittal);
    const auto [low, high] = axial->window();
    const auto coronalWindow = coronal->window();
    const auto dragWindow = [](SliceView* view) {
      const QPoint start(view->width() / 2, view->height() / 2);
      QTest::mousePress(view, Qt::MiddleButton, {}, start);
      QMouseEvent move(QEvent::MouseMove, start + QPoint(140, 0),
                       view->mapToGlobal(start + QPoint(140, 0)), Qt::NoButton, Qt::MiddleButton,
                       Qt::NoModifier);
      QApplication::sendEvent(view, &move);
      QTest::mouseRelease(view, Qt::MiddleButton, {}, start + QPoint(140, 0));
    };
    const auto twiceAsWide = [&](SliceView* view) {
      const auto [l, h] = view->window();
      return std::abs((h - l) - 2.0 * (high - low)) < 1e-6 * (high - low) &&  // twice as wide
             std::abs((h + l) - (high + low)) < 1e-6 * (high - low);          // same level
    };
    // The middle button drags the window of the view it is in, and only that one's.
    dragWindow(axial);
    QVERIFY(twiceAsWide(axial));
    QCOMPARE(coronal->window(), coronalWindow);
    QTest::mouseDClick(axial, Qt::LeftButton, {}, QPoint(axial->width() / 2, axial->height() / 2));
    QCOMPARE(axial->window(), std::make_pair(low, high));  // the automatic window again
    // A right click in a view opens that view's presets: |v| from 0 to the VENC in coronal.
    auto* quantity = window_->findChild<QComboBox*>("quantity");
    quantity->setCurrentIndex(quantity->findText("|v| (cm/s)"));
    const auto speedWindow = axial->window();
    QString offered;
    QTimer::singleShot(300, [&offered] {
      auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
      if (!menu) return;
      for (QAction* a : menu->actions()) {
        offered += a->text() + "; ";
        if (a->text().startsWith("the VENC")) a->trigger();
      }
      menu->close();
    });
    const QPoint middle(coronal->width() / 2, coronal->height() / 2);
    QTest::mousePress(coronal, Qt::RightButton, {}, middle);
    QTest::mouseRelease(coronal, Qt::RightButton, {}, middle);
    QVERIFY2(offered.contains("Same window in every view"), qPrintable(offered));
    QCOMPARE(coronal->window(), std::make_pair(0.0, 150.0));  // the phantom's VENC
    QCOMPARE(axial->window(), speedWindow);
    // Linked, a drag in one sets all three.
    window_->findChild<QAction*>("linkWindows")->setChecked(true);
    quantity->setCurrentIndex(0);
    dragWindow(axial);
    QVERIFY(twiceAsWide(coronal) && twiceAsWide(sagittal));
    window_->findChild<QAction*>("linkWindows")->setChecked(false);
    QTest::mouseDClick(axial, Qt::LeftButton, {}, QPoint(axial->width() / 2, axial->height() / 2));
    // The toolbar's Window menu sets every view: |v| from 0 to the VENC.
    quantity->setCurrentIndex(quantity->findText("|v| (cm/s)"));
    QMenu* presets = window_->findChild<QToolButton*>("windowPresets")->menu();
    emit presets->aboutToShow();
    QAction* venc = nullptr;
    for (QAction* a : presets->actions())
      if (a->text().startsWith("the VENC")) venc = a;
    QVERIFY(venc);
    venc->trigger();
    for (auto o : {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal})
      QCOMPARE(window_->sliceView(o)->window(), std::make_pair(0.0, 150.0));
    quantity->setCurrentIndex(0);
  }

  void theGuiGivesTheClisNumbers() {
    const QString out = dir_.path() + "/cli";
    QVERIFY(!window_->planes().empty());
    const auto plane = std::optional(window_->planes()[0]);
    const auto number = [](double x) { return QString::number(x, 'g', 17); };
    const QString planeOption = "--plane " + number(plane->centreLpsMm.x()) + "," +
                                number(plane->centreLpsMm.y()) + "," +
                                number(plane->centreLpsMm.z()) + "," +
                                number(plane->normalLps.x()) + "," + number(plane->normalLps.y()) +
                                "," + number(plane->normalLps.z()) + "," + number(plane->radiusMm);
    QCOMPARE(
        runCli("process " + study_ + "/dicom --out " + out + " --no-cache --quiet " + planeOption),
        0);
    std::ifstream in((out + "/metrics.json").toStdString());
    const auto metrics = nlohmann::json::parse(in);
    const auto analysis = window_->controller().analysis();
    // The plane drawn in the coronal view gives the CLI's numbers for the same plane.
    const auto& cliPlane = metrics["flow"]["planes"][0];
    const QLineSeries* rate = window_->planeFlow()->flowRate();
    QCOMPARE(static_cast<int>(cliPlane["flow_rate_ml_per_s"].size()), rate->count());
    for (int f = 0; f < rate->count(); ++f)
      QCOMPARE(rate->at(f).y(), cliPlane["flow_rate_ml_per_s"][f].get<double>());
    QVERIFY(window_->planeFlow()->summary().contains(
        QString("stroke volume %1 ml").arg(cliPlane["stroke_volume_ml"].get<double>(), 0, 'f', 1)));
    const auto& energy = metrics["flow"]["kinetic_energy_mJ_per_frame"];
    QCOMPARE(energy.size(), analysis->flow.size());
    for (std::size_t f = 0; f < analysis->flow.size(); ++f)
      QCOMPARE(analysis->flow[f].kineticEnergyMilliJ, energy[f].get<double>());
    const auto& lambda2 = analysis->vortices.criteria.front();
    QCOMPARE(lambda2.level, metrics["vortices"]["lambda2"]["level"].get<double>());
    // The GUI's own export (File > Export the case files) is the CLI's output: the same files,
    // and the same metrics.json but for the times and the stages' cache use; the plane drawn is
    // the CLI's plane, with the same numbers.
    auto& controller = window_->controller();
    QSignalSpy exported(&controller, &CaseController::exported);
    const QString gui = dir_.path() + "/gui-export";
    controller.exportCase(gui, window_->planes());
    QVERIFY(exported.wait(120000));
    QVERIFY2(exported.front().at(0).toBool(), qPrintable(exported.front().at(1).toString()));
    const auto filesIn = [](const QString& root) {
      QStringList files;
      QDirIterator it(root, QDir::Files, QDirIterator::Subdirectories);
      while (it.hasNext()) files << QDir(root).relativeFilePath(it.next());
      files.sort();
      return files;
    };
    QCOMPARE(filesIn(gui), filesIn(out));
    std::ifstream guiIn((gui + "/metrics.json").toStdString());
    auto guiMetrics = nlohmann::json::parse(guiIn);
    auto cliMetrics = metrics;
    for (auto* m : {&guiMetrics, &cliMetrics}) {
      m->erase("stages");
      for (const char* step : {"unwrap", "eddy"}) (*m)["correction"][step].erase("seconds");
    }
    QVERIFY2(guiMetrics == cliMetrics,
             nlohmann::json::diff(cliMetrics, guiMetrics).dump().substr(0, 2000).c_str());
    // Never into the input: refused, naming why, nothing written.
    exported.clear();
    controller.exportCase(study_ + "/dicom/export", {});
    QVERIFY(exported.wait(60000));
    QCOMPARE(exported.front().at(0).toBool(), false);
    QVERIFY2(exported.front().at(1).toString().contains("input"),
             qPrintable(exported.front().at(1).toString()));
    QVERIFY(!QFileInfo::exists(study_ + "/dicom/export"));
    QCOMPARE(static_cast<double>(window_->controller().segmentation()->segmentation.voxels),
             metrics["vessel"]["vessel_voxels"].get<double>());
  }

  void aPlaneSquareToTheObliqueArchMeasuresItsTrueFlowAndItsContourIsEdited() {
    // The arch's middle, 45 degrees round from the ascending leg, where the aorta runs along P
    // and S at once: the phantom's geometry (phantom.json's centre, phantom/Phantoms.h).
    std::ifstream in((study_ + "/phantom.json").toStdString());
    const auto recipe = nlohmann::json::parse(in);
    const auto c = recipe["centre_lps_mm"].get<std::array<double, 3>>();
    const phantom::AorticArchParams arch;
    const double r = arch.archRadiusMm, diagonal = std::cos(std::numbers::pi / 4);
    const Eigen::Vector3d oblique(c[0], c[1] - r * diagonal,
                                  c[2] + 0.5 * (arch.legLengthMm - r) + r * diagonal);
    const Eigen::Vector3d tangent = Eigen::Vector3d(0, 1, 1).normalized();
    // The reader clicks 3 mm off the centreline and presses P.
    window_->setCursorLps(oblique + Eigen::Vector3d(3, 0, 0));
    const std::size_t before = window_->planes().size();
    window_->activateWindow();  // P is a window shortcut
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QTest::keyClick(window_.get(), Qt::Key_P);
    QCOMPARE(window_->planes().size(), before + 1);
    const int index = window_->selectedPlane();
    QCOMPARE(index, static_cast<int>(before));
    const auto square = window_->planes()[before];
    QVERIFY2(std::abs(square.normalLps.dot(tangent)) > std::cos(5.0 * std::numbers::pi / 180),
             "square to the vessel");
    QVERIFY((square.centreLpsMm - oblique).norm() < 1.5);
    QVERIFY(square.lumenContourMm.size() >= 3);
    // Its stroke volume against the phantom's: Poiseuille, Q = v_peak w(t) pi R^2 / 2.
    const auto analysis = window_->controller().analysis();
    const auto& times = window_->controller().correction()->series->triggerTimesMs;
    const double rr = analysis->rrIntervalMs;
    double truth = 0.0;
    for (std::size_t f = 0; f < times.size(); ++f) {
      const double next = f + 1 < times.size() ? times[f + 1] : rr + times[0];
      truth += 0.5 * recipe.value("peak_velocity_cm_per_s", 120.0) *
               phantom::systolicWaveform(times[f] / rr) * std::numbers::pi * arch.tubeRadiusMm *
               arch.tubeRadiusMm * 0.01 * (next - times[f]) / 1000.0;
    }
    QTableWidget* table = window_->planeFlow()->table();
    QCOMPARE(table->rowCount(), static_cast<int>(before) + 1);
    QCOMPARE(table->item(index, 0)->text(), QString::fromStdString(square.name));
    const double stroke = table->item(index, 1)->text().toDouble();
    std::printf(
        "[ score    ] plane square to the oblique arch: stroke volume %.1f ml (truth %.1f)\n",
        stroke, truth);
    QVERIFY2(std::abs(stroke - truth) < 0.05 * truth, qPrintable(QString::number(stroke)));
    // The 3D view outlines every plane; this one's outline is round its centre on the screen.
    View3D* view = window_->view3d();
    const auto outlines = view->planeOutlines();
    QCOMPARE(outlines.size(), window_->planes().size());
    const glm::vec2 centreOnScreen = view->camera().imagePointOf(
        glm::vec3(square.centreLpsMm.x(), square.centreLpsMm.y(), square.centreLpsMm.z()),
        float(view->width()), float(view->height()));
    QVERIFY(outlines[before].boundingRect().contains(QPointF(centreOnScreen.x, centreOnScreen.y)));
    QCOMPARE(static_cast<std::size_t>(outlines[before].size()), square.lumenContourMm.size());
    // The cross-section shows it face on, with its lumen's outline.
    CrossSectionView* section = window_->crossSection();
    QVERIFY(!section->image().isNull());
    QCOMPARE(section->contour().size(), square.lumenContourMm.size());
    // A point of the outline dragged 5 mm outwards: the lumen grows, one edit; Undo puts the
    // outline back exactly.
    const Eigen::Vector2d point = square.lumenContourMm[0];
    const QPoint from = section->widgetPointOf(point).toPoint();
    const QPoint to = section->widgetPointOf(point + 5.0 * point.normalized()).toPoint();
    QTest::mousePress(section, Qt::LeftButton, {}, from);
    QMouseEvent move(QEvent::MouseMove, to, section->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(section, &move);
    QTest::mouseRelease(section, Qt::LeftButton, {}, to);
    const auto edited = window_->planes()[before];
    QVERIFY((edited.lumenContourMm[0] - square.lumenContourMm[0]).norm() > 3.0);
    QCOMPARE(edited.lumenContourMm[1], square.lumenContourMm[1]);
    const auto flows = [this] {
      return pipeline::planeFlows(window_->planes(), window_->controller().correction().get(),
                                  window_->controller().segmentation().get(),
                                  window_->controller().analysis().get());
    };
    QVERIFY(flows()[before].lumenAreaMm2 >
            pipeline::planeFlow(*window_->controller().correction()->series,
                                window_->controller().segmentation()->segmentation.mask, square, rr)
                .lumenAreaMm2);
    window_->undo();
    QCOMPARE(window_->planes()[before].lumenContourMm, square.lumenContourMm);
    QCOMPARE(section->contour(), square.lumenContourMm);
    window_->redo();
    QCOMPARE(window_->planes()[before].lumenContourMm, edited.lumenContourMm);
    window_->undo();
    // The plane's handle in the sagittal view (the arch's own plane) turns it: 20 degrees about
    // L, then Undo.
    SliceView* sagittal = window_->sliceView(SliceOrientation::Sagittal);
    window_->setCursorLps(square.centreLpsMm);
    const auto chord = sagittal->selectedChord();
    QVERIFY(chord.has_value());
    const Eigen::Vector3d arm = chord->second - square.centreLpsMm;
    const Eigen::Vector3d turnedArm =
        Eigen::AngleAxisd(20.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitX()) * arm;
    const QPoint handle = sagittal->widgetPointOf(chord->second).toPoint();
    const QPoint dragged = sagittal->widgetPointOf(square.centreLpsMm + turnedArm).toPoint();
    QTest::mousePress(sagittal, Qt::LeftButton, {}, handle);
    QMouseEvent turn(QEvent::MouseMove, dragged, sagittal->mapToGlobal(dragged), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(sagittal, &turn);
    QTest::mouseRelease(sagittal, Qt::LeftButton, {}, dragged);
    const double turnedDegrees =
        std::acos(
            std::clamp(window_->planes()[before].normalLps.dot(square.normalLps), -1.0, 1.0)) *
        180 / std::numbers::pi;
    QVERIFY2(std::abs(turnedDegrees - 20.0) < 3.0, qPrintable(QString::number(turnedDegrees)));
    QCOMPARE(window_->cursorLps(), square.centreLpsMm);  // a handle's drag is not a click
    window_->undo();
    QCOMPARE(window_->planes()[before].normalLps, square.normalLps);
    // The table and curves as CSV, with the plane's numbers.
    const QString csv = dir_.path() + "/planes.csv";
    QVERIFY(window_->exportPlaneTable(csv));
    QVERIFY(readText(csv).contains(QString::fromStdString(square.name) + ","));
    QVERIFY(readText(dir_.path() + "/planes_curves.csv")
                .startsWith("frame,trigger_time_ms,plane1_flow_rate_ml_per_s"));
    // Two planes of one arch: the first against the other, in the panel's words.
    const QString consistency = window_->planeFlow()->consistency();
    qInfo("%s", qPrintable(consistency));
    QVERIFY2(consistency.contains("the first plane against the others: ") &&
                 consistency.contains(" ml out against ") && consistency.contains(" % ("),
             qPrintable(consistency));
    // And the pulse wave along them: this phantom's wave moves in step over the whole arch, so
    // there is no transit to time, and the panel says so instead of a speed of noise.
    QVERIFY2(consistency.contains("\npulse wave velocity not measured: no speed from 0 to 25 m/s"),
             qPrintable(consistency));
    // The pressure drop between the two, measured off the GUI thread, joins them: a number in
    // mmHg with its time, or why there is none.
    QTRY_VERIFY_WITH_TIMEOUT(window_->planeFlow()->consistency().contains("\npressure drop "),
                             60000);
    const QString withPressure = window_->planeFlow()->consistency();
    QTest::qWait(100);  // the panel's layout takes the longer text
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS"))
      window_->planeFlow()->grab().toImage().save(qEnvironmentVariable("FLOWLENS_GUI_SHOTS") +
                                                  "/planes_panel_pressure.png");
    qInfo("%s", qPrintable(withPressure));
    QVERIFY2(withPressure.startsWith(consistency) &&
                 (withPressure.contains(" mmHg at ") || withPressure.contains(" not measured: ")),
             qPrintable(withPressure));
    // View > Pathlines draws the planes' pathlines in 3D, traced off the GUI thread, coloured by
    // speed with their legend; off, they are gone.
    QAction* pathlines = window_->findChild<QAction*>("pathlines");
    QVERIFY(!pathlines->isChecked());
    pathlines->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(window_->view3d()->hasPathlines(), 60000);
    const auto pathlineMeshes = [this] {
      int n = 0;
      for (const auto& m : window_->view3d()->scene()->meshes)
        n += m.name.rfind("pathlines ", 0) == 0;
      return n;
    };
    QVERIFY(pathlineMeshes() >= 2);  // more than one speed step
    QVERIFY2(window_->view3d()->colourLegend().contains("pathlines: speed 0 (blue) to "),
             qPrintable(window_->view3d()->colourLegend()));
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS"))
      window_->view3d()->grabCurrentFrame().save(qEnvironmentVariable("FLOWLENS_GUI_SHOTS") +
                                                 "/3d_pathlines.png");
    // View > Pathlines as moving particles: each pathline's particle at the frame's time with its
    // short tail, fewer triangles than the whole lines, moving as the frame steps; off, the
    // whole lines again.
    const auto pathlineTriangles = [this] {
      std::size_t n = 0;
      for (const auto& m : window_->view3d()->scene()->meshes)
        if (m.name.rfind("pathlines ", 0) == 0) n += m.mesh.triangles.size();
      return n;
    };
    const std::size_t whole = pathlineTriangles();
    const auto tubeCentroid = [this] {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      std::size_t n = 0;
      for (const auto& m : window_->view3d()->scene()->meshes)
        if (m.name.rfind("pathlines ", 0) == 0)
          for (const auto& p : m.mesh.pointsLps) sum += p.cast<double>(), ++n;
      return Eigen::Vector3d(sum / double(std::max<std::size_t>(n, 1)));
    };
    QAction* particles = window_->findChild<QAction*>("pathlineParticles");
    QVERIFY(particles && !particles->isChecked());
    window_->timeSlider()->setValue(1);
    particles->trigger();
    const std::size_t atFrame1 = pathlineTriangles();
    const Eigen::Vector3d where1 = tubeCentroid();
    QVERIFY2(atFrame1 > 0 && atFrame1 < whole / 2,
             qPrintable(QString("%1 of %2").arg(atFrame1).arg(whole)));
    window_->timeSlider()->setValue(2);
    QVERIFY2((tubeCentroid() - where1).norm() > 1.0, "the particles moved between frames");
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS"))
      window_->view3d()->grabCurrentFrame().save(qEnvironmentVariable("FLOWLENS_GUI_SHOTS") +
                                                 "/3d_pathline_particles.png");
    particles->trigger();
    QCOMPARE(pathlineTriangles(), whole);
    // View > Pathlines from the selection: released from the selected voxels of the frame shown
    // (here none: the whole vessel), traced off the GUI thread; leaving it, the planes' again.
    QAction* fromSelection = window_->findChild<QAction*>("pathlinesFromSelection");
    QVERIFY(fromSelection && !fromSelection->isChecked());
    fromSelection->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(
        window_->statusBar()->currentMessage().contains("pathlines from the selection"), 60000);
    qInfo("%s", qPrintable(window_->statusBar()->currentMessage()));
    QVERIFY(window_->view3d()->hasPathlines() && pathlineTriangles() != whole);
    fromSelection->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(
        window_->statusBar()->currentMessage().contains("pathlines from the planes"), 60000);
    QTRY_COMPARE_WITH_TIMEOUT(pathlineTriangles(), whole, 10000);
    pathlines->trigger();
    QVERIFY(!window_->view3d()->hasPathlines() && pathlineMeshes() == 0);
    // At 1280 x 720 (a laptop's screen) the window fits: the panels scroll instead of holding
    // it taller. The shots are of each new panel raised, at that size.
    const QSize size = window_->size();
    window_->resize(1280, 720);
    QTest::qWait(50);
    QCOMPARE(window_->height(), 720);
    for (auto* d : window_->findChildren<QDockWidget*>()) {
      if (!qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS") ||
          (d->windowTitle() != "Planes" && d->windowTitle() != "Cross-section"))
        continue;
      d->raise();
      QTest::qWait(100);
      window_->writeScreenshot(window_.get(), qEnvironmentVariable("FLOWLENS_GUI_SHOTS") +
                                                  "/window_" + d->windowTitle().toLower() + ".png");
    }
    window_->resize(size);
  }

  void theReportIsExportedWithTheViewAsShown() {
    const QString file = dir_.path() + "/report.html";
    QSignalSpy exported(window_.get(), &MainWindow::reportExported);
    window_->exportReport(file);
    QVERIFY(exported.wait(120000));
    QVERIFY2(exported.front().at(0).toBool(), qPrintable(exported.front().at(1).toString()));
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString page = QString::fromUtf8(f.readAll());
    // The same page as flowlens-cli report: its sections, the patient (Anonymise is off), the
    // phantom's grid, the 3D view inline and the report's three renders.
    for (const char* section : {"<h2>Quality control", "<h2>Flow", "<h2>Parameters and software"})
      QVERIFY2(page.contains(section), section);
    QVERIFY(page.contains("<th>Reconstructed voxel size</th><td>2.50 x 2.50 x 2.50 mm</td>"));
    QVERIFY(page.contains("PHANTOM, FLOWLENS"));
    QCOMPARE(page.count("src=\"data:image/png;base64,"), 4);
    for (const char* title : {"<b>3D view.</b>", "<b>Smart transparency.</b>",
                              "<b>Flow texture.</b>", "<b>Automatic cutaway.</b>"})
      QVERIFY2(page.contains(title), title);
    // Every plane of the review is in it, with the numbers the table shows.
    QTableWidget* table = window_->planeFlow()->table();
    QVERIFY(table->rowCount() >= 2);
    for (int row = 0; row < table->rowCount(); ++row) {
      const QString line = "<th>Plane " + table->item(row, 0)->text() + "</th><td>stroke volume " +
                           table->item(row, 1)->text() + " ml";
      QVERIFY2(page.contains(line), qPrintable(line));
    }
  }

  void anonymisingHidesThePatientInTheWindowAndItsScreenshots() {
    QVERIFY(window_->patientBanner().contains("PHANTOM, FLOWLENS"));  // the phantom's name
    QVERIFY(window_->patientBanner().contains("ID FLOWLENS-PHANTOM"));
    window_->setAnonymised(true);
    for (const QString& shown : {window_->patientBanner(), window_->windowTitle()}) {
      QVERIFY2(!shown.contains("PHANTOM") && !shown.contains(study_), qPrintable(shown));
      QVERIFY(shown.contains("anonymised"));
    }
    const QString shot = dir_.path() + "/window.png";
    QVERIFY(window_->writeScreenshot(window_.get(), shot));
    const QImage image(shot);
    QCOMPARE(image.size(), window_->size() * window_->devicePixelRatio());
    const QString shot3d = dir_.path() + "/3d.png";
    QVERIFY(window_->writeScreenshot(window_->view3d(), shot3d));
    const QImage image3d(shot3d);
    QVERIFY(pixelsUnlike(image3d, QColor(20, 23, 28)) > image3d.width() * image3d.height() / 50);
    QVERIFY(!window_->writeScreenshot(window_->view3d(), dir_.path() + "/no/such/folder.png"));
    window_->setAnonymised(false);
    QVERIFY(window_->windowTitle().contains(study_));
  }

  void theHelpListsTheGesturesAndEveryShortcut() {
    const QString mouse = window_->mouseHelp();
    for (const char* gesture :
         {"right button", "right click", "middle button", "picks a vortex", "brush"})
      QVERIFY2(mouse.contains(gesture), gesture);
    const QString keys = window_->keyboardShortcutsHelp();
    for (const char* key :
         {"F5", "Ctrl+S", "Ctrl+Shift+A", "Ctrl+Shift+S", "Esc", "Space", "P\t", "Ctrl+Z"})
      QVERIFY2(keys.contains(key), key);
    QVERIFY2(keys.contains("\nEdit\n") && keys.contains("Undo"), qPrintable(keys));
  }

  void theParameterPanelIsTheSchema() {
    ParameterPanel* panel = window_->parameterPanel();
    for (const auto& s : pipeline::parameterSchema()) {
      if (s.kind == pipeline::ParameterKind::List || s.kind == pipeline::ParameterKind::Text)
        continue;
      QWidget* field = panel->field(s.key);
      QVERIFY2(field, s.key.c_str());
      QVERIFY(field->toolTip().contains(QString::fromStdString(s.help)));
    }
    auto* closing = qobject_cast<QSpinBox*>(panel->field("segmentation.closing_radius_voxels"));
    QVERIFY(closing);
    QCOMPARE(closing->maximum(), 5);  // the schema's range
    closing->setValue(2);
    QCOMPARE(panel->parameters().segmentation.closingRadiusVoxels, 2);
    closing->setValue(1);
  }

  void thePodSpectrumShowsTheModesKept() {
    // The defaults do not filter: the POD filter is chosen in the panel and the analysis reruns.
    PodSpectrumView* pod = window_->podSpectrum();
    QVERIFY(!pod->kept());
    QVERIFY(pod->summary().contains("no POD"));
    auto* method = qobject_cast<QComboBox*>(window_->parameterPanel()->field("filter.method"));
    QVERIFY(method);
    method->setCurrentText("pod");
    window_->run();
    QVERIFY(waitForRun(window_->controller()));
    const auto analysis = window_->controller().analysis();
    QVERIFY(analysis->filter.pod.has_value());
    QVERIFY(pod->kept() && pod->dropped());
    const auto& energy = analysis->filter.pod->energyFraction;
    QCOMPARE(pod->kept()->count(), static_cast<int>(energy.size()));
    int keptBars = 0;
    for (int m = 0; m < pod->kept()->count(); ++m) {
      if (pod->kept()->at(m) > 0.0) ++keptBars;
      QCOMPARE(pod->kept()->at(m) + pod->dropped()->at(m), 100.0 * energy[std::size_t(m)]);
    }
    QCOMPARE(static_cast<std::size_t>(keptBars), analysis->filter.modesKept);
    QVERIFY(pod->summary().startsWith(QString::number(analysis->filter.modesKept) + " of " +
                                      QString::number(energy.size()) + " modes kept"));
    method->setCurrentText("none");
    window_->run();
    QVERIFY(waitForRun(window_->controller()));
    QVERIFY(!pod->kept());
  }

  // The cursor's voxel is read out; the wheel steps through slices, Ctrl and the wheel zoom
  // about the mouse, Ctrl+0 fits again; Space plays and pauses wherever the focus is.
  void theReadingToolsReadOutScrollZoomAndPlay() {
    auto& c = window_->controller();
    const auto study = c.study();
    QVERIFY(study && c.analysis());
    const VolumeGeometry& g = study->geometry;
    const std::array<int, 3> voxel{g.size[0] / 2, g.size[1] / 3, g.size[2] / 2};
    window_->setCursorLps(g.lpsFromIjk(Eigen::Vector3d(voxel[0], voxel[1], voxel[2])));
    const std::size_t index =
        (static_cast<std::size_t>(voxel[2]) * g.size[1] + voxel[1]) * g.size[0] + voxel[0];
    const int f = window_->timeSlider()->value();
    char magnitude[32], vL[32];
    std::snprintf(magnitude, sizeof magnitude, "magnitude %.3g",
                  static_cast<double>(study->magnitude[f][index]));
    std::snprintf(vL, sizeof vL, "v_L %.3g cm/s",
                  static_cast<double>(study->velocityCmS[f][0][index]));
    const QString readout = window_->readoutText();
    QVERIFY2(
        readout.contains(QString("voxel %1, %2, %3").arg(voxel[0]).arg(voxel[1]).arg(voxel[2])),
        qPrintable(readout));
    QVERIFY2(readout.contains(magnitude) && readout.contains(vL), qPrintable(readout));
    QVERIFY2(readout.contains("lambda2") && readout.contains("1/s^2"), qPrintable(readout));

    SliceView* axial = window_->sliceView(SliceOrientation::Axial);
    const Eigen::Vector3d before = window_->cursorLps();
    const QPointF centre(axial->width() / 2.0, axial->height() / 2.0);
    const auto wheel = [&](int delta, Qt::KeyboardModifiers modifiers) {
      QWheelEvent event(centre, axial->mapToGlobal(centre), QPoint(), QPoint(0, delta),
                        Qt::NoButton, modifiers, Qt::NoScrollPhase, false);
      QApplication::sendEvent(axial, &event);
    };
    wheel(120, Qt::NoModifier);
    const Eigen::Vector3d step = window_->cursorLps() - before;
    QVERIFY2(step.isApprox(axial->slice().pixelMm * axial->slice().awayLps(), 1e-9),
             "one notch forward: one voxel away from the viewer (towards S on an axial slice)");
    wheel(-120, Qt::NoModifier);
    QVERIFY(window_->cursorLps().isApprox(before, 1e-9));
    const Eigen::Vector3d underMouse =
        axial->slice().lpsAt(axial->slice().pixelOf(window_->cursorLps()).x(),
                             axial->slice().pixelOf(window_->cursorLps()).y());
    const QPointF cursorOnScreen = axial->widgetPointOf(underMouse);
    wheel(240, Qt::ControlModifier);
    QCOMPARE(axial->zoom(), 1.25 * 1.25);
    const QPointF cursorAfter = axial->widgetPointOf(underMouse);
    // The point under the mouse stays; the cursor, elsewhere, moves away from it.
    QVERIFY(QLineF(cursorAfter, centre).length() >=
            1.5 * QLineF(cursorOnScreen, centre).length() - 1.0);
    QTest::keyClick(window_.get(), Qt::Key_0, Qt::ControlModifier);
    QCOMPARE(axial->zoom(), 1.0);
    // Ctrl and a drag pan the 3D view too: what is at the target's depth follows the mouse.
    View3D* view = window_->view3d();
    const render::Camera unpanned = view->camera();
    const auto w = static_cast<float>(view->width()), h = static_cast<float>(view->height());
    const glm::vec2 targetBefore = unpanned.imagePointOf(unpanned.targetLps, w, h);
    const QPoint grab(view->width() / 2, view->height() / 2), drop = grab + QPoint(40, -20);
    QTest::mousePress(view, Qt::LeftButton, Qt::ControlModifier, grab);
    QMouseEvent pan(QEvent::MouseMove, drop, view->mapToGlobal(drop), Qt::NoButton, Qt::LeftButton,
                    Qt::ControlModifier);
    QApplication::sendEvent(view, &pan);
    QTest::mouseRelease(view, Qt::LeftButton, Qt::ControlModifier, drop);
    const glm::vec2 targetAfter = view->camera().imagePointOf(unpanned.targetLps, w, h);
    QVERIFY2(std::abs(targetAfter.x - targetBefore.x - 40.0f) < 1.0f &&
                 std::abs(targetAfter.y - targetBefore.y + 20.0f) < 1.0f,
             qPrintable(QString("%1, %2")
                            .arg(targetAfter.x - targetBefore.x)
                            .arg(targetAfter.y - targetBefore.y)));
    QCOMPARE(view->camera().eyeDirection, unpanned.eyeDirection);
    view->setCamera(unpanned);

    window_->timeSlider()->setFocus();
    const int frameBefore = window_->timeSlider()->value();
    QTest::keyClick(window_.get(), Qt::Key_Space);
    QVERIFY(window_->playAction()->isChecked());
    QCOMPARE(window_->playAction()->text(), QString("Pause"));
    QTRY_VERIFY_WITH_TIMEOUT(window_->timeSlider()->value() != frameBefore, 5000);
    QTest::keyClick(window_.get(), Qt::Key_Space);
    QVERIFY(!window_->playAction()->isChecked());
    QCOMPARE(window_->playAction()->text(), QString("Play"));
    window_->timeSlider()->setValue(frameBefore);
  }

  // Open shows the images at once, before any stage ran, on a study our writer did not write
  // (the pydicom writer of tests/integration/vendor_studies), and a run that fails leaves them
  // on screen with its reason.
  void anIndependentStudysImagesShowOnOpenAndStayWhenTheAnalysisFails() {
    const QString out = dir_.path() + "/independent";
    const QString writer =
        QString(FLOWLENS_SOURCE_DIR) + "/tests/integration/vendor_studies/make_vendor_study.py";
    QCOMPARE(std::system(("/usr/bin/python3 " + writer + " --style enhanced-standard --out " + out +
                          " --size 48x40x16 --frames 8 > /dev/null 2>&1")
                             .toUtf8()
                             .constData()),
             0);
    MainWindow reader;
    reader.resize(1280, 720);
    reader.show();
    QVERIFY(QTest::qWaitForWindowExposed(&reader));
    auto& c = reader.controller();
    QSignalSpy read(&c, &CaseController::imported);
    QElapsedTimer clock;
    clock.start();
    reader.openCase(out + "/dicom");
    QVERIFY(read.wait(60000));
    QVERIFY2(read.front().at(0).toBool(), qPrintable(read.front().at(1).toString()));
    qInfo("the images showed %lld ms after Open", static_cast<long long>(clock.elapsed()));
    QVERIFY(!c.correction());  // nothing has been analysed
    QVERIFY2(!reader.patientBanner().contains("being read"), qPrintable(reader.patientBanner()));
    const auto* banner = reader.findChild<QLabel*>("patientBanner");
    QTRY_VERIFY2(banner->width() >= banner->fontMetrics().horizontalAdvance(banner->text()),
                 "the whole banner is in sight, not the width of 'being read'");
    auto* quantity = reader.findChild<QComboBox*>("quantity");
    for (const QString name :
         {"magnitude", "v_L (cm/s)", "v_S (cm/s)", "|v| (cm/s)", "phase 1 (rad)"}) {
      const int index = quantity->findText(name);
      QVERIFY2(index >= 0, qPrintable(name));
      quantity->setCurrentIndex(index);
      for (auto o :
           {SliceOrientation::Sagittal, SliceOrientation::Coronal, SliceOrientation::Axial}) {
        const QImage shot = reader.sliceView(o)->grab().toImage();
        QVERIFY2(pixelsUnlike(shot, Qt::black) > shot.width() * shot.height() / 10,
                 qPrintable(name + " " + QString::fromStdString(sliceOrientationName(o))));
      }
    }
    quantity->setCurrentIndex(quantity->findText("v_S (cm/s)"));
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS"))
      reader.writeScreenshot(&reader, qEnvironmentVariable("FLOWLENS_GUI_SHOTS") + "/opened.png");
    // No vessel is this large: the segmentation fails, and the images stay with the reason.
    auto* smallest = qobject_cast<QDoubleSpinBox*>(
        reader.parameterPanel()->field("segmentation.min_vessel_volume_ml"));
    QVERIFY(smallest);
    smallest->setValue(1e5);
    QSignalSpy finished(&c, &CaseController::finished);
    reader.run();
    QVERIFY(finished.wait(120000));
    QCOMPARE(finished.front().at(0).toBool(), false);
    const QString reason = reader.findChild<QLabel*>("warnings")->text();
    QVERIFY2(reason.contains("the analysis stopped") && reason.contains("minimum volume"),
             qPrintable(reason));
    const QImage after = reader.sliceView(SliceOrientation::Sagittal)->grab().toImage();
    QVERIFY(pixelsUnlike(after, Qt::black) > after.width() * after.height() / 10);
    if (qEnvironmentVariableIsSet("FLOWLENS_GUI_SHOTS"))
      reader.writeScreenshot(&reader,
                             qEnvironmentVariable("FLOWLENS_GUI_SHOTS") + "/analysis_failed.png");
    // Opening a case with edited parameters keeps them and says so, with a way back to the
    // defaults.
    auto* kept = reader.findChild<QWidget*>("keptParameters");
    QVERIFY(kept && kept->isHidden());
    QSignalSpy readAgain(&c, &CaseController::imported);
    reader.openCase(out + "/dicom");
    QVERIFY(kept->isVisible());
    QCOMPARE(smallest->value(), 1e5);
    QVERIFY(readAgain.wait(60000));
    QTest::mouseClick(reader.findChild<QPushButton*>("resetParameters"), Qt::LeftButton);
    QCOMPARE(smallest->value(), pipeline::CaseParameters{}.segmentation.minVesselVolumeMl);
    QVERIFY(kept->isHidden());
  }

  void aParameterSetInThePanelIsUndoneAndRedone() {
    auto* seed =
        qobject_cast<QDoubleSpinBox*>(window_->parameterPanel()->field("vortices.seed_fraction"));
    const double before = seed->value();
    seed->setValue(before + 0.05);
    seed->setValue(before + 0.1);  // stepping on: one step
    auto* undo = window_->findChild<QAction*>("undo");
    QVERIFY(undo && undo->isEnabled());
    QCOMPARE(undo->text(), QString("&Undo set vortices.seed_fraction"));
    window_->undo();
    QCOMPARE(seed->value(), before);
    QCOMPARE(window_->session().parameters.vortices.seedFraction, before);
    window_->redo();
    QCOMPARE(seed->value(), before + 0.1);
    window_->undo();
    QCOMPARE(seed->value(), before);
  }

  void cancellingARunKeepsThePreviousResults() {
    auto& c = window_->controller();
    const auto before = c.analysis();
    const auto planes = window_->planes();
    QVERIFY(!planes.empty());
    const int track = window_->selectedTrack();
    const render::Camera camera = window_->view3d()->camera();
    auto* seed =
        qobject_cast<QDoubleSpinBox*>(window_->parameterPanel()->field("vortices.seed_fraction"));
    QVERIFY(seed);
    seed->setValue(0.4);
    QSignalSpy finished(&c, &CaseController::finished);
    // Cancel from the worker's first progress report: the run is surely on and not finished.
    const auto cancelling = connect(
        &c, &CaseController::progress, &c, [&c] { c.cancel(); }, Qt::DirectConnection);
    window_->run();
    QVERIFY(c.running());
    QVERIFY(finished.wait(60000));
    disconnect(cancelling);
    QCOMPARE(finished.front().at(0).toBool(), false);
    QVERIFY(finished.front().at(1).toString().contains("cancel"));
    QCOMPARE(c.analysis(), before);
    QVERIFY(window_->progressBar()->isHidden());
    // The review is as it was: its planes, the picked track and the camera.
    QCOMPARE(window_->planes().size(), planes.size());
    QCOMPARE(window_->planes().back().lumenContourMm, planes.back().lumenContourMm);
    QCOMPARE(window_->selectedTrack(), track);
    QCOMPARE(window_->view3d()->camera().distanceMm, camera.distanceMm);
    QCOMPARE(window_->view3d()->camera().eyeDirection, camera.eyeDirection);
    seed->setValue(0.3);  // the default again
  }

  void quittingDuringARunAsksFirst() {
    auto& c = window_->controller();
    auto* seed =
        qobject_cast<QDoubleSpinBox*>(window_->parameterPanel()->field("vortices.seed_fraction"));
    seed->setValue(0.4);  // a run with something to do
    QSignalSpy finished(&c, &CaseController::finished);
    window_->run();
    QVERIFY(c.running());
    // The question comes up; "Keep running" keeps the window and the run.
    QString asked;
    QTimer::singleShot(100, [&asked] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        asked = box->text();
        for (QAbstractButton* b : box->buttons())
          if (b->text() == "Keep running") b->click();
      }
    });
    QVERIFY(!window_->close());
    QVERIFY2(asked.contains("A run is on"), qPrintable(asked));
    QVERIFY(window_->isVisible());
    c.cancel();
    QVERIFY(finished.wait(60000));
    seed->setValue(0.3);
    // Without a run, it closes without asking (and shows again for the tests after this one).
    QVERIFY(window_->close());
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void aSavedSessionComesBack() {
    const QString file = dir_.path() + "/review.flowlens.json";
    window_->timeSlider()->setValue(6);
    window_->setCursorLps(window_->cursorLps() + Eigen::Vector3d(0, 5, -8));
    auto* quantity = window_->findChild<QComboBox*>("quantity");
    quantity->setCurrentIndex(quantity->findText("|v| (cm/s)"));
    auto* overlay = window_->findChild<QComboBox*>("overlay");
    overlay->setCurrentIndex(1);
    window_->sliceView(SliceOrientation::Axial)->setWindow(5.0, 77.0);  // each view its own
    window_->sliceView(SliceOrientation::Coronal)->setWindow(10.0, 90.0);
    const auto sagittalWindow = window_->sliceView(SliceOrientation::Sagittal)->window();
    ScatterPlot* plot = window_->scatterPlot();
    plot->setAxes(review::VoxelAttribute::Lambda2, review::VoxelAttribute::Speed);
    plot->brush(-1e12, 0.0, 0.0, 1e12);  // lambda2 <= 0 in frame 6
    const auto brushed = plot->degreeOfInterest().voxels;
    QVERIFY(!brushed.empty() && brushed.size() < plot->pointCount());
    // A found cut (half the scene's box, as Find could leave it) and one of the reader's.
    CutawayPanel* cuts = window_->cutawayPanel();
    const auto [low, high] = window_->view3d()->scene()->bounds();
    review::SessionCutaways found;
    found.found = review::SessionCutaways::Found{
        {Eigen::Vector3d(low.x, low.y, low.z), Eigen::Vector3d(high.x, high.y, high.z), 6},
        {{CutShape::Cuboid, {0, 0, 0}, {3, 6, 6}}}};
    found.automatic = true;
    cuts->restore(found);
    QVERIFY(cuts->automaticChoice()->isEnabled() && cuts->automaticChoice()->isChecked());
    cuts->addManual();
    const std::size_t cutsShown = window_->view3d()->cutaways().size();
    QCOMPARE(cutsShown, std::size_t{2});
    const review::ReviewSession saved = window_->session();
    QVERIFY(saved.brush.has_value());
    QVERIFY(saved.cutaways.found.has_value() && saved.cutaways.manual.size() == 1);
    // Saved under a name without the extension, it gets it (the Open dialog lists only those).
    QVERIFY(window_->writeSessionFile(dir_.path() + "/review"));
    QVERIFY(QFileInfo::exists(file));
    QVERIFY(saved.planes.size() >= 2);
    QVERIFY(!saved.planes.back().lumenContourMm.empty());
    // Change everything, then restore.
    while (!window_->planes().empty()) emit window_->planeFlow()->removeRequested(0);
    cuts->removeManual();
    cuts->clear();
    QVERIFY(window_->view3d()->cutaways().empty());
    window_->timeSlider()->setValue(2);
    window_->setCursorLps(Eigen::Vector3d(0, 0, 0));
    quantity->setCurrentIndex(0);
    overlay->setCurrentIndex(0);
    plot->brush(0.0, 0.0, 0.0, 0.0);
    window_->restoreSession(review::readSession(file.toStdString()));
    QCOMPARE(plot->degreeOfInterest().voxels, brushed);  // the selection, brushed again
    QCOMPARE(plot->degreeOfInterest().frame, std::size_t{6});
    QCOMPARE(window_->frame(), 6);
    QCOMPARE(window_->cursorLps(), saved.cursorLps);
    QCOMPARE(quantity->currentText(), QString("|v| (cm/s)"));
    QCOMPARE(overlay->currentIndex(), 1);
    QCOMPARE(window_->sliceView(SliceOrientation::Axial)->window(), std::make_pair(5.0, 77.0));
    QCOMPARE(window_->sliceView(SliceOrientation::Coronal)->window(), std::make_pair(10.0, 90.0));
    QCOMPARE(window_->sliceView(SliceOrientation::Sagittal)->window(), sagittalWindow);
    QCOMPARE(window_->sliceView(SliceOrientation::Coronal)->cursorLps(), saved.cursorLps);
    QCOMPARE(window_->planes().size(), saved.planes.size());
    QCOMPARE(window_->planes().back().lumenContourMm, saved.planes.back().lumenContourMm);
    QCOMPARE(window_->selectedPlane(), saved.selectedPlane);
    QCOMPARE(window_->planeFlow()->table()->rowCount(), static_cast<int>(saved.planes.size()));
    QCOMPARE(cuts->manualCutaways().size(), std::size_t{1});
    QCOMPARE(window_->view3d()->cutaways().size(), cutsShown);  // the found cut and the reader's
    QVERIFY(cuts->automaticChoice()->isChecked());
    const auto now = review::toJson(window_->session());
    QVERIFY2(now == review::toJson(saved), now.dump().c_str());
    QVERIFY(!window_->controller().running());  // the same case and results: nothing reruns
    quantity->setCurrentIndex(0);
    overlay->setCurrentIndex(0);
    cuts->removeManual();
    cuts->clear();
  }

  void theStudyBrowserListsWhatTheFolderHolds() {
    const QString folder = dir_.path() + "/browse";
    QCOMPARE(runCli("phantom --out " + folder + " --size 24x24x8 --frames 4 --quiet"), 0);
    // A foreign series beside the study (DCMTK's dcmodify on a copy of one file: a new series
    // UID, CT), which the study must ignore, saying why.
    const QString any = QDir(folder + "/dicom").entryInfoList(QDir::Files).value(0).filePath();
    const QString foreign = folder + "/dicom/foreign.dcm";
    QVERIFY(QFile::copy(any, foreign));
    QCOMPARE(
        std::system(("dcmodify -nb -m \"(0020,000e)=1.2.826.0.1.99.7\" -m \"(0008,0060)=CT\" " +
                     foreign.toStdString() + " > /dev/null 2>&1")
                        .c_str()),
        0);
    StudyBrowser browser;
    QSignalSpy scanned(&browser, &StudyBrowser::scanned);
    browser.scan(folder + "/dicom");
    QVERIFY(scanned.wait(60000));
    QVERIFY(browser.canOpen());
    QTreeWidget* list = browser.seriesList();
    int used = 0;
    for (int i = 0; i < list->topLevelItemCount(); ++i)
      if (list->topLevelItem(i)->text(0) == "used") ++used;
    QCOMPARE(used, 4);  // magnitude and three velocity series (Siemens conventions)
    QCOMPARE(list->topLevelItemCount(), 5);
    bool foreignNamed = false;
    for (int i = 0; i < list->topLevelItemCount(); ++i)
      if (list->topLevelItem(i)->text(0) == "ignored")
        foreignNamed = !list->topLevelItem(i)->text(7).isEmpty();
    QVERIFY2(foreignNamed, "the ignored series says why");
    QVERIFY(browser.summary()->text().contains("24 x 24 x 8 voxels"));
    QVERIFY(browser.summary()->text().contains("4 frames"));
    StudyBrowser empty;
    QSignalSpy emptyScanned(&empty, &StudyBrowser::scanned);
    empty.scan(dir_.path() + "/no-such-folder");
    QVERIFY(emptyScanned.wait(60000));
    QVERIFY(!empty.canOpen());
    QVERIFY(empty.summary()->text().contains("No 4D flow study"));
  }

  // Last: a double click opens another case in the window.
  void aCohortFolderShowsItsTableAndTestsAndOpensACase() {
    const QString cohort = dir_.path() + "/cohort";
    QString manifest = "case_id,path,group\n";
    for (int i = 1; i <= 4; ++i) {
      const QString id = (i % 2 ? "slow" : "fast") + QString::number(i);
      QCOMPARE(runCli("phantom --out " + dir_.path() + "/" + id +
                      " --size 56x64x18 --spacing 2.5x2.5x2.5 --frames 8 --quiet --seed " +
                      QString::number(i) + " --peak-velocity " + (i % 2 ? "90" : "130")),
               0);
      manifest += id + "," + dir_.path() + "/" + id + "/dicom," + (i % 2 ? "slow" : "fast") + "\n";
    }
    QFile m(dir_.path() + "/manifest.csv");
    QVERIFY(m.open(QIODevice::WriteOnly));
    m.write(manifest.toUtf8());
    m.close();
    QCOMPARE(runCli("cohort " + m.fileName() + " --out " + cohort + " --jobs 2 --no-cache --quiet"),
             0);
    QVERIFY(!window_->openCohort(dir_.path()));  // not a cohort folder: refused
    CohortView* view = window_->openCohort(cohort);
    QVERIFY(view);
    QCOMPARE(view->table()->rowCount(), 4);
    QCOMPARE(view->table()->horizontalHeaderItem(0)->text(), QString("case_id"));
    view->metricChoice()->setCurrentText("peak_velocity_cm_per_s");
    const auto series = view->chart()->series();
    QCOMPARE(series.size(), 1);
    QCOMPARE(static_cast<QBoxPlotSeries*>(series.front())->count(), 2);  // a box per group
    QVERIFY2(view->tests().startsWith("slow vs fast: Welch p "), qPrintable(view->tests()));
    // A double click on a row opens that case's result.
    QSignalSpy requested(view, &CohortView::openCaseRequested);
    emit view->table()->cellDoubleClicked(2, 0);
    QCOMPARE(requested.size(), 1);
    QCOMPARE(window_->controller().input(), cohort + "/cases/slow3");
    view->close();
  }

  void cleanupTestCase() { window_.reset(); }
};

int main(int argc, char** argv) {
  flowlens::workstation::View3D::requestOpenGlFormat();
  // The user's settings and stage cache stay out of it.
  QTemporaryDir home;
  qputenv("XDG_CACHE_HOME", (home.path() + "/cache").toUtf8());
  qputenv("XDG_CONFIG_HOME", (home.path() + "/config").toUtf8());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FlowLens-tests");
  WorkstationTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "WorkstationTest.moc"
