#include "PodSpectrumView.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QLabel>
#include <QStackedBarSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>

#include "ChartSupport.h"

namespace flowlens::workstation {

PodSpectrumView::PodSpectrumView(QWidget* parent) : QWidget(parent) {
  chart_ = new QChart;
  chart_->legend()->setAlignment(Qt::AlignBottom);
  auto* view = new QChartView(chart_);
  numbers_ = new QLabel;
  numbers_->setObjectName("podNumbers");
  numbers_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(view, 1);
  layout->addWidget(numbers_);
  setResults(nullptr);
}

void PodSpectrumView::setResults(std::shared_ptr<const pipeline::AnalysisResult> analysis) {
  chart_->removeAllSeries();  // deletes them
  for (auto* axis : chart_->axes()) {
    chart_->removeAxis(axis);  // gives it back to us
    delete axis;
  }
  kept_ = dropped_ = nullptr;
  if (!analysis || !analysis->filter.pod) {
    numbers_->setText(analysis ? "This run's filter computed no POD (filter.method is not pod or "
                                 "pod+gaussian)."
                               : "No analysis yet: Run (F5).");
    return;
  }
  const auto& pod = *analysis->filter.pod;
  const std::size_t keptModes = analysis->filter.modesKept;
  kept_ = new QBarSet("kept");
  dropped_ = new QBarSet("dropped as noise");
  kept_->setColor(QColor(40, 120, 220));
  dropped_->setColor(QColor(170, 170, 170));
  QStringList modes;
  double highest = 0.0, keptEnergy = 0.0;
  for (std::size_t m = 0; m < pod.energyFraction.size(); ++m) {
    const double percent = 100.0 * pod.energyFraction[m];
    *kept_ << (m < keptModes ? percent : 0.0);
    *dropped_ << (m < keptModes ? 0.0 : percent);
    if (m < keptModes) keptEnergy += pod.energyFraction[m];
    highest = std::max(highest, percent);
    modes << QString::number(m + 1);
  }
  auto* series = new QStackedBarSeries;
  series->append(kept_);
  series->append(dropped_);
  chart_->addSeries(series);
  auto* modeAxis = new QBarCategoryAxis;
  modeAxis->append(modes);
  modeAxis->setTitleText("mode");
  auto* energyAxis = new QValueAxis;
  energyAxis->setTitleText(pod.meanSubtracted ? "share of the fluctuation energy (%)"
                                              : "share of the energy (%)");
  setRoundRange(*energyAxis, 0.0, highest > 0 ? highest : 1.0);
  chart_->addAxis(modeAxis, Qt::AlignBottom);
  chart_->addAxis(energyAxis, Qt::AlignLeft);
  series->attachAxis(modeAxis);
  series->attachAxis(energyAxis);
  const auto& report = analysis->filter.report;
  const std::string rule = report.contains("pod") ? report["pod"].value("mode_rule", "") : "";
  numbers_->setText(QString("%1 of %2 modes kept (rule: %3), %4 % of the energy%5")
                        .arg(keptModes)
                        .arg(pod.energyFraction.size())
                        .arg(QString::fromStdString(rule))
                        .arg(100.0 * keptEnergy, 0, 'f', 1)
                        .arg(pod.meanSubtracted ? ", the temporal mean kept beside them" : ""));
}

QString PodSpectrumView::summary() const { return numbers_->text(); }

}  // namespace flowlens::workstation
