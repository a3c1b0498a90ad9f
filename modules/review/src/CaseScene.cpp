#include "flowlens/review/CaseScene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "flowlens/core/Error.h"
#include "flowlens/render/Palette.h"
#include "flowlens/render/Shapes.h"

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

namespace {

// The wall's values of a wall shear colouring, one per vertex of a wall of `vertices` points
// (NaN without a wall shear).
std::vector<float> wallShearValues(const analysis::WallShear* shear, std::size_t vertices,
                                   analysis::SurfaceColouring colouring, std::size_t frame) {
  if (!shear || shear->perFramePa.empty())
    return std::vector<float>(vertices, std::numeric_limits<float>::quiet_NaN());
  if (frame >= shear->perFramePa.size() || shear->perFramePa[frame].size() != vertices)
    throw std::logic_error("a wall shear stress of another wall or series");
  switch (colouring) {
    case analysis::SurfaceColouring::TimeAveragedWallShear:
      return shear->timeAveragedPa;
    case analysis::SurfaceColouring::OscillatoryShearIndex:
      return shear->oscillatoryShearIndex;
    default:
      break;
  }
  std::vector<float> out;
  for (const auto& w : shear->perFramePa[frame]) out.push_back(w.norm());
  return out;
}

}  // namespace

std::optional<std::pair<float, float>> addSurfaceVelocity(
    render::Scene& scene, const FlowSeries& series, std::size_t frame, double wallInsetMm,
    std::optional<analysis::SurfaceColouring> colouring, const Eigen::Vector3f& from,
    const analysis::WallShear* wallShear) {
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
    if (analysis::isWallShearColouring(*colouring) && m.role == render::MeshRole::Vessel)
      m.scalars = wallShearValues(wallShear, m.mesh.pointsLps.size(), *colouring, frame);
    values.insert(values.end(), m.scalars.begin(), m.scalars.end());
  }
  if (!colouring) return std::nullopt;
  return analysis::defaultColourRange(*colouring, std::move(values), series);
}

render::ColourLegend addPathlines(render::Scene& scene, const PolylineSet& lines,
                                  const std::vector<float>& speedsCmS, float radiusMm,
                                  const std::vector<float>* scaleSpeedsCmS) {
  if (speedsCmS.size() != lines.pointsLps.size())
    throw InputError("pathlines: " + std::to_string(speedsCmS.size()) + " speeds for " +
                     std::to_string(lines.pointsLps.size()) + " points");
  std::vector<float> sorted = scaleSpeedsCmS ? *scaleSpeedsCmS : speedsCmS;
  std::sort(sorted.begin(), sorted.end());
  // The 99th percentile, so that one fast point does not wash out the rest (1 cm/s at least).
  const float high =
      sorted.empty()
          ? 1.0f
          : std::max(
                1.0f,
                sorted[static_cast<std::size_t>(0.99 * static_cast<double>(sorted.size() - 1))]);
  const auto binOf = [&](float speed) {
    return std::clamp(static_cast<int>(speed / high * kPathlineColourBins), 0,
                      kPathlineColourBins - 1);
  };
  std::vector<TriangleMesh> bins(kPathlineColourBins);
  const auto append = [](TriangleMesh& to, const TriangleMesh& piece) {
    const auto offset = static_cast<std::uint32_t>(to.pointsLps.size());
    to.pointsLps.insert(to.pointsLps.end(), piece.pointsLps.begin(), piece.pointsLps.end());
    to.normals.insert(to.normals.end(), piece.normals.begin(), piece.normals.end());
    for (auto t : piece.triangles)
      to.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  };
  const std::size_t every = (lines.lines.size() + kMaxPathlineTubes - 1) / kMaxPathlineTubes;
  for (std::size_t l = 0; l < lines.lines.size(); l += std::max<std::size_t>(every, 1)) {
    const auto& line = lines.lines[l];
    // Runs of segments in one colour step (a segment's step: its ends' mean speed).
    std::size_t start = 0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const auto stepOf = [&](std::size_t segment) {
        return binOf(0.5f * (speedsCmS[line[segment]] + speedsCmS[line[segment + 1]]));
      };
      if (i + 2 < line.size() && stepOf(i + 1) == stepOf(i)) continue;
      std::vector<Eigen::Vector3f> run;
      for (std::size_t k = start; k <= i + 1; ++k) run.push_back(lines.pointsLps[line[k]]);
      append(bins[static_cast<std::size_t>(stepOf(i))], render::tubeAlong(run, radiusMm));
      start = i + 1;
    }
  }
  for (int b = 0; b < kPathlineColourBins; ++b) {
    if (bins[static_cast<std::size_t>(b)].triangles.empty()) continue;
    const float low = high * static_cast<float>(b) / kPathlineColourBins;
    const float top = high * static_cast<float>(b + 1) / kPathlineColourBins;
    scene.meshes.push_back(
        {"pathlines " + std::to_string(std::lround(low)) + "-" + std::to_string(std::lround(top)) +
             " cm/s",
         std::move(bins[static_cast<std::size_t>(b)]),
         render::scalarColour((static_cast<float>(b) + 0.5f) / kPathlineColourBins),
         render::MeshRole::Other});
  }
  return {0.0f, high, "cm/s"};
}

}  // namespace flowlens::review
