#include "ScatterPlot.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace flowlens::workstation {
namespace {

using review::VoxelAttribute;

constexpr VoxelAttribute kAttributes[] = {
    VoxelAttribute::Lambda2, VoxelAttribute::ResidualVorticity, VoxelAttribute::Speed,
    VoxelAttribute::VorticityMagnitude, VoxelAttribute::Pcmra};

std::pair<double, double> range(const std::vector<float>& v) {
  if (v.empty()) return {0.0, 1.0};
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return {*lo, *hi > *lo ? double(*hi) : *lo + 1.0};
}

}  // namespace

ScatterPlot::ScatterPlot(QWidget* parent) : QWidget(parent) {
  setObjectName("scatterplot");
  setMinimumSize(240, 200);
  auto* layout = new QVBoxLayout(this);
  auto* choices = new QHBoxLayout;
  xChoice_ = new QComboBox;
  yChoice_ = new QComboBox;
  for (auto a : kAttributes) {
    xChoice_->addItem(QString::fromStdString(review::attributeName(a)), static_cast<int>(a));
    yChoice_->addItem(QString::fromStdString(review::attributeName(a)), static_cast<int>(a));
  }
  yChoice_->setCurrentIndex(2);  // lambda2 against |v|
  xChoice_->setToolTip("horizontal axis");
  yChoice_->setToolTip("vertical axis");
  choices->addWidget(xChoice_);
  choices->addWidget(yChoice_);
  choices->addStretch();
  layout->addLayout(choices);
  layout->addStretch();
  for (auto* c : {xChoice_, yChoice_})
    connect(c, &QComboBox::currentIndexChanged, this, &ScatterPlot::refresh);
}

void ScatterPlot::setResults(std::shared_ptr<const pipeline::CorrectionResult> correction,
                             std::shared_ptr<const pipeline::SegmentationResult> segmentation,
                             std::shared_ptr<const pipeline::AnalysisResult> analysis) {
  correction_ = std::move(correction);
  segmentation_ = std::move(segmentation);
  analysis_ = std::move(analysis);
  refresh();
}

void ScatterPlot::setFrame(int frame) {
  frame_ = frame;
  refresh();
}

void ScatterPlot::setAxes(VoxelAttribute x, VoxelAttribute y) {
  xChoice_->setCurrentIndex(xChoice_->findData(static_cast<int>(x)));
  yChoice_->setCurrentIndex(yChoice_->findData(static_cast<int>(y)));
}

void ScatterPlot::refresh() {
  voxels_.clear();
  x_.clear();
  y_.clear();
  if (correction_ && segmentation_ && analysis_ &&
      frame_ < static_cast<int>(correction_->series->frameCount())) {
    voxels_ = review::vesselVoxels(*segmentation_);
    const auto f = static_cast<std::size_t>(frame_);
    x_ = review::voxelAttribute(*correction_, *segmentation_, *analysis_,
                                static_cast<VoxelAttribute>(xChoice_->currentData().toInt()), f,
                                voxels_);
    y_ = review::voxelAttribute(*correction_, *segmentation_, *analysis_,
                                static_cast<VoxelAttribute>(yChoice_->currentData().toInt()), f,
                                voxels_);
    if (x_.size() != voxels_.size() || y_.size() != voxels_.size()) voxels_.clear();
  }
  std::tie(xLow_, xHigh_) = range(x_);
  std::tie(yLow_, yHigh_) = range(y_);
  update();
}

QRectF ScatterPlot::plotArea() const { return QRectF(50, 40, width() - 60, height() - 70); }

QPointF ScatterPlot::widgetPointOf(double x, double y) const {
  const QRectF a = plotArea();
  return {a.left() + (x - xLow_) / (xHigh_ - xLow_) * a.width(),
          a.bottom() - (y - yLow_) / (yHigh_ - yLow_) * a.height()};
}

QPointF ScatterPlot::dataOf(const QPointF& p) const {
  const QRectF a = plotArea();
  return {xLow_ + (p.x() - a.left()) / a.width() * (xHigh_ - xLow_),
          yLow_ + (a.bottom() - p.y()) / a.height() * (yHigh_ - yLow_)};
}

void ScatterPlot::brush(double xLow, double xHigh, double yLow, double yHigh) {
  doi_ =
      review::brushBox(static_cast<std::size_t>(frame_), voxels_, x_, y_, xLow, xHigh, yLow, yHigh);
  lastBrush_ = review::BrushedBox{static_cast<std::size_t>(frame_),
                                  static_cast<VoxelAttribute>(xChoice_->currentData().toInt()),
                                  static_cast<VoxelAttribute>(yChoice_->currentData().toInt()),
                                  xLow,
                                  xHigh,
                                  yLow,
                                  yHigh};
  update();
  emit brushed(doi_);
}

void ScatterPlot::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::white);
  const QRectF a = plotArea();
  painter.setPen(Qt::black);
  painter.drawRect(a);
  painter.drawText(QRectF(a.left(), a.bottom() + 4, a.width(), 20), Qt::AlignCenter,
                   xChoice_->currentText());
  painter.save();
  painter.translate(12, a.center().y());
  painter.rotate(-90);
  painter.drawText(QRectF(-a.height() / 2, -10, a.height(), 20), Qt::AlignCenter,
                   yChoice_->currentText());
  painter.restore();
  painter.drawText(QRectF(a.left(), a.bottom() + 4, 60, 20), Qt::AlignLeft,
                   QString::number(xLow_, 'g', 3));
  painter.drawText(QRectF(a.right() - 60, a.bottom() + 4, 60, 20), Qt::AlignRight,
                   QString::number(xHigh_, 'g', 3));
  painter.drawText(QRectF(a.left() - 48, a.top() - 2, 46, 20), Qt::AlignRight,
                   QString::number(yHigh_, 'g', 3));
  painter.drawText(QRectF(a.left() - 48, a.bottom() - 16, 46, 20), Qt::AlignRight,
                   QString::number(yLow_, 'g', 3));
  const bool current = doi_.frame == static_cast<std::size_t>(frame_);
  std::size_t d = 0;
  for (std::size_t i = 0; i < voxels_.size(); ++i) {
    while (current && d < doi_.voxels.size() && doi_.voxels[d] < voxels_[i]) ++d;
    const bool chosen = current && d < doi_.voxels.size() && doi_.voxels[d] == voxels_[i];
    painter.setPen(chosen ? QColor(220, 0, 160) : QColor(40, 80, 160, 90));
    painter.drawPoint(widgetPointOf(x_[i], y_[i]));
  }
  if (dragging_) {
    painter.setPen(QPen(QColor(220, 0, 160), 1, Qt::DashLine));
    painter.drawRect(QRectF(dragStart_, dragNow_).normalized());
  }
  painter.setPen(Qt::darkGray);
  painter.drawText(QRectF(a.left(), 20, a.width(), 18), Qt::AlignRight,
                   QString("%1 vessel voxels, %2 brushed (frame %3)")
                       .arg(voxels_.size())
                       .arg(current ? doi_.voxels.size() : 0)
                       .arg(frame_));
}

void ScatterPlot::mousePressEvent(QMouseEvent* event) {
  dragStart_ = dragNow_ = event->position();
  dragging_ = true;
}

void ScatterPlot::mouseMoveEvent(QMouseEvent* event) {
  dragNow_ = event->position();
  update();
}

void ScatterPlot::mouseReleaseEvent(QMouseEvent* event) {
  dragging_ = false;
  dragNow_ = event->position();
  const QPointF a = dataOf(dragStart_), b = dataOf(dragNow_);
  brush(std::min(a.x(), b.x()), std::max(a.x(), b.x()), std::min(a.y(), b.y()),
        std::max(a.y(), b.y()));
}

}  // namespace flowlens::workstation
