#include "PlaneFlowView.h"

#include <QChart>
#include <QChartView>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QScrollBar>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>

#include "ChartSupport.h"
#include "flowlens/pipeline/PlaneFlow.h"

namespace flowlens::workstation {
namespace {

// The table's columns after the name: the short heading a clinician knows (with unit), its
// meaning for the tooltip, and the number of a plane's flow.
struct NumberColumn {
  const char* heading;
  const char* meaning;
  double (*value)(const analysis::FlowThroughPlane&);
};
const NumberColumn kColumns[] = {
    {"SV (ml)", "stroke volume: the net volume over one cardiac cycle",
     [](const analysis::FlowThroughPlane& f) { return f.strokeVolumeMl; }},
    {"fwd (ml)", "forward volume: over the frames of forward flow",
     [](const analysis::FlowThroughPlane& f) { return f.forwardVolumeMl; }},
    {"bwd (ml)", "backward volume: over the frames of backward flow",
     [](const analysis::FlowThroughPlane& f) { return f.backwardVolumeMl; }},
    {"RF (%)", "regurgitant fraction: backward over forward volume",
     [](const analysis::FlowThroughPlane& f) { return 100.0 * f.regurgitantFraction; }},
    {"peak v (cm/s)", "peak through-plane velocity (3 of 5 neighbouring points reach it)",
     [](const analysis::FlowThroughPlane& f) { return f.peakThroughPlaneVelocityCmS; }},
    {"peak Q (ml/s)", "peak flow rate",
     [](const analysis::FlowThroughPlane& f) { return f.peakFlowRateMlS; }},
};

}  // namespace

QColor planeColour(int index) {
  // Not yellow (the vessel contour) or magenta (the degree of interest).
  static const QColor palette[] = {QColor(0, 200, 255),  QColor(255, 140, 40),
                                   QColor(120, 230, 90), QColor(170, 140, 255),
                                   QColor(255, 90, 90),  QColor(230, 230, 230)};
  return palette[static_cast<std::size_t>(std::max(index, 0)) % std::size(palette)];
}

PlaneFlowView::PlaneFlowView(QWidget* parent) : QWidget(parent) {
  chart_ = new QChart;
  chart_->legend()->hide();
  chart_->setMargins(QMargins(2, 2, 2, 2));
  empty_ = new QLineSeries(this);
  marker_ = newTimeMarker();
  chart_->addSeries(marker_);
  // Short titles and small labels: the curves need the height of a docked panel.
  time_ = new QValueAxis;
  time_->setTitleVisible(false);  // the labels carry the unit: "250 ms"
  rateAxis_ = new QValueAxis;
  rateAxis_->setTitleText("ml/s");
  for (auto* axis : {time_, rateAxis_}) {
    QFont font = axis->labelsFont();
    font.setPointSizeF(0.85 * font.pointSizeF());
    axis->setLabelsFont(font);
    axis->setTitleFont(font);
  }
  chart_->addAxis(time_, Qt::AlignBottom);
  chart_->addAxis(rateAxis_, Qt::AlignLeft);
  marker_->attachAxis(time_);
  marker_->attachAxis(rateAxis_);
  auto* view = new QChartView(chart_);
  view->setRenderHint(QPainter::Antialiasing);

  table_ = new QTableWidget(0, 1 + static_cast<int>(std::size(kColumns)));
  table_->setObjectName("planeTable");
  table_->setHorizontalHeaderItem(0, new QTableWidgetItem("plane"));
  for (std::size_t c = 0; c < std::size(kColumns); ++c) {
    auto* heading = new QTableWidgetItem(kColumns[c].heading);
    heading->setToolTip(kColumns[c].meaning);
    table_->setHorizontalHeaderItem(1 + static_cast<int>(c), heading);
  }
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setToolTip("Double-click a plane's name to rename it");
  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) {
    if (!filling_ && row >= 0 && row != selected_) emit planeSelected(row);
  });
  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (filling_ || item->column() != 0) return;
    const QString name = item->text().trimmed();
    if (!name.isEmpty()) emit planeRenamed(item->row(), name);
  });

  auto* perpendicular = new QPushButton("Perpendicular to the vessel (P)");
  perpendicular->setToolTip(
      "A plane across the vessel at the cursor: square to the blood's direction there, centred "
      "on the lumen, with its lumen outlined");
  connect(perpendicular, &QPushButton::clicked, this, &PlaneFlowView::perpendicularRequested);
  remove_ = new QPushButton("Remove");
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (selected_ >= 0) emit removeRequested(selected_);
  });
  export_ = new QPushButton("Export the table (CSV)...");
  connect(export_, &QPushButton::clicked, this, &PlaneFlowView::exportRequested);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(perpendicular);
  buttons->addWidget(remove_);
  buttons->addStretch(1);
  buttons->addWidget(export_);

  numbers_ = new QLabel;
  numbers_->setObjectName("planeNumbers");
  numbers_->setWordWrap(true);
  numbers_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // Three rows in sight (the table scrolls), so that the curves keep the panel's height.
  table_->setMaximumHeight(table_->horizontalHeader()->sizeHint().height() +
                           3 * table_->verticalHeader()->defaultSectionSize() +
                           2 * table_->frameWidth() +
                           table_->horizontalScrollBar()->sizeHint().height());
  // The table and its buttons above, the curves below: the reader moves the split between them.
  auto* top = new QWidget;
  auto* topLayout = new QVBoxLayout(top);
  topLayout->setContentsMargins(0, 0, 0, 0);
  topLayout->addWidget(table_, 1);
  topLayout->addLayout(buttons);
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(top);
  split->addWidget(view);
  split->setStretchFactor(1, 2);
  split->setSizes({100, 220});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(split, 1);
  layout->addWidget(numbers_);
  consistency_ = new QLabel;
  consistency_->setObjectName("planeConsistency");
  consistency_->setWordWrap(true);
  consistency_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  consistency_->setToolTip(
      "Flow consistency: what flows in through a balance's inlet planes against what flows out "
      "through its outlets (quantification.consistency; by default the first plane against the "
      "others), and Qp/Qs when planes are named for it");
  // Below the curves, outside the split: the lines it gains as measurements arrive (the pulse
  // wave, the pressure drops) stay in sight whatever the split.
  layout->addWidget(consistency_);
  clear();
}

void PlaneFlowView::setConsistency(const QString& text) {
  consistency_->setText(text.isEmpty() ? QString() : "Flow consistency · " + text);
  consistency_->setVisible(!text.isEmpty());
}

QString PlaneFlowView::consistency() const { return consistency_->text(); }

void PlaneFlowView::clear() { setPlanes({}, {}, {}, -1); }

void PlaneFlowView::setPlanes(const std::vector<pipeline::MeasurementPlaneParameters>& planes,
                              const std::vector<analysis::FlowThroughPlane>& flows,
                              const std::vector<double>& triggerTimesMs, int selected) {
  const QScopedValueRollback<bool> filling(filling_, true);
  for (auto* series : rates_) {
    chart_->removeSeries(series);
    delete series;
  }
  rates_.clear();
  timesMs_ = triggerTimesMs;
  const bool measured = !planes.empty() && flows.size() == planes.size();
  selected_ = measured && selected < static_cast<int>(planes.size()) ? selected : -1;
  table_->setRowCount(measured ? static_cast<int>(planes.size()) : 0);
  double low = 0.0, high = 0.0;
  for (std::size_t i = 0; measured && i < planes.size(); ++i) {
    const int row = static_cast<int>(i);
    auto* name = new QTableWidgetItem(QString::fromStdString(planes[i].name));
    name->setData(Qt::DecorationRole, planeColour(row));
    table_->setItem(row, 0, name);
    for (std::size_t c = 0; c < std::size(kColumns); ++c) {
      auto* item = new QTableWidgetItem(QString::number(kColumns[c].value(flows[i]), 'f', 1));
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(row, 1 + static_cast<int>(c), item);
    }
    auto* series = new QLineSeries;
    QPen pen(planeColour(row).darker(120));
    pen.setWidthF(row == selected_ ? 3.0 : 1.5);
    series->setPen(pen);
    series->setPointsVisible(row == selected_);
    for (std::size_t f = 0; f < timesMs_.size() && f < flows[i].flowRateMlS.size(); ++f) {
      series->append(timesMs_[f], flows[i].flowRateMlS[f]);
      low = std::min(low, flows[i].flowRateMlS[f]);
      high = std::max(high, flows[i].flowRateMlS[f]);
    }
    chart_->addSeries(series);
    series->attachAxis(time_);
    series->attachAxis(rateAxis_);
    connect(series, &QLineSeries::hovered, this, [this](const QPointF& point, bool state) {
      if (state && !timesMs_.empty()) emit frameHovered(nearestFrame(timesMs_, point.x()));
    });
    rates_.push_back(series);
  }
  if (selected_ >= 0) table_->selectRow(selected_);
  remove_->setEnabled(selected_ >= 0);
  export_->setEnabled(measured);
  if (!timesMs_.empty()) {
    setRoundRange(*time_, timesMs_.front(), timesMs_.back());
    time_->setLabelFormat("%g ms");
    rateAxis_->setTickCount(3);  // a short chart: three round numbers read, five do not
    setRoundRange(*rateAxis_, low, high);
  }
  if (selected_ >= 0) {
    showNumbers(planes[static_cast<std::size_t>(selected_)],
                flows[static_cast<std::size_t>(selected_)]);
    return;
  }
  numbers_->setToolTip({});
  numbers_->setText(
      measured ? "Select a plane in the table to see its numbers."
               : "No measurement plane: press P (or the button above) with the cursor in a "
                 "vessel for a plane square to it, or drag with the right mouse button across a "
                 "vessel in a slice view. Forward is the way the net flow goes.");
}

void PlaneFlowView::showNumbers(const pipeline::MeasurementPlaneParameters& plane,
                                const analysis::FlowThroughPlane& flow) {
  numbers_->setText(
      QString("%1: stroke volume %2 ml · forward %3 ml · backward %4 ml · "
              "regurgitant fraction %5 % · peak flow %6 ml/s · peak velocity %7 cm/s · "
              "lumen %8 mm² (%9)%10")
          .arg(QString::fromStdString(plane.name))
          .arg(flow.strokeVolumeMl, 0, 'f', 1)
          .arg(flow.forwardVolumeMl, 0, 'f', 1)
          .arg(flow.backwardVolumeMl, 0, 'f', 1)
          .arg(100.0 * flow.regurgitantFraction, 0, 'f', 1)
          .arg(flow.peakFlowRateMlS, 0, 'f', 1)
          .arg(flow.peakThroughPlaneVelocityCmS, 0, 'f', 1)
          .arg(flow.lumenAreaMm2, 0, 'f', 0)
          .arg(plane.lumenContourMm.empty() ? "the vessel mask" : "its contour")
          .arg(flow.netFlowNearZero()
                   ? "\nwarning: " + QString::fromStdString(pipeline::planeFlowWarning(flow))
                   : QString()));
  // Where the plane is, and how to measure the same plane with the CLI (rounded; a contour
  // goes in a parameter file's quantification.planes).
  const auto& c = plane.centreLpsMm;
  const auto& n = plane.normalLps;
  numbers_->setToolTip(QString("plane: centre L %1, P %2, S %3 mm, normal (%4, %5, %6) LPS, "
                               "radius %7 mm\nthe same disk with the CLI: process --plane "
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

QLineSeries* PlaneFlowView::flowRate() const {
  return selected_ >= 0 && selected_ < static_cast<int>(rates_.size())
             ? rates_[static_cast<std::size_t>(selected_)]
             : empty_;
}

QString PlaneFlowView::summary() const { return numbers_->text(); }

}  // namespace flowlens::workstation
