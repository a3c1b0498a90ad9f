#pragma once
// Automatic cutaways in the workstation (docs/cutaways.md): Find places the chosen primitives
// by simulated annealing on the 3D view's rendered objective (render/CutawaySearch.h), with
// progress and Cancel, on a renderer thread of its own; while automatic cutaways are on, each
// camera or time change then moves them by one hill-climbing step on a grid twice as fine.
// The degree of interest is the 3D view's: the brushed voxels or the picked vortex when there
// are some, else every vortex. Manual primitives, added at the cursor, are moved and scaled
// with their handles in the 3D view; Find places its primitives on top of them. Each change the
// reader makes is announced as an edit (edited()) for the window's undo history; restore() puts
// a state back without one.

#include <QPointer>
#include <QWidget>
#include <memory>
#include <optional>

#include "flowlens/core/Progress.h"
#include "flowlens/cutaway/CutConfiguration.h"
#include "flowlens/render/BackgroundRenderer.h"
#include "flowlens/review/EditHistory.h"
#include "flowlens/review/SessionCutaways.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace flowlens::workstation {

class View3D;

class CutawayPanel : public QWidget {
  Q_OBJECT
 public:
  explicit CutawayPanel(View3D* view, QWidget* parent = nullptr);
  ~CutawayPanel() override;

  QCheckBox* automaticChoice() const { return automatic_; }
  QCheckBox* cutLinesChoice() const { return cutLines_; }
  QSpinBox* gridChoice() const { return grid_; }
  QComboBox* shapeChoice() const { return shape_; }
  QPushButton* findButton() const { return findButton_; }
  // The user's own primitives, as drawn (after the automatic ones in the view's list).
  const std::vector<render::Cutaway>& manualCutaways() const { return manual_; }
  bool searching() const { return searching_; }
  // Hill-climbing steps that moved the cut since the last Find.
  int followSteps() const { return followSteps_; }
  // What the last search found or why it found nothing.
  QString status() const;
  // The cuts as a session keeps them, and back (a restored found cut is shown as Find left it).
  review::SessionCutaways sessionCutaways() const;
  void restore(const review::SessionCutaways& cutaways);

 public slots:
  void find();
  void cancel();
  // A manual primitive of the chosen shape at the shared cursor (the scene's middle before
  // there is one), 10 mm across half; and all of them removed.
  void addManual();
  void removeManual();
  // A new case: the last search's cut no longer applies.
  void clear();

 signals:
  // ok: a cut was found (and is drawn while automatic cutaways are on), or none pays; else
  // `message` says why not (cancelled, or the error).
  void searchFinished(bool ok, const QString& message);
  // The reader changed the cutaways (a primitive added, moved, scaled or removed, or Find's
  // cut placed): `edit` makes the change on a review whose cutaways were `before`, for Undo.
  void edited(const flowlens::review::SessionCutaways& before, const flowlens::review::Edit& edit);

 private:
  struct Placement {
    cutaway::CutGrid grid;  // the follow grid
    cutaway::CutConfiguration configuration;
  };
  void follow();
  void show();  // the placement on the view, or none
  void searchEnded(bool ok, const QString& message);

  QPointer<View3D> view_;  // the window's, which may go first when it closes
  QCheckBox* automatic_ = nullptr;
  QCheckBox* cutLines_ = nullptr;
  QComboBox* shape_ = nullptr;
  QSpinBox* count_ = nullptr;
  QSpinBox* grid_ = nullptr;
  QPushButton* findButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QPushButton* addButton_ = nullptr;
  QPushButton* removeButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  std::optional<Placement> placement_;
  // What the last Find placed (as it placed it) and said, said again when Redo brings it back.
  std::optional<Placement> lastFind_;
  QString lastFindWords_;
  std::vector<render::Cutaway> manual_;
  std::size_t shownAutomatic_ = 0;  // how many automatic primitives lead the view's list
  std::uint64_t generation_ = 0;    // of the case's search: a result from an older one is dropped
  std::uint64_t placementRevision_ = 0;  // steps applied: a step from an older one is dropped
  int followSteps_ = 0;
  bool searching_ = false;
  flowlens::Progress searchProgress_;
  // Last: it goes first, its running job finishing while the rest is still here.
  std::unique_ptr<render::BackgroundRenderer> searcher_;
};

}  // namespace flowlens::workstation
