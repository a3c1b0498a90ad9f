#pragma once
// The measurement planes (Qt Charts and a table): one row per plane with its stroke volume,
// forward and backward volumes, regurgitant fraction and peak velocity and flow, each plane's
// flow rate (ml/s) over the cardiac cycle in its own colour with a marker at the current time,
// and the selected plane's numbers beside the chart. A plane's name is edited in its row;
// hovering a curve moves the time. Planes are placed from a slice view (a right-button line, or
// "perpendicular to the vessel" at the cursor) and edited in the cross-section view.

#include <QWidget>
#include <vector>

#include "flowlens/analysis/FlowQuantification.h"
#include "flowlens/pipeline/CaseParameters.h"

QT_BEGIN_NAMESPACE
class QChart;
class QLabel;
class QLineSeries;
class QPushButton;
class QTableWidget;
class QValueAxis;
QT_END_NAMESPACE

namespace flowlens::workstation {

class PlaneFlowView : public QWidget {
  Q_OBJECT
 public:
  explicit PlaneFlowView(QWidget* parent = nullptr);

  // No planes, or no results to measure them on: the view says how to place one.
  void clear();
  // `flows[i]` is the flow through `planes[i]`; `selected` is the plane the numbers are of (-1:
  // none).
  void setPlanes(const std::vector<pipeline::MeasurementPlaneParameters>& planes,
                 const std::vector<analysis::FlowThroughPlane>& flows,
                 const std::vector<double>& triggerTimesMs, int selected);
  void setFrame(int frame);
  // The planes' flow consistency and Qp/Qs in words (review::planeConsistencyText); "": none.
  void setConsistency(const QString& text);
  QString consistency() const;
  QLineSeries* flowRate() const;  // the selected plane's curve (empty without one)
  QString summary() const;        // the selected plane's numbers
  QTableWidget* table() const { return table_; }

 signals:
  void frameHovered(int frame);
  void planeSelected(int index);
  void planeRenamed(int index, const QString& name);
  void perpendicularRequested();
  void removeRequested(int index);
  void exportRequested();

 private:
  void showNumbers(const pipeline::MeasurementPlaneParameters& plane,
                   const analysis::FlowThroughPlane& flow);

  QChart* chart_ = nullptr;
  std::vector<QLineSeries*> rates_;  // one per plane
  QLineSeries* empty_ = nullptr;     // what flowRate() gives without a selected plane
  QLineSeries* marker_ = nullptr;
  QValueAxis* time_ = nullptr;
  QValueAxis* rateAxis_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* numbers_ = nullptr;
  QLabel* consistency_ = nullptr;
  QPushButton* remove_ = nullptr;
  QPushButton* export_ = nullptr;
  std::vector<double> timesMs_;
  int selected_ = -1;
  bool filling_ = false;  // the table is being filled: its changes are not the user's
};

// The colour of the plane at `index` in every view (chart, table, slices, cross-section).
QColor planeColour(int index);

}  // namespace flowlens::workstation
