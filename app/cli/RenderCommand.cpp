// flowlens-cli render: a processed case (vessel surface and the vortex surfaces of one frame, of
// the case's primary criterion unless --criterion says) or any .vtp surfaces to a PNG, headless,
// in one of the renderer's styles; the flow texture (lic) also reads the case's velocity.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include "Commands.h"
#include "RenderCutaways.h"
#include "flowlens/analysis/SurfaceColour.h"
#include "flowlens/analysis/SurfaceFlow.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/OutputSafety.h"
#include "flowlens/io/PngFile.h"
#include "flowlens/io/StudyExport.h"
#include "flowlens/io/VtpFile.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/render/Annotations.h"
#include "flowlens/render/DisplayStyle.h"
#include "flowlens/render/Palette.h"
#include "flowlens/render/RenderOptions.h"
#include "flowlens/render/Renderer.h"
#include "flowlens/review/CaseRender.h"
#include "flowlens/review/CaseRenderOptions.h"
#include "flowlens/review/CaseScene.h"
#include "flowlens/review/PathlineParticles.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

// --criterion, else the case's primary criterion.
std::string criterionToShow(const OptionValues& args, const pipeline::ProcessedCase& c) {
  return args.has("criterion") ? args.text("criterion") : c.primaryCriterion();
}

// The scene, and for the flow texture the case and frame its surfaces come from.
struct LoadedScene {
  render::Scene scene;
  std::vector<fs::path> cases;
  std::size_t frame = 0;
  std::optional<double> triggerTimeMs;  // of `frame`, when the scene comes from a case
  std::optional<render::ColourLegend> pathlineLegend;  // with --pathlines
};

// A case's pathlines as tubes, their colour legend kept for the picture; with
// --particle-tail-ms, each one's particle at the frame's time with its tail.
void addCasePathlines(const fs::path& caseDir, const OptionValues& args, std::size_t frame,
                      LoadedScene& loaded) {
  const bool fromLumen = args.text("pathlines-from") == "lumen";
  const fs::path file = caseDir / (fromLumen ? pipeline::case_files::kLumenPathlines
                                             : pipeline::case_files::kPathlines);
  if (!fs::exists(file))
    throw InputError(caseDir.string() + " has no " + file.filename().string() + ": process it " +
                     (fromLumen ? "with quantification.pathlines.lumen_seed_spacing_mm above 0"
                                : "with measurement planes (quantification.planes)"));
  std::vector<io::MeshScalars> arrays;
  const PolylineSet lines = io::readPolylinesVtp(file, &arrays);
  const auto speeds = std::find_if(arrays.begin(), arrays.end(), [](const io::MeshScalars& a) {
    return a.name == "speed_cm_per_s";
  });
  if (speeds == arrays.end())
    throw InputError(file.string() + ": has no point array speed_cm_per_s");
  if (!args.has("particle-tail-ms")) {
    loaded.pathlineLegend =
        review::addPathlines(loaded.scene, lines, speeds->values, review::kPathlineTubeRadiusMm);
    return;
  }
  const auto array = [&](const char* name) {
    const auto it = std::find_if(arrays.begin(), arrays.end(),
                                 [&](const io::MeshScalars& a) { return a.name == name; });
    if (it == arrays.end()) throw InputError(file.string() + ": has no point array " + name);
    return it->values;
  };
  analysis::TracePolylines traces{lines, array("time_ms"), speeds->values, array("seed")};
  const pipeline::ProcessedCase processed(caseDir);
  const auto times = processed.triggerTimesMs();
  if (frame >= times.size())
    throw UsageError("--frame: the case has " + std::to_string(times.size()) + " frames");
  const auto particles = review::particleTails(
      traces, times[frame], args.number("particle-tail-ms"), processed.rrIntervalMs());
  // Coloured on the whole pathlines' scale, so that stills of different frames compare.
  loaded.pathlineLegend = review::addPathlines(loaded.scene, particles.lines, particles.speedsCmS,
                                               review::kPathlineTubeRadiusMm, &speeds->values);
}

LoadedScene loadScene(const CommandLine& line, std::string& described) {
  const OptionValues& args = line.options;
  LoadedScene loaded;
  render::Scene& scene = loaded.scene;
  for (const auto& input : line.operands) {
    const fs::path path(input);
    if (pipeline::ProcessedCase::isCase(path)) {
      const pipeline::ProcessedCase processed(path);
      loaded.cases.push_back(path);
      const std::string criterion = criterionToShow(args, processed);
      if (args.has("criterion") && !processed.hasVortexSurfaces(criterion))
        throw InputError(path.string() + " has no " + criterion + " vortex surfaces (" +
                         pipeline::case_files::vortexSeries(criterion) + ")");
      const bool vortices = !args.has("no-vortices") && processed.hasVortexSurfaces(criterion);
      // --frame also with the vessel alone: its flow texture and wall shear are of a frame.
      const std::size_t frame = args.has("frame") ? static_cast<std::size_t>(args.integer("frame"))
                                : vortices        ? processed.frameOfLargestVortex(criterion)
                                                  : 0;
      review::CaseFrameScene shown;
      try {
        if (vortices) shown = review::caseScene(processed, criterion, frame);
      } catch (const InputError& e) {
        if (!args.has("frame")) throw;
        throw UsageError(std::string("--frame: ") + e.what());
      }
      if (!vortices) {
        const TriangleMesh vessel = processed.vesselSurface();
        shown.scene = review::caseScene(&vessel, {}, criterion);
      }
      for (auto& m : shown.scene.meshes) scene.meshes.push_back(std::move(m));
      if (args.has("pathlines")) addCasePathlines(path, args, frame, loaded);
      loaded.frame = frame;
      if (!vortices) continue;
      loaded.triggerTimeMs = shown.triggerTimeMs;
      described += path.string() + " (vessel and " + criterion + " vortices of frame " +
                   std::to_string(frame) + ", " + std::to_string(shown.triggerTimeMs) + " ms) ";
    } else if (path.extension() == ".vtp") {
      auto vtp = io::readVtp(path);
      // The first surface given is drawn as the vessel, the others as tracks.
      const bool vessel = scene.meshes.empty();
      scene.meshes.push_back({path.filename().string(), std::move(vtp.mesh),
                              vessel
                                  ? render::kVesselColour
                                  : render::trackColour(static_cast<int>(scene.meshes.size()) + 1),
                              vessel ? render::MeshRole::Vessel : render::MeshRole::Vortex});
      described += path.string() + " ";
    } else {
      throw InputError(input +
                       " is neither a processed case (with vessel_surface.vtp) nor a .vtp file");
    }
  }
  for (const auto& m : scene.meshes) {
    if (m.mesh.normals.size() != m.mesh.pointsLps.size())
      throw InputError("surface '" + m.name + "' has no per-point normals");
  }
  // An empty picture would look like a render that worked (a case whose vessel mask fills the
  // volume has no wall: process warns about it).
  if (std::all_of(scene.meshes.begin(), scene.meshes.end(),
                  [](const render::SceneMesh& m) { return m.mesh.triangles.empty(); })) {
    std::string names;
    for (const auto& m : scene.meshes) names += (names.empty() ? "'" : ", '") + m.name + "'";
    throw InputError("nothing to draw: " + names + " has no triangles");
  }
  if (args.has("frame") && loaded.cases.empty()) loaded.frame = args.integer("frame");
  if (args.has("pathlines-from") && !args.has("pathlines"))
    throw UsageError("--pathlines-from needs --pathlines");
  if (args.has("particle-tail-ms") && !args.has("pathlines"))
    throw UsageError("--particle-tail-ms needs --pathlines");
  if (args.has("pathlines") && loaded.cases.empty())
    throw UsageError("--pathlines needs a processed case");
  return loaded;
}

// --lic-colour's scalar (none for mesh).
std::optional<analysis::SurfaceColouring> licScalarFromArgs(const OptionValues& args) {
  const std::string name = args.text("lic-colour");
  if (name == review::kMeshColours) {
    if (args.has("colour-range")) throw UsageError("--colour-range: mesh colours have no scale");
    return std::nullopt;
  }
  const auto colouring = analysis::parseSurfaceColouring(name);  // one of the option's choices
  if (colouring == analysis::SurfaceColouring::Distance && !args.has("distance-from"))
    throw UsageError("--lic-colour distance needs --distance-from L,P,S (mm)");
  return colouring;
}

// Each surface's velocity for the flow texture (the vessel's a wall inset inside the lumen) at
// the scene's frame, and the --lic-colour scalar; the colour range from --colour-range, else
// analysis::defaultColourRange. Returns what the colours mean, for the user.
std::string addSurfaceVelocity(const OptionValues& args, LoadedScene& loaded,
                               render::LicParameters& lic,
                               std::optional<render::ColourLegend>& legend) {
  if (loaded.cases.size() != 1)
    throw UsageError("--style lic needs one processed case (its corrected velocity)");
  const auto colouring = licScalarFromArgs(args);
  Eigen::Vector3f from = Eigen::Vector3f::Zero();
  if (args.has("distance-from")) {
    const auto lps = args.numbers("distance-from");
    from = Eigen::Vector3d(lps[0], lps[1], lps[2]).cast<float>();
  }
  const FlowSeries series = io::importExportedStudy(loaded.cases.front());
  if (loaded.frame >= series.frameCount())
    throw UsageError("--frame: the case has " + std::to_string(series.frameCount()) + " frames");
  loaded.triggerTimeMs = series.triggerTimesMs[loaded.frame];
  const double inset =
      args.has("wall-inset") ? args.number("wall-inset") : analysis::defaultWallInsetMm(series);
  analysis::WallShear shear;  // only read for a wall shear colouring
  if (colouring && analysis::isWallShearColouring(*colouring)) {
    shear = pipeline::ProcessedCase(loaded.cases.front()).wallShear();
    if (shear.perFramePa.empty())
      throw InputError(loaded.cases.front().string() + " has no wall shear stress (" +
                       pipeline::case_files::kWallShearSeries + "): process it again");
  }
  const auto defaultRange = review::addSurfaceVelocity(loaded.scene, series, loaded.frame, inset,
                                                       colouring, from, &shear);
  if (!colouring) return "mesh colours";
  std::tie(lic.scalarLow, lic.scalarHigh) = *defaultRange;
  if (args.has("colour-range")) {
    const auto range = args.numbers("colour-range");
    lic.scalarLow = static_cast<float>(range[0]);
    lic.scalarHigh = static_cast<float>(range[1]);
  }
  legend = render::ColourLegend{lic.scalarLow, lic.scalarHigh,
                                analysis::surfaceColouringUnit(*colouring)};
  return analysis::colourLegend(*colouring, {lic.scalarLow, lic.scalarHigh});
}

}  // namespace

int runRender(const CommandLine& line) {
  const OptionValues& args = line.options;
  const render::PictureSetup picture = render::pictureFromOptions(args);
  const render::DisplayStyle style = picture.style;
  const int width = picture.width, height = picture.height;
  render::StyleParameters parameters = render::styleParametersFromOptions(args);
  parameters.lic.colouring =
      licScalarFromArgs(args) ? render::LicColouring::Scalar : render::LicColouring::Mesh;
  std::vector<ProtectedPath> inputs;
  for (const auto& p : line.operands) inputs.push_back({p, "input"});
  checkResultFile(args.text("out"), inputs, io::kPngSignature);
  checkCutawayOptions(args, inputs);
  // One colour legend per picture: the flow texture's or the pathlines'.
  if (args.has("pathlines") && style == render::DisplayStyle::Lic)
    throw UsageError("--pathlines: not with --style lic (both colour by a scale of their own)");
  std::string described;
  LoadedScene loaded = loadScene(line, described);
  std::string colours;
  render::ImageAnnotations annotations;
  if (style == render::DisplayStyle::Lic)
    colours = addSurfaceVelocity(args, loaded, parameters.lic, annotations.legend);
  if (loaded.pathlineLegend) annotations.legend = loaded.pathlineLegend;
  if (loaded.triggerTimeMs)
    annotations.timeLabel = review::frameTimeLabel(loaded.frame, *loaded.triggerTimeMs);
  render::Scene& scene = loaded.scene;
  const auto [low, high] = scene.bounds();
  render::Camera camera = render::Camera::fit(picture.view, low, high);
  camera.orbit(picture.azimuthDeg, picture.elevationDeg);
  camera.zoom(picture.zoom);

  auto context = render::createHeadlessContext(picture.context);
  render::Renderer renderer(*context);
  const std::string cutaways =
      applyCutaways(args, renderer, scene, camera, style, parameters, width, height);
  const glm::vec3 background = review::backgroundFor(style);
  render::RgbaImage image =
      render::renderInStyle(renderer, scene, camera, width, height, style, parameters, background);
  if (args.has("annotate")) render::annotateImage(image, camera, annotations, background);
  io::writePng(args.text("out"), {image.width, image.height, image.pixels});
  if (!args.has("quiet")) {
    std::cout << "rendered " << described << "(" << scene.meshes.size() << " surfaces) with "
              << render::displayStyleName(style) << " on " << renderer.glDescription() << "\nwrote "
              << args.text("out") << " (" << width << "x" << height << ")\n";
    if (!colours.empty()) std::cout << "colours: " << colours << "\n";
    if (!cutaways.empty()) std::cout << cutaways << "\n";
  }
  return 0;
}

}  // namespace flowlens::cli
