#include "CurvesView.h"

#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "ChartSupport.h"

namespace flowlens::workstation {

CurvesView::CurvesView(QWidget* parent) : QWidget(parent) {
  chart_ = new QChart;
  chart_->legend()->setAlignment(Qt::AlignBottom);
  energy_ = new QLineSeries;
  energy_->setName("kinetic energy (mJ)");
  volume_ = new QLineSeries;
  volume_->setName("vortex volume (ml)");
  marker_ = newTimeMarker();
  for (auto* s : {energy_, volume_, marker_}) chart_->addSeries(s);
  time_ = new QValueAxis;
  time_->setTitleText("trigger time (ms)");
  energyAxis_ = new QValueAxis;
  energyAxis_->setTitleText("mJ");
  volumeAxis_ = new QValueAxis;
  volumeAxis_->setTitleText("ml");
  chart_->addAxis(time_, Qt::AlignBottom);
  chart_->addAxis(energyAxis_, Qt::AlignLeft);
  chart_->addAxis(volumeAxis_, Qt::AlignRight);
  for (auto* s : {energy_, marker_}) {
    s->attachAxis(time_);
    s->attachAxis(energyAxis_);
  }
  volume_->attachAxis(time_);
  volume_->attachAxis(volumeAxis_);
  for (auto* s : {energy_, volume_}) connect(s, &QLineSeries::hovered, this, &CurvesView::hovered);
  view_ = new QChartView(chart_);
  view_->setRenderHint(QPainter::Antialiasing);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
}

void CurvesView::setResults(std::shared_ptr<const pipeline::CorrectionResult> correction,
                            std::shared_ptr<const pipeline::AnalysisResult> analysis) {
  energy_->clear();
  volume_->clear();
  timesMs_.clear();
  if (!correction || !analysis) {
    marker_->clear();
    chart_->setTitle({});
    return;
  }
  timesMs_ = correction->series->triggerTimesMs;
  double energyMax = 0.0, volumeMax = 0.0;
  const auto* primary = analysis->vortices.primary();
  for (std::size_t f = 0; f < timesMs_.size() && f < analysis->flow.size(); ++f) {
    const double e = analysis->flow[f].kineticEnergyMilliJ;
    energy_->append(timesMs_[f], e);
    energyMax = std::max(energyMax, e);
    const double v = primary ? primary->regions[f].vortexVolumeMl : 0.0;
    volume_->append(timesMs_[f], v);
    volumeMax = std::max(volumeMax, v);
  }
  if (primary) volume_->setName(QString::fromStdString(primary->name()) + " vortex volume (ml)");
  // The number a clinician reads first (docs/methods/clinical-numbers.md).
  const auto peak = std::max_element(
      analysis->flow.begin(), analysis->flow.end(),
      [](const auto& a, const auto& b) { return a.peakVelocityCmS < b.peakVelocityCmS; });
  if (peak != analysis->flow.end()) {
    const auto frame = static_cast<std::size_t>(peak - analysis->flow.begin());
    chart_->setTitle(QString("peak velocity %1 cm/s at %2 ms")
                         .arg(peak->peakVelocityCmS, 0, 'f', 1)
                         .arg(frame < timesMs_.size() ? timesMs_[frame] : 0.0, 0, 'f', 0));
  }
  setRoundRange(*time_, timesMs_.front(), timesMs_.back());
  setRoundRange(*energyAxis_, 0.0, energyMax > 0 ? energyMax : 1.0);
  setRoundRange(*volumeAxis_, 0.0, volumeMax > 0 ? volumeMax : 1.0);
}

void CurvesView::setFrame(int frame) {
  placeTimeMarker(*marker_, timesMs_, frame, energyAxis_->min(), energyAxis_->max());
}

void CurvesView::hovered(const QPointF& point, bool state) {
  if (state && !timesMs_.empty()) emit frameHovered(nearestFrame(timesMs_, point.x()));
}

}  // namespace flowlens::workstation
