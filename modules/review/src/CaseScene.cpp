#include "flowlens/review/CaseScene.h"

#include "flowlens/render/Palette.h"

namespace flowlens::review {

render::Scene caseScene(const TriangleMesh* vessel, std::vector<pipeline::TrackSurface> tracks,
                        const std::string& criterion, int selectedTrack) {
  render::Scene scene;
  if (vessel)
    scene.meshes.push_back({"vessel", *vessel, render::kVesselColour, render::MeshRole::Vessel});
  for (auto& t : tracks) {
    const bool selected = t.track == selectedTrack;
    scene.meshes.push_back({criterion + " track " + std::to_string(t.track), std::move(t.mesh),
                            selected ? render::kSelectionColour : render::trackColour(t.track),
                            selected ? render::MeshRole::Selection : render::MeshRole::Vortex});
  }
  return scene;
}

CaseFrameScene caseScene(const pipeline::ProcessedCase& processed, const std::string& criterion,
                         std::size_t frame) {
  CaseFrameScene out;
  const TriangleMesh vessel = processed.vesselSurface();
  if (!processed.hasVortexSurfaces(criterion)) {
    out.scene = caseScene(&vessel, {}, criterion);
    return out;
  }
  auto surfaces = processed.vortexSurfaces(criterion, frame);
  out.scene = caseScene(&vessel, std::move(surfaces.tracks), criterion);
  out.hasVortices = true;
  out.triggerTimeMs = surfaces.triggerTimeMs;
  return out;
}

std::vector<std::size_t> meshesOfRole(const render::Scene& scene, render::MeshRole role) {
  std::vector<std::size_t> out;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    if (scene.meshes[m].role == role) out.push_back(m);
  return out;
}

std::optional<std::pair<float, float>> addSurfaceVelocity(
    render::Scene& scene, const FlowSeries& series, std::size_t frame, double wallInsetMm,
    std::optional<analysis::SurfaceColouring> colouring, const Eigen::Vector3f& from) {
  std::vector<float> values;
  for (auto& m : scene.meshes) {
    const auto t =
        analysis::surfaceTexturing(series, m.mesh, static_cast<double>(frame),
                                   m.role == render::MeshRole::Vessel ? wallInsetMm : 0.0,
                                   colouring.value_or(analysis::SurfaceColouring::Speed), from);
    m.vectorsLps.clear();
    for (const auto& v : t.velocityCmS) m.vectorsLps.emplace_back(v[0], v[1], v[2]);
    m.scalars.clear();
    if (!colouring) continue;
    m.scalars = t.colourValues;
    values.insert(values.end(), m.scalars.begin(), m.scalars.end());
  }
  if (!colouring) return std::nullopt;
  return analysis::defaultColourRange(*colouring, std::move(values), series);
}

}  // namespace flowlens::review
