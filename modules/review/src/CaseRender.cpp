#include "flowlens/review/CaseRender.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "flowlens/analysis/SurfaceColour.h"
#include "flowlens/analysis/SurfaceFlow.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/StudyExport.h"
#include "flowlens/review/CaseScene.h"

namespace flowlens::review {

FoundCutaway openAutomaticCutaway(render::Renderer& renderer, render::Scene& scene,
                                  const render::Camera& camera, render::DisplayStyle style,
                                  const render::StyleParameters& parameters, int width, int height,
                                  const AutomaticCutaway& search, const Progress& progress) {
  if (!render::hasWantedPoints(scene))
    throw InputError(
        "an automatic cutaway needs something to reveal: vortex surfaces, a second surface "
        "inside the first, or wanted points");
  const int across = search.objectiveWidth;
  const render::CutawayView view{scene, camera, render::objectiveParametersFor(style, parameters),
                                 across, std::max(16, across * height / width)};
  cutaway::AnnealingParameters annealing;
  annealing.seed = search.seed;
  const auto found =
      render::findCutaways(renderer, view, search.shapes, search.gridCells, annealing, progress);
  const auto& best = found.search;
  FoundCutaway out;
  if (found.pays())
    for (const auto& g : best.best) out.file.primitives.push_back(cutaway::place(g, found.grid));
  out.file.search = cutaway::CutawayFile::Search{found.grid, best.best, best.bestValue,
                                                 best.evaluations, annealing.seed};
  for (const auto& placed : out.file.primitives)
    scene.cutaways.push_back(render::toRenderCutaway(placed));
  std::ostringstream line;
  if (found.pays())
    line << cutaway::describe(best.best) << " on a " << found.grid.cells << "-cell grid, objective "
         << best.bestValue << " (" << found.uncutImageTerm << " without); what is wanted is in "
         << "plain sight in " << std::lround(100.0 * found.unobstructedCut) << " % of its pixels ("
         << std::lround(100.0 * found.unobstructedUncut) << " % uncut)";
  else
    line << "none: the best, " << cutaway::describe(best.best) << ", scores " << best.bestValue
         << ", below the " << found.uncutImageTerm << " of the whole picture";
  line << " after " << best.evaluations << " evaluations";
  out.summary = line.str();
  return out;
}

void markCaseInterest(render::Scene& scene) {
  render::markInterestByRole(scene, meshesOfRole(scene, render::MeshRole::Vortex));
}

glm::vec3 backgroundFor(render::DisplayStyle style) {
  return style == render::DisplayStyle::Lic ? glm::vec3(0.0f) : glm::vec3(1.0f);
}

std::string frameTimeLabel(std::size_t frame, double triggerTimeMs) {
  return "frame " + std::to_string(frame) + " \u00b7 " +
         std::to_string(static_cast<long>(std::lround(triggerTimeMs))) + " ms";
}

CaseImage renderCase(render::Renderer& renderer, const pipeline::ProcessedCase& processed,
                     const CaseView& view, const Progress& progress) {
  const std::string criterion = processed.primaryCriterion();
  const std::size_t frame = processed.frameOfLargestVortex(criterion);
  CaseFrameScene shown = caseScene(processed, criterion, frame);
  render::Scene& scene = shown.scene;
  render::StyleParameters parameters = view.parameters;
  render::ImageAnnotations annotations;
  std::optional<double> triggerTimeMs;
  if (shown.hasVortices) triggerTimeMs = shown.triggerTimeMs;
  if (view.style == render::DisplayStyle::Lic) {
    const FlowSeries series = io::importExportedStudy(processed.directory());
    if (frame >= series.frameCount())
      throw InputError(processed.directory().string() + ": frame " + std::to_string(frame) +
                       " of the vortices is past the study's " +
                       std::to_string(series.frameCount()) + " frames");
    triggerTimeMs = series.triggerTimesMs[frame];
    const bool scalar = parameters.lic.colouring == render::LicColouring::Scalar;
    const auto colouring = scalar ? std::optional(analysis::SurfaceColouring::Speed) : std::nullopt;
    const auto range =
        addSurfaceVelocity(scene, series, frame, analysis::defaultWallInsetMm(series), colouring,
                           Eigen::Vector3f::Zero());
    if (range) {
      std::tie(parameters.lic.scalarLow, parameters.lic.scalarHigh) = *range;
      annotations.legend = render::ColourLegend{parameters.lic.scalarLow, parameters.lic.scalarHigh,
                                                analysis::surfaceColouringUnit(*colouring)};
    }
  }
  if (triggerTimeMs) annotations.timeLabel = frameTimeLabel(frame, *triggerTimeMs);
  const auto [low, high] = scene.bounds();
  const render::Camera camera = render::Camera::fit(view.view, low, high);
  CaseImage out;
  if (view.cutaway) {
    scene.cutLineWidthMm = view.cutLineWidthMm;
    markCaseInterest(scene);
    out.cutaway = openAutomaticCutaway(renderer, scene, camera, view.style, parameters, view.width,
                                       view.height, *view.cutaway, progress);
  }
  const glm::vec3 background = backgroundFor(view.style);
  out.image = render::renderInStyle(renderer, scene, camera, view.width, view.height, view.style,
                                    parameters, background);
  if (view.annotate) render::annotateImage(out.image, camera, annotations, background);
  return out;
}

}  // namespace flowlens::review
