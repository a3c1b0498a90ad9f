#pragma once
// The options of a case render beyond the picture's (render/RenderOptions.h), described once
// (core/OptionSpec.h) for `flowlens-cli render` and its docs: which frame and criterion, the
// annotations, the flow texture's colouring, and the cutaways (docs/cutaways.md).

#include <vector>

#include "flowlens/core/OptionSpec.h"
#include "flowlens/review/CaseRender.h"

namespace flowlens::review {

// --lic-colour's value for the meshes' own colours (the others are analysis::SurfaceColouring's
// names), and --cutaway's value for a search (any other is a cutaway file).
inline constexpr const char* kMeshColours = "mesh";
inline constexpr const char* kSearchCutaway = "auto";

// --frame, --criterion, --no-vortices, --annotate, --lic-colour, --colour-range,
// --distance-from, --wall-inset.
std::vector<OptionSpec> caseSceneOptions();
// --cutaway, --cutaway-shapes, --cutaway-grid, --cutaway-size, --seed, --cut-lines,
// --cutaway-wanted.
std::vector<OptionSpec> cutawayOptions();

// The search that --cutaway auto runs.
AutomaticCutaway automaticCutawayFromOptions(const OptionValues& values);

}  // namespace flowlens::review
