#include "CutawayPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <algorithm>
#include <cmath>

#include "View3D.h"
#include "flowlens/core/Error.h"
#include "flowlens/render/CutawaySearch.h"
#include "flowlens/render/DisplayStyle.h"

namespace flowlens::workstation {
namespace {

// A manual primitive's half size when it is added, mm.
constexpr float kManualHalfSizeMm = 10.0f;
// Find's grid unless the user sets another: Table 2's 10 cells take minutes here (about 26,000
// renderings), 6 cells about 80 s (docs/cutaways.md).
constexpr int kFindGridCells = 6;

// The objective as the view shows the scene now, with the user's own cuts but not the ones
// being placed.
render::CutawayView objectiveView(const View3D& view, const std::vector<render::Cutaway>& manual) {
  render::CutawayView v;
  v.scene = *view.scene();
  v.scene.cutaways = manual;
  v.camera = view.camera();
  v.parameters = render::objectiveParametersFor(view.style(), {});
  v.width = render::kDefaultObjectiveWidth;
  v.height = std::max(16, static_cast<int>(std::lround(double(v.width) * view.height() /
                                                       std::max(1, view.width()))));
  return v;
}

}  // namespace

CutawayPanel::CutawayPanel(View3D* view, QWidget* parent) : QWidget(parent), view_(view) {
  setObjectName("cutaways");
  auto* form = new QFormLayout(this);
  // What the last Find opened comes first: on a small screen it is what the reader looks for.
  status_ = new QLabel("No cut yet: Find places one");
  status_->setObjectName("cutawayStatus");
  status_->setWordWrap(true);
  status_->setToolTip(
      "The score is the cutaway objective (thesis Eq. 1): higher when more of what is of "
      "interest is in sight and less of the vessel is cut");
  form->addRow(status_);
  progress_ = new QProgressBar;
  progress_->setRange(0, 100);
  progress_->setValue(0);
  form->addRow(progress_);
  findButton_ = new QPushButton("Find");
  findButton_->setObjectName("findCutaway");
  findButton_->setToolTip(
      "Place the primitives where they show most of what is of interest (the brushed voxels or "
      "the picked vortex, else every vortex) through the least of the vessel: simulated "
      "annealing on the view as it is now");
  connect(findButton_, &QPushButton::clicked, this, &CutawayPanel::find);
  cancelButton_ = new QPushButton("Cancel");
  cancelButton_->setObjectName("cancelCutaway");
  cancelButton_->setEnabled(false);
  connect(cancelButton_, &QPushButton::clicked, this, &CutawayPanel::cancel);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(findButton_);
  buttons->addWidget(cancelButton_);
  form->addRow(buttons);
  shape_ = new QComboBox;
  shape_->setObjectName("cutawayShape");
  for (CutShape s : {CutShape::Cuboid, CutShape::Sphere, CutShape::Cylinder})
    shape_->addItem(QString::fromStdString(cutShapeName(s)), static_cast<int>(s));
  count_ = new QSpinBox;
  count_->setRange(1, 4);
  count_->setToolTip("How many primitives Find places");
  auto* shapes = new QHBoxLayout;
  shapes->addWidget(count_);
  shapes->addWidget(shape_);
  form->addRow("Primitives", shapes);
  grid_ = new QSpinBox;
  grid_->setObjectName("cutawayGrid");
  grid_->setRange(render::kMinCutawayGridCells, render::kMaxCutawayGridCells);
  grid_->setValue(kFindGridCells);
  grid_->setToolTip(
      "Cells per axis of the grid the primitives' faces lie on, around what is of interest "
      "(thesis Table 2: 10, which takes minutes); finer finds tighter cuts, slower");
  form->addRow("Grid (cells)", grid_);
  automatic_ = new QCheckBox("Automatic cutaway");
  automatic_->setObjectName("automaticCutaway");
  // Nothing to show before Find has placed a cut: off and greyed out until then.
  automatic_->setChecked(false);
  automatic_->setEnabled(false);
  automatic_->setToolTip(
      "Show the cut Find placed, and move it with the camera and time (hill climbing); off: "
      "the whole vessel. Find places a cut first.");
  form->addRow(automatic_);
  cutLines_ = new QCheckBox("Cut lines");
  cutLines_->setObjectName("cutLines");
  cutLines_->setChecked(true);
  cutLines_->setToolTip(QString("Outline where the cut meets the vessel, %1 mm wide, in amber")
                            .arg(double(render::kDefaultCutLineWidthMm)));
  connect(cutLines_, &QCheckBox::toggled, this, &CutawayPanel::show);
  form->addRow(cutLines_);
  addButton_ = new QPushButton("Add at cursor");
  addButton_->setObjectName("addCutaway");
  addButton_->setToolTip(
      "A primitive of the chosen shape at the cursor: drag its centre handle in the 3D view to "
      "move it, its rim handle to scale it");
  connect(addButton_, &QPushButton::clicked, this, &CutawayPanel::addManual);
  removeButton_ = new QPushButton("Remove mine");
  removeButton_->setToolTip("Remove the primitives added by hand");
  connect(removeButton_, &QPushButton::clicked, this, &CutawayPanel::removeManual);
  auto* manualButtons = new QHBoxLayout;
  manualButtons->addWidget(addButton_);
  manualButtons->addWidget(removeButton_);
  form->addRow(manualButtons);

  connect(automatic_, &QCheckBox::toggled, this, [this] {
    show();
    follow();
  });
  connect(view_, &View3D::viewChanged, this, &CutawayPanel::follow);
  connect(view_, &View3D::cutawayEdited, this,
          [this](std::size_t index, const render::Cutaway& cutaway, bool resized) {
            if (index < shownAutomatic_ || index - shownAutomatic_ >= manual_.size()) return;
            const review::SessionCutaways before = sessionCutaways();
            manual_[index - shownAutomatic_] = cutaway;
            emit edited(before, review::changeManualCutaways(
                                    manual_, resized ? "scale a cutaway" : "move a cutaway"));
          });
  searcher_ = std::make_unique<render::BackgroundRenderer>([this](const std::string& why) {
    QMetaObject::invokeMethod(
        this,
        [this, why = QString::fromStdString(why)] {
          searcher_.reset();
          findButton_->setEnabled(false);
          status_->setText("Cutaways are unavailable: " + why);
        },
        Qt::QueuedConnection);
  });
}

CutawayPanel::~CutawayPanel() {
  searchProgress_.requestCancel();  // a running search stops at its next evaluation
  searcher_.reset();
}

QString CutawayPanel::status() const { return status_->text(); }

void CutawayPanel::find() {
  if (!view_ || searching_ || !searcher_) return;
  if (!render::hasWantedPoints(*view_->scene())) {
    status_->setText("Nothing to reveal: run the analysis, and pick or brush a vortex");
    return;
  }
  searching_ = true;
  findButton_->setEnabled(false);
  cancelButton_->setEnabled(true);
  progress_->setValue(0);
  status_->setText("Finding a cut…");
  searchProgress_ = flowlens::Progress([this](std::string_view, double fraction) {
    QMetaObject::invokeMethod(
        this, [this, fraction] { progress_->setValue(static_cast<int>(100.0 * fraction)); },
        Qt::QueuedConnection);
  });
  const std::vector<CutShape> shapes(static_cast<std::size_t>(count_->value()),
                                     static_cast<CutShape>(shape_->currentData().toInt()));
  const int cells = grid_->value();
  // What the degree of interest is (the view's: the selection when there is one).
  const QString wanted = view_->highlightedMeshes() > 0 ? "the selection" : "the vortices' surface";
  searcher_->submit([this, view = objectiveView(*view_, manual_), shapes, cells, wanted,
                     progress = searchProgress_,
                     generation = generation_](render::Renderer& renderer) {
    QElapsedTimer clock;
    clock.start();
    QString message;
    std::optional<render::FoundCutaways> found;
    try {
      found = render::findCutaways(renderer, view, shapes, cells, {}, progress);
    } catch (const CancelledError&) {
      message = "cancelled";
    } catch (const std::exception& e) {
      message = e.what();
    }
    const double seconds = static_cast<double>(clock.elapsed()) / 1000.0;
    QMetaObject::invokeMethod(
        this,
        [this, found, message, seconds, generation, wanted] {
          if (generation != generation_)  // a new case since (clear())
            return searchEnded(false, "No cut yet: Find places one");
          if (!found) return searchEnded(false, "No cut: " + message);
          ++generation_;
          followSteps_ = 0;
          const review::SessionCutaways before = sessionCutaways();
          const auto& s = found->search;
          QString text;
          if (found->pays()) {
            placement_ = Placement{cutaway::refined(found->grid, render::kFollowRefinement),
                                   cutaway::refined(s.best, render::kFollowRefinement)};
            text = "Opened " +
                   QString::fromStdString(cutaway::describeInWords(s.best, found->grid)) +
                   QString(
                       ": now %2 % of %1 is in plain sight (%3 % uncut); score %4 to %5 "
                       "on a %6-cell grid")
                       .arg(wanted)
                       .arg(100.0 * found->unobstructedCut, 0, 'f', 0)
                       .arg(100.0 * found->unobstructedUncut, 0, 'f', 0)
                       .arg(found->uncutImageTerm, 0, 'g', 3)
                       .arg(s.bestValue, 0, 'g', 3)
                       .arg(found->grid.cells);
            automatic_->setEnabled(true);
            automatic_->setChecked(true);
          } else {
            placement_.reset();
            automatic_->setChecked(false);
            automatic_->setEnabled(false);
            text = QString("No cut pays: the best scores %1, below the %2 of the whole view")
                       .arg(s.bestValue, 0, 'g', 4)
                       .arg(found->uncutImageTerm, 0, 'g', 4);
          }
          text += QString("; %1 evaluations in %2 s").arg(s.evaluations).arg(seconds, 0, 'f', 1);
          lastFind_ = placement_;
          lastFindWords_ = text;
          show();
          emit edited(before,
                      review::placeFoundCutaway(sessionCutaways().found, automatic_->isChecked()));
          searchEnded(true, text);
          follow();  // the camera or the time may have moved during the search
        },
        Qt::QueuedConnection);
  });
}

void CutawayPanel::searchEnded(bool ok, const QString& message) {
  searching_ = false;
  findButton_->setEnabled(searcher_ != nullptr);
  cancelButton_->setEnabled(false);
  progress_->setValue(ok ? 100 : 0);
  status_->setText(message);
  emit searchFinished(ok, message);
}

void CutawayPanel::cancel() { searchProgress_.requestCancel(); }

void CutawayPanel::addManual() {
  // Room is kept for the most primitives Find places.
  if (!view_ || manual_.size() + static_cast<std::size_t>(count_->maximum()) >=
                    static_cast<std::size_t>(render::kMaxCutaways))
    return;
  const auto [low, high] = view_->scene()->bounds();
  const auto& cursor = view_->cursorLps();
  const glm::vec3 at =
      cursor ? glm::vec3(cursor->x(), cursor->y(), cursor->z()) : 0.5f * (low + high);
  const review::SessionCutaways before = sessionCutaways();
  manual_.push_back({static_cast<CutShape>(shape_->currentData().toInt()), at, glm::mat3(1.0f),
                     glm::vec3(kManualHalfSizeMm)});
  show();
  emit edited(before, review::changeManualCutaways(
                          manual_, "add a " + shape_->currentText().toStdString() + " cutaway"));
}

void CutawayPanel::removeManual() {
  if (manual_.empty()) return;
  const review::SessionCutaways before = sessionCutaways();
  manual_.clear();
  show();
  emit edited(before, review::changeManualCutaways(manual_, "remove the cutaways"));
}

review::SessionCutaways CutawayPanel::sessionCutaways() const {
  review::SessionCutaways c;
  c.manual = manual_;
  if (placement_)
    c.found = review::SessionCutaways::Found{placement_->grid, placement_->configuration};
  c.automatic = automatic_->isChecked();
  return c;
}

void CutawayPanel::restore(const review::SessionCutaways& c) {
  cancel();
  ++generation_;  // a search still on belongs to the state before
  manual_ = c.manual;
  placement_.reset();
  if (c.found) placement_ = Placement{c.found->grid, c.found->configuration};
  automatic_->setEnabled(placement_.has_value());
  automatic_->setChecked(placement_ && c.automatic);
  const bool lastFound = placement_ && lastFind_ &&
                         lastFind_->configuration == placement_->configuration &&
                         lastFind_->grid.cells == placement_->grid.cells &&
                         lastFind_->grid.lowLps == placement_->grid.lowLps &&
                         lastFind_->grid.highLps == placement_->grid.highLps;
  status_->setText(lastFound    ? lastFindWords_  // Find's cut again (Redo): its words
                   : placement_ ? "Restored: " + QString::fromStdString(cutaway::describeInWords(
                                                     placement_->configuration, placement_->grid))
                                : QString("No cut yet: Find places one"));
  show();
}

void CutawayPanel::clear() {
  cancel();
  placement_.reset();
  lastFind_.reset();
  manual_.clear();
  ++generation_;
  automatic_->setChecked(false);
  automatic_->setEnabled(false);
  show();
  status_->setText("No cut yet: Find places one");
}

void CutawayPanel::show() {
  if (!view_) return;
  std::vector<render::Cutaway> cuts;
  if (placement_ && automatic_->isChecked())
    for (const auto& p : placement_->configuration)
      cuts.push_back(render::toRenderCutaway(cutaway::place(p, placement_->grid)));
  shownAutomatic_ = cuts.size();
  cuts.insert(cuts.end(), manual_.begin(), manual_.end());
  view_->setCutaways(std::move(cuts),
                     cutLines_->isChecked() ? render::kDefaultCutLineWidthMm : 0.0f,
                     shownAutomatic_);
}

void CutawayPanel::follow() {
  if (!view_ || !placement_ || !automatic_->isChecked() || searching_ || !searcher_) return;
  // The renderer's newest job replaces one not yet started: the step is for the newest view.
  searcher_->submit([this, view = objectiveView(*view_, manual_), placement = *placement_,
                     generation = generation_,
                     revision = placementRevision_](render::Renderer& renderer) {
    std::optional<cutaway::ClimbStep> step;
    try {
      step = render::followCutaways(renderer, view, placement.grid, placement.configuration);
    } catch (const std::exception&) {
      return;  // the cut stays where it is
    }
    QMetaObject::invokeMethod(
        this,
        [this, step = *step, generation, revision] {
          // A step from a placement that has moved on since would undo that move.
          if (generation != generation_ || revision != placementRevision_ || !step.moved ||
              !placement_)
            return;
          ++placementRevision_;
          placement_->configuration = step.configuration;
          ++followSteps_;
          show();
        },
        Qt::QueuedConnection);
  });
}

}  // namespace flowlens::workstation
