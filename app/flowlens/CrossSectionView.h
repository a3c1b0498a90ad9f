#pragma once
// The selected measurement plane seen face on (review/CrossSection.h): the reformatted slice of
// the through-plane velocity (red forward, blue backward, saturated at the VENC) or of the
// magnitude, the plane's disk, its lumen contour with a handle on each point, the patient
// directions at the edges and a scale bar in mm. Dragging a handle moves that point of the
// contour (one edit when the button is released); Ctrl and the wheel zoom.

#include <Eigen/Dense>
#include <QImage>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/review/CrossSection.h"

QT_BEGIN_NAMESPACE
class QComboBox;
class QPushButton;
QT_END_NAMESPACE

namespace flowlens::workstation {

class CrossSectionView : public QWidget {
  Q_OBJECT
 public:
  explicit CrossSectionView(QWidget* parent = nullptr);

  void setStudy(std::shared_ptr<const FlowSeries> study);
  // The plane shown (nullopt: none) and its index among the review's planes.
  void setPlane(const std::optional<pipeline::MeasurementPlaneParameters>& plane, int index);
  void setFrame(int frame);
  bool showsVelocity() const;  // else the magnitude
  void setShowsVelocity(bool velocity);

  // The contour as drawn (in-plane mm) and where a point of the plane is on the widget.
  const std::vector<Eigen::Vector2d>& contour() const { return contour_; }
  QPointF widgetPointOf(const Eigen::Vector2d& inPlaneMm) const;
  const QImage& image() const { return image_; }

 signals:
  // A contour point dragged to a new place: the plane's new contour.
  void contourEdited(int index, const std::vector<Eigen::Vector2d>& contourMm);
  // "Outline the lumen": the contour found again from the segmentation.
  void outlineRequested(int index);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  QSize sizeHint() const override { return {300, 300}; }

 private:
  void rebuild();
  QRectF imageRect() const;  // where the grid's square is drawn, widget pixels
  Eigen::Vector2d inPlaneAt(const QPointF& widgetPoint) const;

  std::shared_ptr<const FlowSeries> study_;
  std::optional<pipeline::MeasurementPlaneParameters> plane_;
  int index_ = -1;
  int frame_ = 0;
  review::CrossSectionGrid grid_;
  QImage image_;
  double vencCmS_ = 100.0;
  std::vector<Eigen::Vector2d> contour_;
  int dragged_ = -1;  // the contour point being dragged
  double zoom_ = 1.0;
  QComboBox* quantity_ = nullptr;
  QPushButton* outline_ = nullptr;
};

}  // namespace flowlens::workstation
