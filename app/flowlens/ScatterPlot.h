#pragma once
// A scatterplot of two per-voxel attributes over the vessel's voxels of the current frame.
// Dragging a box brushes the voxels inside it: they become the degree-of-interest set
// (review/DegreeOfInterest.h), which the slice views light up.

#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "flowlens/review/DegreeOfInterest.h"

class QComboBox;

namespace flowlens::workstation {

class ScatterPlot : public QWidget {
  Q_OBJECT
 public:
  explicit ScatterPlot(QWidget* parent = nullptr);

  void setResults(std::shared_ptr<const pipeline::CorrectionResult> correction,
                  std::shared_ptr<const pipeline::SegmentationResult> segmentation,
                  std::shared_ptr<const pipeline::AnalysisResult> analysis);
  void setFrame(int frame);
  void setAxes(review::VoxelAttribute x, review::VoxelAttribute y);
  // Brushes the box given in the attributes' units (what a mouse drag does).
  void brush(double xLow, double xHigh, double yLow, double yHigh);
  // Where a data point is drawn on the widget (for tests).
  QPointF widgetPointOf(double x, double y) const;
  const review::DegreeOfInterest& degreeOfInterest() const { return doi_; }
  // How the current set was brushed (for sessions); none before the first brush.
  const std::optional<review::BrushedBox>& lastBrush() const { return lastBrush_; }
  std::size_t pointCount() const { return voxels_.size(); }

 signals:
  void brushed(const review::DegreeOfInterest& doi);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  void refresh();  // the points of the current frame and axes
  QRectF plotArea() const;
  QPointF dataOf(const QPointF& widget) const;

  QComboBox* xChoice_ = nullptr;
  QComboBox* yChoice_ = nullptr;
  std::shared_ptr<const pipeline::CorrectionResult> correction_;
  std::shared_ptr<const pipeline::SegmentationResult> segmentation_;
  std::shared_ptr<const pipeline::AnalysisResult> analysis_;
  int frame_ = 0;
  std::vector<std::uint32_t> voxels_;
  std::vector<float> x_, y_;
  double xLow_ = 0, xHigh_ = 1, yLow_ = 0, yHigh_ = 1;
  review::DegreeOfInterest doi_;
  std::optional<review::BrushedBox> lastBrush_;
  QPointF dragStart_, dragNow_;
  bool dragging_ = false;
};

}  // namespace flowlens::workstation
