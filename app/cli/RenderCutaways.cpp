#include "RenderCutaways.h"

#include <sstream>

#include "ProgressLine.h"
#include "flowlens/core/Error.h"
#include "flowlens/cutaway/CutawayFile.h"
#include "flowlens/render/CutawaySearch.h"
#include "flowlens/review/CaseRender.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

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

}  // namespace

fs::path cutawayFileFor(const fs::path& image) {
  fs::path file = image;
  file.replace_extension(".cutaways.json");
  return file;
}

void checkCutawayOptions(const CliArgs& args, const std::vector<ProtectedPath>& inputs) {
  if (!args.has("cutaway")) {
    if (args.has("cut-lines")) throw UsageError("--cut-lines needs --cutaway");
    if (args.has("cutaway-wanted")) throw UsageError("--cutaway-wanted needs --cutaway");
    for (const char* o : {"cutaway-shapes", "cutaway-grid", "cutaway-size", "seed"})
      if (args.has(o)) throw UsageError(std::string("--") + o + " needs --cutaway auto");
    return;
  }
  args.number("cut-lines", 0.0, 0.0, 20.0);
  if (args.has("cutaway-wanted")) {
    if (args.text("style", "smart") != "lic" || args.text("lic-colour", "speed") == "mesh")
      throw UsageError(
          "--cutaway-wanted needs --style lic with a --lic-colour other than mesh (its values "
          "are the flow texture's colour)");
    const auto range = args.numbers("cutaway-wanted", 2, -1e6, 1e6);
    if (!(range[1] >= range[0])) throw UsageError("--cutaway-wanted: LOW must not be above HIGH");
  }
  if (args.text("cutaway", "") != "auto") return;  // a file: read when it is applied
  shapesFromArgs(args);
  args.integer("cutaway-grid", render::kDefaultCutawayGridCells, 2, 40);
  args.integer("cutaway-size", render::kDefaultObjectiveWidth, 16, 1024);
  args.integer("seed", 1, 0, 1000000000);
  checkResultFile(cutawayFileFor(args.text("out", "")), inputs, cutaway::kCutawayFileSignature);
}

std::string applyCutaways(const CliArgs& args, render::Renderer& renderer, render::Scene& scene,
                          const render::Camera& camera, render::DisplayStyle style,
                          const render::StyleParameters& parameters, int width, int height) {
  if (!args.has("cutaway")) return {};
  scene.cutLineWidthMm = static_cast<float>(args.number("cut-lines", 0.0, 0.0, 20.0));
  review::markCaseInterest(scene);
  if (args.has("cutaway-wanted")) {
    const auto range = args.numbers("cutaway-wanted", 2, -1e6, 1e6);
    render::markInterestInRange(scene, static_cast<float>(range[0]), static_cast<float>(range[1]));
  }
  const int across = args.integer("cutaway-size", render::kDefaultObjectiveWidth, 16, 1024);
  const std::string given = args.text("cutaway", "");
  if (given != "auto") {
    const render::ObjectiveParameters objective = render::objectiveParametersFor(style, parameters);
    const int objectiveHeight = std::max(16, across * height / width);
    const auto file = cutaway::readCutawayFile(given);
    if (file.primitives.size() > static_cast<std::size_t>(render::kMaxCutaways))
      throw InputError(given + ": " + std::to_string(file.primitives.size()) +
                       " primitives; at most " + std::to_string(render::kMaxCutaways) +
                       " can be drawn");
    const auto term = [&] {
      return renderer.cutawayObjective(scene, camera, across, objectiveHeight, objective);
    };
    const double uncut = term();
    for (const auto& p : file.primitives) scene.cutaways.push_back(render::toRenderCutaway(p));
    std::ostringstream line;
    line << "cutaways: " << file.primitives.size() << " from " << given
         << "; the objective's image term " << term() << " (" << uncut << " without)";
    return line.str();
  }
  if (!render::hasWantedPoints(scene))
    throw UsageError(
        "--cutaway auto needs something to reveal: vortex surfaces, a second .vtp surface "
        "inside the first, or --cutaway-wanted points");
  review::AutomaticCutaway search;
  search.gridCells = args.integer("cutaway-grid", render::kDefaultCutawayGridCells, 2, 40);
  search.objectiveWidth = across;
  search.shapes = shapesFromArgs(args);
  search.seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0, 1000000000));
  const auto found =
      review::openAutomaticCutaway(renderer, scene, camera, style, parameters, width, height,
                                   search, makeProgressLine(args.has("quiet")));
  const fs::path written = cutawayFileFor(args.text("out", ""));
  cutaway::writeCutawayFile(written, found.file);
  return "cutaways: " + found.summary + "; wrote " + written.string();
}

}  // namespace flowlens::cli
