#include "StudyBrowser.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace flowlens::workstation {

StudyBrowser::StudyBrowser(QWidget* parent) : QDialog(parent) {
  setWindowTitle("Study browser");
  resize(900, 420);
  auto* layout = new QVBoxLayout(this);
  series_ = new QTreeWidget;
  series_->setObjectName("series");
  series_->setHeaderLabels({"", "series", "description", "files", "images", "conventions",
                            "VENC from", "ignored because"});
  series_->setRootIsDecorated(false);
  series_->header()->setStretchLastSection(true);
  layout->addWidget(series_);
  summary_ = new QLabel;
  summary_->setObjectName("summary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(summary_);
  buttons_ = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel);
  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons_);
  connect(&watcher_, &QFutureWatcher<std::shared_ptr<pipeline::StudyScanReport>>::finished, this,
          [this] {
            show(*watcher_.result());
            emit scanned();
          });
}

void StudyBrowser::scan(const QString& folder) {
  folder_ = folder;
  series_->clear();
  summary_->setText("scanning " + folder + " ...");
  buttons_->button(QDialogButtonBox::Open)->setEnabled(false);
  watcher_.setFuture(QtConcurrent::run([folder] {
    auto report = std::make_shared<pipeline::StudyScanReport>();
    try {
      *report = pipeline::scanStudy(folder.toStdString(), {});
    } catch (const std::exception& e) {
      report->error = e.what();
    }
    return report;
  }));
}

bool StudyBrowser::canOpen() const { return buttons_->button(QDialogButtonBox::Open)->isEnabled(); }

void StudyBrowser::show(const pipeline::StudyScanReport& r) {
  for (std::size_t s = 0; s < r.scan.series.size(); ++s) {
    const auto& x = r.scan.series[s];
    const bool used = r.usedSeries.count(s) > 0;
    auto* item = new QTreeWidgetItem(
        {used ? "used" : "ignored", QString::number(x.seriesNumber),
         QString::fromStdString(x.description), QString::number(x.fileCount),
         QString("%1 magnitude, %2 velocity").arg(x.magnitudeImages).arg(x.velocityImages),
         QString::fromStdString(x.vendorStyle), QString::fromStdString(x.vencSource),
         used ? QString() : QString::fromStdString(x.ignoredReason)});
    if (!used) item->setForeground(0, Qt::gray);
    series_->addTopLevelItem(item);
  }
  for (int c = 0; c < series_->columnCount() - 1; ++c) series_->resizeColumnToContents(c);
  QString text = QString("%1 files seen in %2.").arg(r.scan.filesSeen).arg(folder_);
  for (const auto& w : r.scan.warnings) text += "\nwarning: " + QString::fromStdString(w);
  if (!r.error.empty() || !r.plan) {
    text += "\nNo 4D flow study can be assembled: " + QString::fromStdString(r.error);
  } else {
    const auto& g = r.plan->geometry;
    text += QString(
                "\n4D flow study (%1 conventions): %2 x %3 x %4 voxels of %5 x %6 x %7 mm, "
                "%8 frames, VENC %9 / %10 / %11 cm/s.\n%12")
                .arg(QString::fromStdString(r.plan->vendorStyle))
                .arg(g.size[0])
                .arg(g.size[1])
                .arg(g.size[2])
                .arg(g.spacingMm[0], 0, 'f', 2)
                .arg(g.spacingMm[1], 0, 'f', 2)
                .arg(g.spacingMm[2], 0, 'f', 2)
                .arg(r.plan->triggerTimesMs.size())
                .arg(r.plan->encoding[0].vencCmS)
                .arg(r.plan->encoding[1].vencCmS)
                .arg(r.plan->encoding[2].vencCmS)
                .arg(QString::fromStdString(r.encoding.summary()));
    buttons_->button(QDialogButtonBox::Open)->setEnabled(true);
  }
  summary_->setText(text);
}

}  // namespace flowlens::workstation
