#pragma once
// What a folder holds before it is opened (pipeline/StudyScan.h, what `flowlens-cli info`
// lists): every series, used or ignored and why, the 4D flow study they form (grid, frames,
// VENC, vendor conventions) or why none, and the encoding-direction check. The scan runs on a
// worker thread; Open takes the folder as the case.

#include <QDialog>
#include <QFutureWatcher>
#include <QString>

#include "flowlens/pipeline/StudyScan.h"

class QDialogButtonBox;
class QLabel;
class QTreeWidget;

namespace flowlens::workstation {

class StudyBrowser : public QDialog {
  Q_OBJECT
 public:
  explicit StudyBrowser(QWidget* parent = nullptr);

  // Scans `folder` on a worker thread; scanned() follows.
  void scan(const QString& folder);
  const QString& folder() const { return folder_; }
  QTreeWidget* seriesList() const { return series_; }
  QLabel* summary() const { return summary_; }
  bool canOpen() const;  // a 4D flow study was found

 signals:
  void scanned();

 private:
  void show(const pipeline::StudyScanReport& report);

  QString folder_;
  QTreeWidget* series_ = nullptr;
  QLabel* summary_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
  QFutureWatcher<std::shared_ptr<pipeline::StudyScanReport>> watcher_;
};

}  // namespace flowlens::workstation
