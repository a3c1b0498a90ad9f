#include "RenderCutaways.h"

#include <sstream>

#include "ProgressLine.h"
#include "flowlens/core/Error.h"
#include "flowlens/cutaway/CutawayFile.h"
#include "flowlens/render/CutawaySearch.h"
#include "flowlens/review/CaseRender.h"
#include "flowlens/review/CaseRenderOptions.h"

namespace fs = std::filesystem;

namespace flowlens::cli {

fs::path cutawayFileFor(const fs::path& image) {
  fs::path file = image;
  file.replace_extension(".cutaways.json");
  return file;
}

void checkCutawayOptions(const OptionValues& args, const std::vector<ProtectedPath>& inputs) {
  if (!args.has("cutaway")) {
    if (args.has("cut-lines")) throw UsageError("--cut-lines needs --cutaway");
    if (args.has("cutaway-wanted")) throw UsageError("--cutaway-wanted needs --cutaway");
    for (const char* o : {"cutaway-shapes", "cutaway-grid", "cutaway-size", "seed"})
      if (args.has(o)) throw UsageError(std::string("--") + o + " needs --cutaway auto");
    return;
  }
  if (args.has("cutaway-wanted") &&
      (render::parseDisplayStyle(args.text("style")) != render::DisplayStyle::Lic ||
       args.text("lic-colour") == review::kMeshColours))
    throw UsageError(
        "--cutaway-wanted needs --style lic with a --lic-colour other than mesh (its values "
        "are the flow texture's colour)");
  if (args.text("cutaway") != review::kSearchCutaway) return;  // a file: read when applied
  checkResultFile(cutawayFileFor(args.text("out")), inputs, cutaway::kCutawayFileSignature);
}

std::string applyCutaways(const OptionValues& args, render::Renderer& renderer,
                          render::Scene& scene, const render::Camera& camera,
                          render::DisplayStyle style, const render::StyleParameters& parameters,
                          int width, int height) {
  if (!args.has("cutaway")) return {};
  scene.cutLineWidthMm =
      args.has("cut-lines") ? static_cast<float>(args.number("cut-lines")) : 0.0f;
  review::markCaseInterest(scene);
  if (args.has("cutaway-wanted")) {
    const auto range = args.numbers("cutaway-wanted");
    render::markInterestInRange(scene, static_cast<float>(range[0]), static_cast<float>(range[1]));
  }
  const review::AutomaticCutaway search = review::automaticCutawayFromOptions(args);
  const int across = search.objectiveWidth;
  const std::string given = args.text("cutaway");
  if (given != review::kSearchCutaway) {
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
  const auto found =
      review::openAutomaticCutaway(renderer, scene, camera, style, parameters, width, height,
                                   search, makeProgressLine(args.has("quiet")));
  const fs::path written = cutawayFileFor(args.text("out"));
  cutaway::writeCutawayFile(written, found.file);
  return "cutaways: " + found.summary + "; wrote " + written.string();
}

}  // namespace flowlens::cli
