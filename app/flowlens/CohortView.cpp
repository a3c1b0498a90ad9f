#include "CohortView.h"

#include <QBoxPlotSeries>
#include <QBoxSet>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <charconv>
#include <cmath>

#include "flowlens/analysis/Statistics.h"
#include "flowlens/cohort/Cohort.h"

namespace flowlens::workstation {
namespace {

// The first two columns of cases.csv are case_id and group; the metrics follow.
constexpr int kFirstMetricColumn = 2;

int column(const io::CsvContents& t, const std::string& name) {
  const auto at = std::find(t.header.begin(), t.header.end(), name);
  return at == t.header.end() ? -1 : int(at - t.header.begin());
}

}  // namespace

CohortView::CohortView(const std::filesystem::path& folder, QWidget* parent)
    : QWidget(parent), folder_(folder) {
  const cohort::CohortLayout layout{folder};
  cases_ = io::readCsvFile(layout.caseTable());
  comparison_ = io::readCsvFile(layout.comparisonTable());
  setWindowTitle("Cohort " + QString::fromStdString(folder.string()));
  table_ = new QTableWidget(int(cases_.rows.size()), int(cases_.header.size()));
  for (std::size_t c = 0; c < cases_.header.size(); ++c)
    table_->setHorizontalHeaderItem(int(c),
                                    new QTableWidgetItem(QString::fromStdString(cases_.header[c])));
  for (std::size_t r = 0; r < cases_.rows.size(); ++r)
    for (std::size_t c = 0; c < cases_.header.size(); ++c) {
      auto* item = new QTableWidgetItem(QString::fromStdString(cases_.rows[r][c]));
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      table_->setItem(int(r), int(c), item);
    }
  table_->setToolTip("Double-click a case to open it");
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this, layout](int row, int) {
    emit openCaseRequested(
        QString::fromStdString(layout.caseDirectory(cases_.rows[std::size_t(row)][0]).string()));
  });
  metric_ = new QComboBox;
  for (std::size_t c = kFirstMetricColumn; c < cases_.header.size(); ++c)
    metric_->addItem(QString::fromStdString(cases_.header[c]), int(c));
  chart_ = new QChart;
  chart_->legend()->hide();
  tests_ = new QLabel;
  tests_->setWordWrap(true);
  tests_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  connect(metric_, &QComboBox::currentIndexChanged, this,
          [this](int i) { showMetric(metric_->itemData(i).toInt()); });
  auto* layoutBox = new QVBoxLayout(this);
  layoutBox->addWidget(table_, 2);
  layoutBox->addWidget(metric_);
  auto* chartView = new QChartView(chart_);
  chartView->setMinimumHeight(220);
  layoutBox->addWidget(chartView, 2);
  layoutBox->addWidget(tests_);
  if (metric_->count()) showMetric(metric_->itemData(0).toInt());
}

void CohortView::showMetric(int metricColumn) {
  chart_->removeAllSeries();
  for (auto* axis : chart_->axes()) chart_->removeAxis(axis);
  const std::string metric = cases_.header[std::size_t(metricColumn)];
  chart_->setTitle(QString::fromStdString(metric) + " by group");
  auto* series = new QBoxPlotSeries;
  std::vector<std::string> groups;
  for (const auto& row : cases_.rows)
    if (std::find(groups.begin(), groups.end(), row[1]) == groups.end()) groups.push_back(row[1]);
  for (const auto& g : groups) {
    std::vector<double> values;
    for (const auto& row : cases_.rows) {
      // The tables' own form (a decimal point), whatever the desktop's locale; a cell that is
      // no number (empty: a value the case lacks) is left out.
      const std::string& cell = row[std::size_t(metricColumn)];
      double v = 0.0;
      const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (row[1] == g && !cell.empty() && error == std::errc() && end == cell.data() + cell.size())
        values.push_back(v);
    }
    if (values.empty()) continue;
    std::sort(values.begin(), values.end());
    const analysis::Summary s = analysis::summarise(values);
    auto* box = new QBoxSet(QString::fromStdString(g) + " (n " + QString::number(s.n) + ")");
    box->setValue(QBoxSet::LowerExtreme, values.front());
    box->setValue(QBoxSet::LowerQuartile, s.q1);
    box->setValue(QBoxSet::Median, s.median);
    box->setValue(QBoxSet::UpperQuartile, s.q3);
    box->setValue(QBoxSet::UpperExtreme, values.back());
    series->append(box);
  }
  chart_->addSeries(series);
  chart_->createDefaultAxes();
  QString text;
  const int m = column(comparison_, "metric");
  for (const auto& row : comparison_.rows) {
    if (m < 0 || row[std::size_t(m)] != metric) continue;
    const auto cell = [&](const char* name) {
      const int c = column(comparison_, name);
      return c < 0 ? QString() : QString::fromStdString(row[std::size_t(c)]);
    };
    text +=
        QString("%1 vs %2: Welch p %3 (Holm %4), Mann-Whitney p %5 (Holm %6, %7)\n")
            .arg(cell("group_a"), cell("group_b"), cell("welch_p"), cell("welch_p_holm"),
                 cell("mann_whitney_p"), cell("mann_whitney_p_holm"), cell("mann_whitney_method"));
  }
  tests_->setText(text.trimmed());
}

QString CohortView::tests() const { return tests_->text(); }

}  // namespace flowlens::workstation
