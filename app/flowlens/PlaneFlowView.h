#pragma once
// The flow through the measurement plane over the cardiac cycle (Qt Charts): flow rate (ml/s)
// per frame with a marker at the current time, and the stroke volume, forward and backward
// volumes, regurgitant fraction and peak flow rate beside it. Hovering the curve moves the time.
// The plane is drawn with the right mouse button in a slice view.

#include <QWidget>
#include <optional>
#include <vector>

#include "flowlens/analysis/FlowQuantification.h"
#include "flowlens/pipeline/CaseParameters.h"

QT_BEGIN_NAMESPACE
class QChart;
class QLabel;
class QLineSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace flowlens::workstation {

class PlaneFlowView : public QWidget {
  Q_OBJECT
 public:
  explicit PlaneFlowView(QWidget* parent = nullptr);

  // No plane, or no results for it: the view says how to place one.
  void clear();
  void setFlow(const pipeline::MeasurementPlaneParameters& plane,
               const analysis::FlowThroughPlane& flow, const std::vector<double>& triggerTimesMs);
  void setFrame(int frame);
  QLineSeries* flowRate() const { return rate_; }
  QString summary() const;  // the numbers beside the curve

 signals:
  void frameHovered(int frame);

 private:
  QChart* chart_ = nullptr;
  QLineSeries* rate_ = nullptr;
  QLineSeries* marker_ = nullptr;
  QValueAxis* time_ = nullptr;
  QValueAxis* rateAxis_ = nullptr;
  QLabel* numbers_ = nullptr;
  std::vector<double> timesMs_;
};

}  // namespace flowlens::workstation
