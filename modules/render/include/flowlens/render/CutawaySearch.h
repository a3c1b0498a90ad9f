#pragma once
// Automatic cutaways on a rendered scene (docs/cutaways.md): the optimiser of modules/cutaway
// run on Eq. 1 as this renderer draws it. `flowlens-cli render --cutaway auto` and the
// workstation's Find and follow both go through here.

#include <vector>

#include "flowlens/core/Progress.h"
#include "flowlens/cutaway/Annealing.h"
#include "flowlens/render/Camera.h"
#include "flowlens/render/Renderer.h"
#include "flowlens/render/Scene.h"

namespace flowlens::render {

// Table 2's beta: the weight of the primitives' volume against the picture.
inline constexpr double kCutawayVolumeWeight = 0.001;
// Table 2's grid (n cells per axis), and the objective image's width in pixels (its height
// follows the view's aspect): what a search uses unless the user says otherwise.
inline constexpr int kDefaultCutawayGridCells = 10;
inline constexpr int kDefaultObjectiveWidth = 128;
// The grids a user may ask for: coarser cannot place a cut, finer takes hours.
inline constexpr int kMinCutawayGridCells = 2, kMaxCutawayGridCells = 40;

// The degree of interest by role (docs/cutaways.md): a vessel (MeshRole) is in the way (-1)
// and can be cut; the meshes in `wanted` are what to see (+1) and stay whole; any other mesh
// is neither (0) and can be cut. Sets every mesh's interest and cuttable.
void markInterestByRole(Scene& scene, const std::vector<std::size_t>& wanted);
// A rule over a scalar: every vertex whose `scalars` value lies in [low, high] is wanted (+1),
// on any mesh that has scalars (e.g. the flow texture's speed on the vessel wall); the other
// vertices keep their interest. Call after markInterestByRole.
void markInterestInRange(Scene& scene, float low, float high);
// Some point has positive interest: there is something for a cut to reveal.
bool hasWantedPoints(const Scene& scene);

// The grid the primitives' boxes lie on, `cells` per axis: the box of the wanted points (those
// with positive interest) grown on every side by its largest extent, within the scene's
// bounding box (the whole box when nothing is wanted). An axis along which the scene is flat
// gets 1 mm, so that a box still has a volume.
cutaway::CutGrid cutGridOver(const Scene& scene, int cells);

// A placed primitive as the renderer draws it (axis-aligned, a cylinder along S).
Cutaway toRenderCutaway(const cutaway::PlacedPrimitive& primitive);
// The configuration's primitives as the renderer draws them.
std::vector<Cutaway> placedCutaways(const cutaway::CutConfiguration& configuration,
                                    const cutaway::CutGrid& grid);
// `scene` with the configuration's primitives added to its cutaways.
Scene withCutaways(const Scene& scene, const cutaway::CutConfiguration& configuration,
                   const cutaway::CutGrid& grid);

// Eq. 1 for one view: the scene (with its interest) through `camera`, rendered at
// width x height with `parameters`.
struct CutawayView {
  Scene scene;
  Camera camera;
  ObjectiveParameters parameters;
  int width = 128, height = 128;
};
// f of Eq. 1: the image term less the volume penalty, on the view's layers prepared once
// (PreparedObjective). It refers to `renderer`, which must outlive it; the view is read now.
cutaway::CutObjective cutawayObjectiveOf(Renderer& renderer, const CutawayView& view,
                                         const cutaway::CutGrid& grid);

// How much of what is wanted is in plain sight: of the pixels where a wanted surface (a
// triangle whose corners' mean interest is positive) is drawn, the share in which it is the
// nearest surface, nothing drawn in front of it. 0 when nothing wanted is drawn. From the
// illustration buffer of the scene with its cutaways (Renderer::captureFragments).
double unobstructedShare(const FragmentLayers& layers, const Scene& scene);
// The same for a view, rendered at its size.
double unobstructedShare(Renderer& renderer, const CutawayView& view);

// What annealing found, and whether it beats drawing no cutaway: every configuration cuts
// something, so its best may still lose to the whole picture (then none should be drawn).
// The wanted surfaces' unobstructedShare without the cut and with the best one, for the reader.
struct FoundCutaways {
  cutaway::CutGrid grid;
  cutaway::AnnealingResult search;
  double uncutImageTerm = 0.0;
  double unobstructedUncut = 0.0, unobstructedCut = 0.0;
  bool pays() const { return search.bestValue > uncutImageTerm; }
};
// Annealing of `shapes` on a `cells` grid over the view's scene, each primitive starting as
// the middle cell. Progress and cancellation as cutaway::anneal's.
FoundCutaways findCutaways(Renderer& renderer, const CutawayView& view,
                           const std::vector<CutShape>& shapes, int cells,
                           const cutaway::AnnealingParameters& parameters,
                           const Progress& progress = {});

// The grid hill climbing follows a found configuration on after a camera or time change
// (thesis 3.3): the search's grid twice as fine.
inline constexpr int kFollowRefinement = 2;

// One step of hill climbing for the view as it is now (new camera or frame): `current` on
// `grid`, each neighbour rendered once.
cutaway::ClimbStep followCutaways(Renderer& renderer, const CutawayView& view,
                                  const cutaway::CutGrid& grid,
                                  const cutaway::CutConfiguration& current);

}  // namespace flowlens::render
