#include "flowlens/review/EditHistory.h"

#include <algorithm>
#include <set>

namespace flowlens::review {
namespace {

// An edit of one field of the state.
template <typename T>
Edit fieldEdit(std::string name, T ReviewSession::*field, T value, bool merges) {
  return {std::move(name), [field, value](ReviewSession& s) { s.*field = value; },
          [field](ReviewSession& s, const ReviewSession& before) { s.*field = before.*field; },
          merges};
}

// The selection is one of a picked track and a brushed box: an edit of either sets both.
Edit selectionEdit(std::string name, int track, const std::optional<BrushedBox>& box) {
  return {std::move(name),
          [track, box](ReviewSession& s) {
            s.selectedTrack = track;
            s.brush = box;
          },
          [](ReviewSession& s, const ReviewSession& before) {
            s.selectedTrack = before.selectedTrack;
            s.brush = before.brush;
          },
          false};
}

// An edit of the plane list (and the selected plane, which follows it).
Edit planesEdit(std::string name, std::function<void(ReviewSession&)> change) {
  return {std::move(name), std::move(change),
          [](ReviewSession& s, const ReviewSession& before) {
            s.planes = before.planes;
            s.selectedPlane = before.selectedPlane;
          },
          false};
}

}  // namespace

Edit moveCursor(const Eigen::Vector3d& lps) {
  return fieldEdit("move the cursor", &ReviewSession::cursorLps, Eigen::Vector3d(lps), true);
}

Edit addPlane(const pipeline::MeasurementPlaneParameters& plane) {
  return planesEdit("add " + plane.name, [plane](ReviewSession& s) {
    s.planes.push_back(plane);
    s.selectedPlane = static_cast<int>(s.planes.size()) - 1;
  });
}

Edit changePlane(std::size_t index, const pipeline::MeasurementPlaneParameters& plane,
                 const std::string& how) {
  return planesEdit(how + " " + plane.name, [index, plane](ReviewSession& s) {
    if (index < s.planes.size()) s.planes[index] = plane;
  });
}

Edit removePlane(std::size_t index) {
  return planesEdit("remove a plane", [index](ReviewSession& s) {
    if (index >= s.planes.size()) return;
    s.planes.erase(s.planes.begin() + static_cast<std::ptrdiff_t>(index));
    if (s.selectedPlane >= static_cast<int>(s.planes.size()))
      s.selectedPlane = static_cast<int>(s.planes.size()) - 1;
  });
}

Edit changeParameters(const pipeline::CaseParameters& before,
                      const pipeline::CaseParameters& after) {
  // The keys (dotted paths of parameters.json's leaves) whose values differ.
  const nlohmann::json changes = nlohmann::json::diff(toJson(before), toJson(after));
  std::set<std::string> keys;
  for (const auto& change : changes) {
    std::string key = change.value("path", "");
    std::replace(key.begin(), key.end(), '/', '.');
    keys.insert(key.empty() ? key : key.substr(1));
  }
  const std::string name =
      keys.size() == 1 ? "set " + *keys.begin() : std::string("set the parameters");
  return fieldEdit(name, &ReviewSession::parameters, after, keys.size() == 1);
}

Edit selectTrack(int track) {
  return selectionEdit(track ? "select a vortex" : "clear the selection", track, std::nullopt);
}

Edit brushBox(const std::optional<BrushedBox>& box) {
  return selectionEdit(box ? "brush a box" : "clear the selection", 0, box);
}

Edit changeManualCutaways(const std::vector<render::Cutaway>& manual, const std::string& how) {
  return {how, [manual](ReviewSession& s) { s.cutaways.manual = manual; },
          [](ReviewSession& s, const ReviewSession& before) {
            s.cutaways.manual = before.cutaways.manual;
          },
          false};
}

Edit placeFoundCutaway(const std::optional<SessionCutaways::Found>& found, bool shown) {
  return {found ? "find a cutaway" : "find no cutaway",
          [found, shown](ReviewSession& s) {
            s.cutaways.found = found;
            s.cutaways.automatic = found && shown;
          },
          [](ReviewSession& s, const ReviewSession& before) {
            s.cutaways.found = before.cutaways.found;
            s.cutaways.automatic = before.cutaways.automatic;
          },
          false};
}

void EditHistory::apply(ReviewSession& state, const Edit& edit) {
  undone_.clear();
  if (edit.merges && !done_.empty() && done_.back().edit.merges &&
      done_.back().edit.name == edit.name) {
    done_.back().edit = edit;  // the run keeps the state before its first edit
  } else {
    done_.push_back({edit, state});
  }
  edit.apply(state);
}

std::string EditHistory::undoName() const { return done_.empty() ? "" : done_.back().edit.name; }

std::string EditHistory::redoName() const {
  return undone_.empty() ? "" : undone_.back().edit.name;
}

void EditHistory::undo(ReviewSession& state) {
  if (done_.empty()) return;
  Step step = std::move(done_.back());
  done_.pop_back();
  step.edit.restore(state, step.before);
  undone_.push_back(std::move(step));
}

void EditHistory::redo(ReviewSession& state) {
  if (undone_.empty()) return;
  Step step = std::move(undone_.back());
  undone_.pop_back();
  step.before = state;
  step.edit.apply(state);
  done_.push_back(std::move(step));
}

void EditHistory::clear() {
  done_.clear();
  undone_.clear();
}

}  // namespace flowlens::review
