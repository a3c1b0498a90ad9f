#pragma once
// The POD spectrum of the run's filter (Qt Charts): each mode's share of the fluctuation energy
// (%), the modes kept in one colour and the ones dropped as noise in another, with the rule that
// chose them. Without a POD (filter none or gaussian) the view says so.

#include <QWidget>
#include <memory>

#include "flowlens/pipeline/StageResults.h"

QT_BEGIN_NAMESPACE
class QBarSet;
class QChart;
class QLabel;
QT_END_NAMESPACE

namespace flowlens::workstation {

class PodSpectrumView : public QWidget {
  Q_OBJECT
 public:
  explicit PodSpectrumView(QWidget* parent = nullptr);

  void setResults(std::shared_ptr<const pipeline::AnalysisResult> analysis);
  // Bars per mode (0 where the mode is in the other set).
  QBarSet* kept() const { return kept_; }
  QBarSet* dropped() const { return dropped_; }
  QString summary() const;

 private:
  QChart* chart_ = nullptr;
  QBarSet* kept_ = nullptr;
  QBarSet* dropped_ = nullptr;
  QLabel* numbers_ = nullptr;
};

}  // namespace flowlens::workstation
