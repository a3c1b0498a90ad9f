#pragma once
// Undo and redo of a review, without Qt: each edit a reader makes to the review state
// (ReviewSession: the cursor, the planes, the parameters, the selection, the cutaways) is a command
// that knows the fields it changes, so undoing it restores exactly those and leaves the rest as
// they are. Where the reader looks (the frame, the slices' quantity, the camera) is navigation, not
// an edit: it is saved with the session but not undone. Edits of one kind in a row that merge
// (cursor clicks) are one step.

#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flowlens/review/ReviewSession.h"

namespace flowlens::review {

// One edit: its name for the menu ("move the cursor"), and what it does to a state. `merges`:
// another edit of the same name right after it joins it in one step.
struct Edit {
  std::string name;
  std::function<void(ReviewSession&)> apply;
  // Puts back, on a state the edit was applied to, what the edit changed in `before`.
  std::function<void(ReviewSession& state, const ReviewSession& before)> restore;
  bool merges = false;
};

// The edits of the workstation.
Edit moveCursor(const Eigen::Vector3d& lps);
// The measurement planes: one added (and selected), one changed ("tilt", "edit the lumen of",
// "rename": the menu reads "tilt plane2"), one removed. Undo puts back the list and which plane
// was selected.
Edit addPlane(const pipeline::MeasurementPlaneParameters& plane);
Edit changePlane(std::size_t index, const pipeline::MeasurementPlaneParameters& plane,
                 const std::string& how);
Edit removePlane(std::size_t index);
// The parameters set from `before` to `after` in the panel: "set vortices.seed_fraction" when
// one parameter changed (a run of changes to the same one is one step, as a spin box steps),
// "set the parameters" when several did.
Edit changeParameters(const pipeline::CaseParameters& before,
                      const pipeline::CaseParameters& after);
// A vortex track picked in 3D (0: none): the brushed box is cleared, as the window shows one
// selection at a time.
Edit selectTrack(int track);
// A box brushed in the scatterplot (nullopt: cleared): the picked track is cleared.
Edit brushBox(const std::optional<BrushedBox>& box);
// The reader's own cutaway primitives set to `manual`; `how` names it for the menu ("add a
// sphere cutaway", "move a cutaway"). Undo puts back the primitives alone: Find's cut, which
// follows the camera meanwhile, is left where it is.
Edit changeManualCutaways(const std::vector<render::Cutaway>& manual, const std::string& how);
// The cut a Find placed (nullopt: none paid) and whether it is shown. Undo puts back the cut
// before the Find.
Edit placeFoundCutaway(const std::optional<SessionCutaways::Found>& found, bool shown);

class EditHistory {
 public:
  // Applies `edit` to `state` and records it; the redo list is dropped.
  void apply(ReviewSession& state, const Edit& edit);
  bool canUndo() const { return !done_.empty(); }
  bool canRedo() const { return !undone_.empty(); }
  std::string undoName() const;  // "" when there is nothing to undo
  std::string redoName() const;
  // The last edit undone on `state` (its fields as they were before it), or the last undone
  // edit made again; no-ops when there is none.
  void undo(ReviewSession& state);
  void redo(ReviewSession& state);
  void clear();  // a new case or a restored session starts a new history

 private:
  struct Step {
    Edit edit;             // the last of a merged run, applied again by redo
    ReviewSession before;  // the state before the first of the run
  };
  std::vector<Step> done_, undone_;
};

}  // namespace flowlens::review
