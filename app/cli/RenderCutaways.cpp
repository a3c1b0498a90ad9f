#include "RenderCutaways.h"

#include <sstream>

#include "ProgressLine.h"
#include "flowlens/core/Error.h"
#include "flowlens/cutaway/CutawayFile.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

constexpr double kBeta = 0.001;  // Table 2

std::vector<CutShape> shapesFromArgs(const CliArgs& args) {
  std::vector<CutShape> shapes;
  std::stringstream list(args.text("cutaway-shapes", "cuboid"));
  for (std::string name; std::getline(list, name, ',');) {
    if (name != "cuboid" && name != "sphere" && name != "cylinder")
      throw UsageError("--cutaway-shapes: '" + name + "' is not cuboid, sphere or cylinder");
    shapes.push_back(parseCutShape(name));
  }
  if (shapes.empty() || shapes.size() > static_cast<std::size_t>(render::kMaxCutaways))
    throw UsageError("--cutaway-shapes: one to " + std::to_string(render::kMaxCutaways) +
                     " shapes, comma-separated");
  return shapes;
}

render::Cutaway toRender(const cutaway::PlacedPrimitive& p) {
  const Eigen::Vector3f c = p.centreLps.cast<float>(), h = p.halfSizeMm.cast<float>();
  // The optimiser's primitives are axis-aligned, a cylinder along S: render's identity axes.
  return {p.shape, {c.x(), c.y(), c.z()}, glm::mat3(1.0f), {h.x(), h.y(), h.z()}};
}

render::Scene withCutaways(const render::Scene& scene, const cutaway::CutConfiguration& c,
                           const cutaway::CutGrid& grid) {
  render::Scene cut = scene;
  for (const auto& p : c) cut.cutaways.push_back(toRender(cutaway::place(p, grid)));
  return cut;
}

}  // namespace

fs::path cutawayFileFor(const fs::path& image) {
  fs::path file = image;
  file.replace_extension(".cutaways.json");
  return file;
}

void checkCutawayOptions(const CliArgs& args, const std::vector<ProtectedPath>& inputs) {
  if (!args.has("cutaway")) {
    for (const char* o : {"cutaway-shapes", "cutaway-grid", "cutaway-size", "seed"})
      if (args.has(o)) throw UsageError(std::string("--") + o + " needs --cutaway auto");
    return;
  }
  if (args.text("cutaway", "") != "auto") return;  // a file: read when it is applied
  shapesFromArgs(args);
  args.integer("cutaway-grid", 10, 2, 40);
  args.integer("cutaway-size", 128, 16, 1024);
  args.integer("seed", 1, 0, 1000000000);
  checkResultFile(cutawayFileFor(args.text("out", "")), inputs, cutaway::kCutawayFileSignature);
}

std::string applyCutaways(const CliArgs& args, render::Renderer& renderer, render::Scene& scene,
                          const render::Camera& camera, render::DisplayStyle style,
                          const render::StyleParameters& parameters, int width, int height) {
  if (!args.has("cutaway")) return {};
  // The rule of docs/cutaways.md: the vessel is in the way, the vortices are what to see.
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    auto& mesh = scene.meshes[m];
    mesh.cuttable = m == 0;
    mesh.interest.assign(mesh.mesh.pointsLps.size(), m == 0 ? -1.0f : 1.0f);
  }
  const int across = args.integer("cutaway-size", 128, 16, 1024);
  const int objectiveWidth = across, objectiveHeight = std::max(16, across * height / width);
  render::ObjectiveParameters objective;
  objective.opaque = render::isOpaque(style);
  if (style != render::DisplayStyle::Lic && style != render::DisplayStyle::Blended &&
      !objective.opaque)
    objective.transparency = parameters.transparency;
  const auto imageTerm = [&](const render::Scene& s) {
    return renderer.cutawayObjective(s, camera, objectiveWidth, objectiveHeight, objective);
  };
  const std::string given = args.text("cutaway", "");
  if (given != "auto") {
    const auto file = cutaway::readCutawayFile(given);
    if (file.primitives.size() > static_cast<std::size_t>(render::kMaxCutaways))
      throw InputError(given + ": " + std::to_string(file.primitives.size()) +
                       " primitives; at most " + std::to_string(render::kMaxCutaways) +
                       " can be drawn");
    const double uncut = imageTerm(scene);
    for (const auto& p : file.primitives) scene.cutaways.push_back(toRender(p));
    std::ostringstream line;
    line << "cutaways: " << file.primitives.size() << " from " << given
         << "; the objective's image term " << imageTerm(scene) << " (" << uncut << " without)";
    return line.str();
  }
  if (scene.meshes.size() < 2)
    throw UsageError(
        "--cutaway auto needs something to reveal: vortex surfaces, or a second "
        ".vtp surface inside the first");
  const auto [low, high] = scene.bounds();
  cutaway::CutGrid grid;
  grid.lowLps = {low.x, low.y, low.z};
  grid.highLps = {high.x, high.y, high.z};
  grid.cells = args.integer("cutaway-grid", 10, 2, 40);
  // A flat scene (one plane) still needs a box to place cuts in.
  for (int axis = 0; axis < 3; ++axis)
    if (!(grid.highLps[axis] - grid.lowLps[axis] > 1.0)) {
      grid.lowLps[axis] -= 0.5;
      grid.highLps[axis] += 0.5;
    }
  const double uncut = imageTerm(scene);
  const cutaway::CutObjective f = [&](const cutaway::CutConfiguration& c) {
    return imageTerm(withCutaways(scene, c, grid)) - cutaway::volumePenalty(c, grid, kBeta);
  };
  // Each primitive starts as the cell at the middle of the grid.
  const int mid = grid.cells / 2;
  cutaway::CutConfiguration start;
  for (CutShape s : shapesFromArgs(args))
    start.push_back({s, {mid, mid, mid}, {mid + 1, mid + 1, mid + 1}});
  cutaway::AnnealingParameters p;
  p.seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0, 1000000000));
  const auto found = cutaway::anneal(start, grid, f, p, makeProgressLine(args.has("quiet")));
  // Every configuration cuts something, so the best may still be worse than no cut at all
  // (the style shows the vortices well enough): then none is drawn.
  const bool pays = found.bestValue > uncut;
  cutaway::CutawayFile file;
  if (pays)
    for (const auto& g : found.best) file.primitives.push_back(cutaway::place(g, grid));
  file.search =
      cutaway::CutawayFile::Search{grid, found.best, found.bestValue, found.evaluations, p.seed};
  for (const auto& placed : file.primitives) scene.cutaways.push_back(toRender(placed));
  const fs::path written = cutawayFileFor(args.text("out", ""));
  cutaway::writeCutawayFile(written, file);
  std::ostringstream line;
  line << "cutaways: ";
  if (pays)
    line << cutaway::describe(found.best) << " on a " << grid.cells << "-cell grid, objective "
         << found.bestValue << " (" << uncut << " without)";
  else
    line << "none: the best, " << cutaway::describe(found.best) << ", scores " << found.bestValue
         << ", below the " << uncut << " of the whole picture";
  line << " after " << found.evaluations << " evaluations; wrote " << written.string();
  return line.str();
}

}  // namespace flowlens::cli
