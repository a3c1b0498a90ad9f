#pragma once
// The cutaways of a review, as a session keeps them: the reader's own primitives as drawn, the
// cut Find placed (on its follow grid, so that hill climbing goes on from it) and whether the
// automatic cut is shown. Their JSON form is the session's "cutaways" object.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "flowlens/cutaway/CutConfiguration.h"
#include "flowlens/render/Scene.h"

namespace flowlens::review {

struct SessionCutaways {
  std::vector<render::Cutaway> manual;
  struct Found {
    cutaway::CutGrid grid;
    cutaway::CutConfiguration configuration;
  };
  std::optional<Found> found;
  bool automatic = false;  // the found cut shown (and following the view)
};

nlohmann::json toJson(const SessionCutaways& cutaways);
// Throws InputError naming the key under "cutaways" that is wrong.
SessionCutaways sessionCutawaysFromJson(const nlohmann::json& json);

}  // namespace flowlens::review
