// The workstation's responsiveness (issue 13), under Xvfb on llvmpipe: how long the GUI thread
// is blocked while a run goes on (a 10 ms timer's largest gap), Open to the first slice image,
// and the 3D view at 1024 x 768: the opaque frame time (while the camera moves), and at rest the
// time smart transparency's image takes to arrive from the background renderer after a camera
// change, with the GUI thread's largest block meanwhile. It prints figures; it asserts nothing.
// Usage: xvfb-run -a -s "-screen 0 1600x1000x24" gui_responsiveness DICOM-DIR

#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <cstdio>

#include "CaseController.h"
#include "MainWindow.h"
#include "View3D.h"

using namespace flowlens::workstation;

namespace {

double millisecondsOf(const QElapsedTimer& t) {
  return static_cast<double>(t.nsecsElapsed()) / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: gui_responsiveness DICOM-DIR (under xvfb-run)\n");
    return 2;
  }
  View3D::requestOpenGlFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FlowLens-bench");
  MainWindow window;
  window.resize(1366, 900);
  window.show();
  QApplication::processEvents();

  // The GUI thread's heartbeat: the largest gap between ticks of a 10 ms timer.
  QElapsedTimer beat;
  double largestGapMs = 0.0;
  QTimer heart;
  heart.setInterval(10);
  QObject::connect(&heart, &QTimer::timeout, [&] {
    largestGapMs = std::max(largestGapMs, millisecondsOf(beat));
    beat.restart();
  });

  QElapsedTimer clock;
  clock.start();
  double firstImageMs = -1.0;
  QObject::connect(&window.controller(), &CaseController::stageFinished, [&](int stage) {
    if (stage == 0 && firstImageMs < 0) {
      QApplication::processEvents();  // the slices repaint with the corrected study
      firstImageMs = millisecondsOf(clock);
    }
  });
  // The run's own blocks end when its last stage is in; the first smart frame at rest that
  // follows is counted apart.
  double largestGapInRunMs = 0.0;
  // The count starts again here, not when the wait below returns: the frame the results
  // bring is drawn before that, and belongs to the figure after the run.
  QObject::connect(&window.controller(), &CaseController::finished, [&] {
    largestGapInRunMs = std::max(largestGapMs, millisecondsOf(beat));
    largestGapMs = 0.0;
    beat.restart();
  });
  QSignalSpy finished(&window.controller(), &CaseController::finished);
  beat.start();
  heart.start();
  window.openCase(argv[1]);
  window.run();
  finished.wait(600000);
  const double runMs = millisecondsOf(clock);
  QTest::qWait(3000);  // the 3D view returns to smart transparency
  heart.stop();
  const double largestGapAfterMs = largestGapMs;

  // The same view in a window of its own at exactly 1024 x 768, on the run's results.
  View3D standalone;
  View3D* view = &standalone;
  view->resize(1024, 768);
  view->show();
  view->setResults(window.controller().correction(), window.controller().segmentation(),
                   window.controller().analysis());
  view->setFrame(window.frame());
  QApplication::processEvents();
  const double opaqueMs = [&] {
    view->setStyle(flowlens::render::DisplayStyle::Phong);
    view->grabFramebuffer();  // warm-up
    QElapsedTimer t;
    t.start();
    const int frames = 5;
    for (int i = 0; i < frames; ++i) view->grabFramebuffer();
    return millisecondsOf(t) / frames;
  }();
  view->setStyle(flowlens::render::DisplayStyle::Smart);
  view->grabCurrentFrame();  // warm-up
  const int turns = 5;
  double smartMs = 0.0;
  largestGapMs = 0.0;
  beat.restart();
  heart.start();
  for (int i = 0; i < turns; ++i) {
    flowlens::render::Camera turned = view->camera();
    turned.orbit(5.0f, 0.0f);
    QElapsedTimer t;
    t.start();
    view->setCamera(turned);
    view->grabCurrentFrame();
    smartMs += millisecondsOf(t) / turns;
  }
  heart.stop();
  const double largestGapSmartMs = largestGapMs;

  std::printf("workstation responsiveness (%s)\n", qPrintable(view->glDescription()));
  std::printf("| measure | figure | goal |\n|---|---|---|\n");
  std::printf("| Open to the first slice image | %.0f ms | < 5000 ms |\n", firstImageMs);
  std::printf("| whole run (import to analysis) | %.0f ms | |\n", runMs);
  std::printf("| largest GUI-thread block while the stages ran | %.0f ms | < 100 ms |\n",
              largestGapInRunMs);
  std::printf(
      "| largest GUI-thread block in the 3 s after (first smart frame) | %.0f ms | < 100 ms |\n",
      largestGapAfterMs);
  std::printf(
      "| 3D frame, opaque (camera moving), 1024 x 768 | %.0f ms (%.1f frames/s) | > 10 frames/s "
      "|\n",
      opaqueMs, 1000.0 / opaqueMs);
  std::printf(
      "| 3D, smart transparency (at rest): camera change to its image, 1024 x 768 | %.0f ms | |\n",
      smartMs);
  std::printf("| largest GUI-thread block meanwhile | %.0f ms | < 100 ms |\n", largestGapSmartMs);
  return finished.isEmpty() || !finished.front().at(0).toBool() ? 1 : 0;
}
