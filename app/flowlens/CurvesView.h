#pragma once
// Curves over the cardiac cycle (Qt Charts): kinetic energy (mJ) in the vessel and the primary
// criterion's vortex volume (ml) per frame, with a marker at the current time. Hovering a
// curve moves the time.

#include <QWidget>
#include <memory>

#include "flowlens/pipeline/StageResults.h"

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace flowlens::workstation {

class CurvesView : public QWidget {
  Q_OBJECT
 public:
  explicit CurvesView(QWidget* parent = nullptr);

  void setResults(std::shared_ptr<const pipeline::CorrectionResult> correction,
                  std::shared_ptr<const pipeline::AnalysisResult> analysis);
  void setFrame(int frame);
  QLineSeries* energy() const { return energy_; }
  QLineSeries* vortexVolume() const { return volume_; }
  QChartView* chartView() const { return view_; }

 signals:
  void frameHovered(int frame);

 private:
  void hovered(const QPointF& point, bool state);

  QChart* chart_ = nullptr;
  QChartView* view_ = nullptr;
  QLineSeries* energy_ = nullptr;
  QLineSeries* volume_ = nullptr;
  QLineSeries* marker_ = nullptr;
  QValueAxis* time_ = nullptr;
  QValueAxis* energyAxis_ = nullptr;
  QValueAxis* volumeAxis_ = nullptr;
  std::vector<double> timesMs_;
};

}  // namespace flowlens::workstation
