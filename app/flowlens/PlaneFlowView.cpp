#include "PlaneFlowView.h"

#include <QChart>
#include <QChartView>
#include <QLabel>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>

#include "ChartSupport.h"
#include "flowlens/pipeline/PlaneFlow.h"

namespace flowlens::workstation {

PlaneFlowView::PlaneFlowView(QWidget* parent) : QWidget(parent) {
  chart_ = new QChart;
  chart_->legend()->hide();
  chart_->setMargins(QMargins(2, 2, 2, 2));
  rate_ = new QLineSeries;
  rate_->setName("flow rate (ml/s)");
  rate_->setPointsVisible(true);
  marker_ = newTimeMarker();
  chart_->addSeries(rate_);
  chart_->addSeries(marker_);
  time_ = new QValueAxis;
  time_->setTitleText("trigger time (ms)");
  rateAxis_ = new QValueAxis;
  rateAxis_->setTitleText("flow rate (ml/s)");
  chart_->addAxis(time_, Qt::AlignBottom);
  chart_->addAxis(rateAxis_, Qt::AlignLeft);
  for (auto* s : {rate_, marker_}) {
    s->attachAxis(time_);
    s->attachAxis(rateAxis_);
  }
  connect(rate_, &QLineSeries::hovered, this, [this](const QPointF& point, bool state) {
    if (state && !timesMs_.empty()) emit frameHovered(nearestFrame(timesMs_, point.x()));
  });
  auto* view = new QChartView(chart_);
  view->setRenderHint(QPainter::Antialiasing);
  numbers_ = new QLabel;
  numbers_->setObjectName("planeNumbers");
  numbers_->setWordWrap(true);
  numbers_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(view, 1);
  layout->addWidget(numbers_);
  clear();
}

void PlaneFlowView::clear() {
  rate_->clear();
  marker_->clear();
  timesMs_.clear();
  numbers_->setToolTip({});
  numbers_->setText(
      "No measurement plane: drag with the right mouse button across a vessel in a slice view. "
      "The plane stands on that slice along the line, and forward is the way the net flow goes.");
}

void PlaneFlowView::setFlow(const pipeline::MeasurementPlaneParameters& plane,
                            const analysis::FlowThroughPlane& flow,
                            const std::vector<double>& triggerTimesMs) {
  rate_->clear();
  timesMs_ = triggerTimesMs;
  double low = 0.0, high = 0.0;
  for (std::size_t f = 0; f < timesMs_.size() && f < flow.flowRateMlS.size(); ++f) {
    rate_->append(timesMs_[f], flow.flowRateMlS[f]);
    low = std::min(low, flow.flowRateMlS[f]);
    high = std::max(high, flow.flowRateMlS[f]);
  }
  if (timesMs_.empty()) return;
  time_->setRange(timesMs_.front(), std::max(timesMs_.back(), timesMs_.front() + 1.0));
  const double margin = 0.05 * std::max(high - low, 1.0);
  rateAxis_->setRange(low - margin, high + margin);
  numbers_->setText(
      QString("stroke volume %1 ml · forward %2 ml · backward %3 ml · "
              "regurgitant fraction %4 % · peak flow %5 ml/s · peak velocity %6 cm/s%7")
          .arg(flow.strokeVolumeMl, 0, 'f', 1)
          .arg(flow.forwardVolumeMl, 0, 'f', 1)
          .arg(flow.backwardVolumeMl, 0, 'f', 1)
          .arg(100.0 * flow.regurgitantFraction, 0, 'f', 1)
          .arg(flow.peakFlowRateMlS, 0, 'f', 1)
          .arg(flow.peakThroughPlaneVelocityCmS, 0, 'f', 1)
          .arg(flow.netFlowNearZero()
                   ? "\nwarning: " + QString::fromStdString(pipeline::planeFlowWarning(flow))
                   : QString()));
  // Where the plane is, and how to measure the same plane with the CLI (rounded).
  const auto& c = plane.centreLpsMm;
  const auto& n = plane.normalLps;
  numbers_->setToolTip(QString("plane: centre L %1, P %2, S %3 mm, normal (%4, %5, %6) LPS, "
                               "radius %7 mm\nthe same with the CLI: process --plane "
                               "%1,%2,%3,%4,%5,%6,%7")
                           .arg(c.x(), 0, 'f', 2)
                           .arg(c.y(), 0, 'f', 2)
                           .arg(c.z(), 0, 'f', 2)
                           .arg(n.x(), 0, 'f', 4)
                           .arg(n.y(), 0, 'f', 4)
                           .arg(n.z(), 0, 'f', 4)
                           .arg(plane.radiusMm, 0, 'f', 2));
}

void PlaneFlowView::setFrame(int frame) {
  placeTimeMarker(*marker_, timesMs_, frame, rateAxis_->min(), rateAxis_->max());
}

QString PlaneFlowView::summary() const { return numbers_->text(); }

}  // namespace flowlens::workstation
