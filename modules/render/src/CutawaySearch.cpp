#include "flowlens/render/CutawaySearch.h"

#include <algorithm>
#include <limits>
#include <memory>

namespace flowlens::render {

void markInterestByRole(Scene& scene, const std::vector<std::size_t>& wanted) {
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    SceneMesh& mesh = scene.meshes[m];
    const bool isWanted = std::find(wanted.begin(), wanted.end(), m) != wanted.end();
    mesh.cuttable = !isWanted;
    mesh.interest.assign(mesh.mesh.pointsLps.size(), isWanted                        ? 1.0f
                                                     : mesh.role == MeshRole::Vessel ? -1.0f
                                                                                     : 0.0f);
  }
}

void markInterestInRange(Scene& scene, float low, float high) {
  for (SceneMesh& mesh : scene.meshes)
    for (std::size_t v = 0; v < mesh.scalars.size() && v < mesh.interest.size(); ++v)
      if (mesh.scalars[v] >= low && mesh.scalars[v] <= high) mesh.interest[v] = 1.0f;
}

bool hasWantedPoints(const Scene& scene) {
  return std::any_of(scene.meshes.begin(), scene.meshes.end(), [](const SceneMesh& m) {
    return std::any_of(m.interest.begin(), m.interest.end(), [](float i) { return i > 0.0f; });
  });
}

cutaway::CutGrid cutGridOver(const Scene& scene, int cells) {
  const auto [low, high] = scene.bounds();
  cutaway::CutGrid grid;
  grid.lowLps = {low.x, low.y, low.z};
  grid.highLps = {high.x, high.y, high.z};
  grid.cells = cells;
  // The box of the wanted points.
  Eigen::Vector3d from = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d to = -from;
  for (const auto& m : scene.meshes)
    for (std::size_t v = 0; v < m.interest.size() && v < m.mesh.pointsLps.size(); ++v)
      if (m.interest[v] > 0.0f) {
        from = from.cwiseMin(m.mesh.pointsLps[v].cast<double>());
        to = to.cwiseMax(m.mesh.pointsLps[v].cast<double>());
      }
  if (from.x() <= to.x()) {
    // Where a cut helps: around what is wanted, as far again on every side as it is large,
    // so that the wall in front of it from any side lies in the box.
    const double grow = (to - from).maxCoeff();
    grid.lowLps = grid.lowLps.cwiseMax((from.array() - grow).matrix());
    grid.highLps = grid.highLps.cwiseMin((to.array() + grow).matrix());
  }
  for (int axis = 0; axis < 3; ++axis)
    if (!(grid.highLps[axis] - grid.lowLps[axis] > 1.0)) {
      grid.lowLps[axis] -= 0.5;
      grid.highLps[axis] += 0.5;
    }
  return grid;
}

Cutaway toRenderCutaway(const cutaway::PlacedPrimitive& primitive) {
  const Eigen::Vector3f c = primitive.centreLps.cast<float>();
  const Eigen::Vector3f h = primitive.halfSizeMm.cast<float>();
  return {primitive.shape, {c.x(), c.y(), c.z()}, glm::mat3(1.0f), {h.x(), h.y(), h.z()}};
}

std::vector<Cutaway> placedCutaways(const cutaway::CutConfiguration& configuration,
                                    const cutaway::CutGrid& grid) {
  std::vector<Cutaway> out;
  for (const auto& p : configuration) out.push_back(toRenderCutaway(place(p, grid)));
  return out;
}

Scene withCutaways(const Scene& scene, const cutaway::CutConfiguration& configuration,
                   const cutaway::CutGrid& grid) {
  Scene cut = scene;
  const auto placed = placedCutaways(configuration, grid);
  cut.cutaways.insert(cut.cutaways.end(), placed.begin(), placed.end());
  return cut;
}

namespace {

using SharedObjective = std::shared_ptr<PreparedObjective>;

SharedObjective prepare(Renderer& renderer, const CutawayView& view) {
  return std::make_shared<PreparedObjective>(renderer.prepareCutawayObjective(
      view.scene, view.camera, view.width, view.height, view.parameters));
}

cutaway::CutObjective objectiveOf(SharedObjective prepared, const cutaway::CutGrid& grid) {
  return [prepared, grid](const cutaway::CutConfiguration& c) {
    return prepared->imageTerm(placedCutaways(c, grid)) -
           cutaway::volumePenalty(c, grid, kCutawayVolumeWeight);
  };
}

}  // namespace

cutaway::CutObjective cutawayObjectiveOf(Renderer& renderer, const CutawayView& view,
                                         const cutaway::CutGrid& grid) {
  return objectiveOf(prepare(renderer, view), grid);
}

double unobstructedShare(const FragmentLayers& layers, const Scene& scene) {
  // Whether each mesh's triangles are wanted, worked out once.
  std::vector<std::vector<bool>> wanted(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const SceneMesh& mesh = scene.meshes[m];
    if (mesh.interest.size() != mesh.mesh.pointsLps.size()) continue;
    for (const auto& t : mesh.mesh.triangles)
      wanted[m].push_back(mesh.interest[t[0]] + mesh.interest[t[1]] + mesh.interest[t[2]] > 0.0f);
  }
  const auto isWanted = [&](const Fragment& f) {
    return f.mesh < wanted.size() && f.primitive < wanted[f.mesh].size() &&
           wanted[f.mesh][f.primitive];
  };
  std::size_t drawn = 0, inFront = 0;
  for (std::size_t p = 0; p < layers.count.size(); ++p) {
    const auto first = layers.fragments.begin() + layers.first[p];
    const auto last = first + layers.count[p];
    if (std::none_of(first, last, isWanted)) continue;
    ++drawn;
    if (isWanted(*first)) ++inFront;
  }
  return drawn ? static_cast<double>(inFront) / static_cast<double>(drawn) : 0.0;
}

double unobstructedShare(Renderer& renderer, const CutawayView& view) {
  return unobstructedShare(
      renderer.captureFragments(view.scene, view.camera, view.width, view.height), view.scene);
}

FoundCutaways findCutaways(Renderer& renderer, const CutawayView& view,
                           const std::vector<CutShape>& shapes, int cells,
                           const cutaway::AnnealingParameters& parameters,
                           const Progress& progress) {
  FoundCutaways found;
  found.grid = cutGridOver(view.scene, cells);
  const SharedObjective prepared = prepare(renderer, view);
  found.uncutImageTerm = prepared->imageTerm({});
  const int mid = cells / 2;
  cutaway::CutConfiguration start;
  for (CutShape s : shapes) start.push_back({s, {mid, mid, mid}, {mid + 1, mid + 1, mid + 1}});
  const auto f = objectiveOf(prepared, found.grid);
  // An evaluation is a rendering: a cancel waits for one, not for a whole temperature.
  const cutaway::CutObjective cancellable = [&](const cutaway::CutConfiguration& c) {
    progress.throwIfCancelled();
    return f(c);
  };
  found.search = cutaway::anneal(start, found.grid, cancellable, parameters, progress);
  found.unobstructedUncut = unobstructedShare(renderer, view);
  CutawayView cut = view;
  cut.scene = withCutaways(view.scene, found.search.best, found.grid);
  found.unobstructedCut = unobstructedShare(renderer, cut);
  return found;
}

cutaway::ClimbStep followCutaways(Renderer& renderer, const CutawayView& view,
                                  const cutaway::CutGrid& grid,
                                  const cutaway::CutConfiguration& current) {
  const auto f = cutawayObjectiveOf(renderer, view, grid);
  return cutaway::hillClimbStep(current, f(current), grid, f);
}

}  // namespace flowlens::render
