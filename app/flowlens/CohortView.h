#pragma once
// A cohort folder written by `flowlens-cli cohort` (docs/cohorts.md) in the workstation: the
// per-case table, a box plot of the chosen metric by group with the tests comparison.csv gives,
// and a double click that opens a case. The tests are read, never computed here.

#include <QWidget>
#include <filesystem>

#include "flowlens/io/CsvFile.h"

class QBoxPlotSeries;
class QChart;
class QComboBox;
class QLabel;
class QTableWidget;

namespace flowlens::workstation {

class CohortView : public QWidget {
  Q_OBJECT
 public:
  // Throws InputError when the folder holds no cohort tables.
  explicit CohortView(const std::filesystem::path& folder, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }
  QComboBox* metricChoice() const { return metric_; }
  QChart* chart() const { return chart_; }
  QString tests() const;  // the comparison of the chosen metric, as shown

 signals:
  // A case's result folder, from a double click on its row.
  void openCaseRequested(const QString& caseFolder);

 private:
  void showMetric(int column);

  std::filesystem::path folder_;
  io::CsvContents cases_, comparison_;
  QTableWidget* table_ = nullptr;
  QComboBox* metric_ = nullptr;
  QChart* chart_ = nullptr;
  QLabel* tests_ = nullptr;
};

}  // namespace flowlens::workstation
