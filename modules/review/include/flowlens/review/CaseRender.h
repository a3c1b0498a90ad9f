#pragma once
// A processed case drawn headless, in-process: the scene of CaseScene.h at the frame of the
// case's largest vortex, from a patient-named view, in one display style, with an automatic
// cutaway when asked and the image annotations (triad, scale bar, colour legend, frame time).
// The pieces are the ones `flowlens-cli render` puts together from its options, so the case
// report, the regression image and the workstation's report export draw what it draws.

#include <optional>
#include <string>
#include <vector>

#include "flowlens/core/CutShape.h"
#include "flowlens/core/Progress.h"
#include "flowlens/cutaway/CutawayFile.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/render/Annotations.h"
#include "flowlens/render/Camera.h"
#include "flowlens/render/CutawaySearch.h"
#include "flowlens/render/DisplayStyle.h"
#include "flowlens/render/Renderer.h"

namespace flowlens::review {

// An automatic cutaway's search (docs/cutaways.md): annealing of `shapes` on a grid of `gridCells`
// over an objective image `objectiveWidth` pixels across (its height in the picture's aspect).
struct AutomaticCutaway {
  int gridCells = render::kDefaultCutawayGridCells;
  int objectiveWidth = render::kDefaultObjectiveWidth;
  std::vector<CutShape> shapes = {CutShape::Cuboid};
  std::uint64_t seed = 1;
};

// The rule of docs/cutaways.md for a case: the vessel is in the way, the vortices are what to
// see (render::markInterestByRole).
void markCaseInterest(render::Scene& scene);

// Searches and, when a cut pays for its volume, adds it to `scene`, whose interest is set
// (markCaseInterest, then any other rule). Returns the cutaway file of the search (no
// primitives when none pays). Throws InputError when the scene has nothing to reveal.
struct FoundCutaway {
  cutaway::CutawayFile file;
  std::string summary;  // for the user: what was found, or why nothing was
};
FoundCutaway openAutomaticCutaway(render::Renderer& renderer, render::Scene& scene,
                                  const render::Camera& camera, render::DisplayStyle style,
                                  const render::StyleParameters& parameters, int width, int height,
                                  const AutomaticCutaway& search, const Progress& progress = {});

// The background a style is drawn on: black for the flow texture (its streaks' gaps show it,
// and black gives them the most contrast), white otherwise.
glm::vec3 backgroundFor(render::DisplayStyle style);

// The frame's label in the picture: "frame 4 · 300 ms".
std::string frameTimeLabel(std::size_t frame, double triggerTimeMs);

struct CaseView {
  render::DisplayStyle style = render::DisplayStyle::Smart;
  render::StyleParameters parameters;  // the flow texture coloured by speed unless changed
  render::ViewPreset view = render::ViewPreset::Left;
  int width = 640, height = 480;
  bool annotate = true;
  std::optional<AutomaticCutaway> cutaway;
  float cutLineWidthMm = 0.0f;  // with a cutaway
};

struct CaseImage {
  render::RgbaImage image;
  std::optional<FoundCutaway> cutaway;  // when one was searched for
};

// The case drawn as `view` says, its primary criterion's vortices at the frame of the largest
// vortex. Throws InputError (an unreadable case, a cutaway with nothing to reveal) and
// render::RenderError.
CaseImage renderCase(render::Renderer& renderer, const pipeline::ProcessedCase& processed,
                     const CaseView& view, const Progress& progress = {});

}  // namespace flowlens::review
