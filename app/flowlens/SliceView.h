#pragma once
// One slice view in patient orientation (core/PatientSlice.h): a quantity of the current frame
// in grey or a diverging colour map with its colour bar in units, the vessel contour, the
// cursor, the patient directions at the edges and a scale bar in mm. A click moves the cursor;
// the wheel moves it to the next or previous slice; Ctrl and the wheel zoom about the mouse,
// Ctrl and a drag pan; a drag with the right button draws a line across a vessel, which places
// a measurement plane standing on the slice along that line (pipeline/PlaneFlow.h). Each plane's
// chord shows, in its colour, in every slice it crosses; the selected plane's has a handle at
// each end: dragging one turns the plane about its centre and the slice's normal (it tilts in
// one view, turns in another).

#include <Eigen/Dense>
#include <QImage>
#include <QWidget>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "flowlens/core/PatientSlice.h"
#include "flowlens/pipeline/PlaneFlow.h"
#include "flowlens/pipeline/StageResults.h"
#include "flowlens/review/DegreeOfInterest.h"
#include "flowlens/review/SliceQuantity.h"

namespace flowlens::workstation {

using review::SliceQuantity;
QString quantityName(SliceQuantity q);  // review::sliceQuantityName, e.g. "|v| (cm/s)"

// The corrected velocity over the image, in the vessel: in-plane arrows (one lattice cell long
// at the cycle's peak speed, rounded up), or the through-plane component in colour (blue towards
// the viewer, red away, saturated at the VENC).
enum class VelocityOverlay { None, Arrows, ThroughPlane };
QString overlayName(VelocityOverlay overlay);

class SliceView : public QWidget {
  Q_OBJECT
 public:
  explicit SliceView(SliceOrientation orientation, QWidget* parent = nullptr);

  // The study as imported, shown until the correction's study replaces it.
  void setImported(std::shared_ptr<const FlowSeries> imported);
  void setResults(std::shared_ptr<const pipeline::CorrectionResult> correction,
                  std::shared_ptr<const pipeline::SegmentationResult> segmentation,
                  std::shared_ptr<const pipeline::AnalysisResult> analysis);
  void setFrame(int frame);
  void setCursorLps(const Eigen::Vector3d& lps);
  void setQuantity(SliceQuantity quantity);
  void setOverlay(VelocityOverlay overlay);
  const std::vector<QLineF>& arrows() const {  // in slice pixels
    ensureBuilt();
    return arrows_;
  }
  // The grey window (low, high) in the quantity's unit; the diverging maps use +-high. Each
  // view has its own; the window links them when the reader asks (windowDragged).
  void setWindow(double low, double high);
  void resetWindow();  // back to the cycle's 1st-99th percentiles
  std::pair<double, double> window() const {
    ensureBuilt();
    return {low_, high_};
  }
  // The quantity is drawn in the diverging colours (a signed one without the through-plane
  // overlay, which then has them), else in grey.
  bool quantityInColour() const {
    ensureBuilt();
    return diverging_;
  }
  // The degree-of-interest voxels light up (magenta) in the frame they belong to.
  void setHighlight(const review::DegreeOfInterest& doi);
  std::size_t highlightedPixels() const {
    ensureBuilt();
    return highlightedPixels_;
  }
  // The measurement planes, each drawn where its disk crosses this slice; `selected` (-1: none)
  // gets the handles.
  void setPlanes(const std::vector<pipeline::MeasurementPlaneParameters>& planes, int selected);
  // Whether the selected plane (else any plane) crosses this slice.
  bool showsPlane() const {
    ensureBuilt();
    return selectedChord_.has_value() || !planeChords_.empty();
  }
  // The selected plane's chord ends, where its handles are (LPS mm).
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> selectedChord() const {
    ensureBuilt();
    return selectedChord_;
  }
  const PatientSlice& slice() const {
    ensureBuilt();
    return slice_;
  }

  // Zoom (1: the slice fits the view) and pan (widget pixels) of the picture.
  double zoom() const { return zoom_; }
  void setZoom(double zoom, const QPointF& aboutWidgetPoint);
  void resetView();  // fitted again, unpanned

  SliceOrientation orientation() const { return orientation_; }
  const Eigen::Vector3d& cursorLps() const { return cursor_; }
  SliceQuantity quantity() const { return quantity_; }
  int frame() const { return frame_; }
  // Where on the widget a patient position is drawn (for tests and overlays).
  QPointF widgetPointOf(const Eigen::Vector3d& lps) const;
  // Pixels of the current slice inside the vessel mask (0 without a segmentation).
  std::size_t contourPixels() const {
    ensureBuilt();
    return contourPixels_;
  }

 signals:
  void cursorPicked(const Eigen::Vector3d& lps);
  // A line drawn across the slice (right-button drag), ends in LPS mm.
  void lineDrawn(const Eigen::Vector3d& fromLps, const Eigen::Vector3d& toLps);
  // Window and level dragged with the middle button (or Shift and the left one): right widens
  // the window, up raises the level.
  void windowDragged(double low, double high);
  // A right click that drew no line: the menu of this view's window (presets) at `globalPos`.
  void windowMenuRequested(const QPoint& globalPos);
  // The selected plane's handle dragged from `fromLps` to `toLps` (LPS mm, in this slice): the
  // plane turns about its centre and `axisLps`, this slice's normal.
  void planeHandleDragged(int plane, const Eigen::Vector3d& axisLps, const Eigen::Vector3d& fromLps,
                          const Eigen::Vector3d& toLps);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  QSize sizeHint() const override { return {320, 320}; }

 private:
  // The slice image for the current frame, quantity and cursor is built once, when it is next
  // drawn or asked about, however many settings changed before (a stage's results change
  // four of them at once).
  void rebuild();
  void build();
  void ensureBuilt() const;
  bool dirty_ = true;
  // The slice's drawing transform: slice pixels to widget pixels (uniform scale, centred).
  QTransform sliceToWidget() const;
  Eigen::Vector3d lpsAtWidget(const QPointF& point) const;
  bool onPlaneHandle(const QPointF& widgetPoint) const;  // the selected plane's handles
  void updatePlaneChords();
  // The corrected study once there is one, else the imported one (null: no case).
  std::shared_ptr<const FlowSeries> study() const;
  review::SliceSources sources() const;
  std::pair<double, double> cycleWindow() const;  // review::defaultWindow, kept per study

  SliceOrientation orientation_;
  SliceQuantity quantity_ = SliceQuantity::Magnitude;
  int frame_ = 0;
  Eigen::Vector3d cursor_ = Eigen::Vector3d::Zero();
  std::shared_ptr<const FlowSeries> imported_;
  std::shared_ptr<const pipeline::CorrectionResult> correction_;
  std::shared_ptr<const pipeline::SegmentationResult> segmentation_;
  std::shared_ptr<const pipeline::AnalysisResult> analysis_;
  PatientSlice slice_;
  QImage image_;
  std::vector<QLineF> contour_;  // in slice pixels
  std::size_t contourPixels_ = 0;
  double low_ = 0.0, high_ = 1.0;  // the colour bar's range, in the quantity's unit
  bool diverging_ = false;         // the quantity in the diverging map (else grey)
  bool signed_ = false;            // the quantity is signed: its window is +-high
  bool windowValid_ = false;
  review::DegreeOfInterest highlight_;
  std::size_t highlightedPixels_ = 0;
  std::vector<pipeline::MeasurementPlaneParameters> planes_;
  int selectedPlane_ = -1;
  struct Chord {
    int plane;
    Eigen::Vector3d from, to;  // LPS mm
  };
  std::vector<Chord> planeChords_;
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> selectedChord_;
  std::optional<QLineF> drawing_;  // the line being drawn, widget pixels
  // The selected plane's handle being dragged: where the drag started and is (widget pixels).
  std::optional<QLineF> turning_;
  VelocityOverlay overlay_ = VelocityOverlay::None;
  std::vector<QLineF> arrows_;  // shafts, in slice pixels
  double cyclePeakSpeedCmS() const;
  double arrowCellMm_ = 0.0, arrowScaleCmS_ = 100.0, vencCmS_ = 0.0;
  double zoom_ = 1.0;
  QPointF pan_;
  std::optional<QPointF> panning_;    // where the pan drag is, widget pixels
  std::optional<QPointF> windowing_;  // where the window drag is, widget pixels  // low_ and high_
                                      // are for the current results and quantity
};

}  // namespace flowlens::workstation
