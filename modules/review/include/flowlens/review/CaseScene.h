#pragma once
// The 3D scene of a processed case, built in one place for `flowlens-cli render`, the report's
// pictures and the workstation's 3D view: the vessel wall and one frame's vortex surfaces (a
// mesh per track), each mesh with its role; and, for the flow texture, the velocity on them.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flowlens/analysis/SurfaceColour.h"
#include "flowlens/analysis/WallShearStress.h"
#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Polylines.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/render/Annotations.h"
#include "flowlens/render/Scene.h"

namespace flowlens::review {

// The vessel wall (LPS mm; none when nullptr) and `tracks`, one frame's vortex surfaces of the
// criterion named `criterion`, in the track colours; `selectedTrack` (0: none) in the selection
// colour, with the role Selection.
render::Scene caseScene(const TriangleMesh* vessel, std::vector<pipeline::TrackSurface> tracks,
                        const std::string& criterion, int selectedTrack = 0);

// The same from a case folder: one frame's vortex surfaces of `criterion`, the vessel only when
// the case has none of that criterion. Throws InputError naming the frame when the case has no
// such frame.
struct CaseFrameScene {
  render::Scene scene;
  bool hasVortices = false;
  double triggerTimeMs = 0.0;
};
CaseFrameScene caseScene(const pipeline::ProcessedCase& processed, const std::string& criterion,
                         std::size_t frame);

// Pathlines (or any polylines with a speed per point, cm/s) added as tubes of `radiusMm`,
// coloured by speed from 0 to the 99th percentile of `speedsCmS` in kPathlineColourBins steps of
// the flow texture's colour map (render::scalarColour): one mesh per step, each tube cut where
// its speed crosses into another step. Cutaways, smart transparency and the flow texture apply
// to them as to any surface. At most kMaxPathlineTubes lines are drawn, evenly chosen: each adds
// two layers where it crosses a pixel, and the illustration buffer holds 128. Returns the legend
// of their colours. `scaleSpeedsCmS` (if given) sets the scale instead: the whole pathlines'
// speeds, for a part of them (particles with tails) coloured alike in every frame.
inline constexpr int kPathlineColourBins = 8;
inline constexpr float kPathlineTubeRadiusMm = 0.6f;  // thin beside a vessel, a few pixels whole
inline constexpr std::size_t kMaxPathlineTubes = 100;
render::ColourLegend addPathlines(render::Scene& scene, const PolylineSet& lines,
                                  const std::vector<float>& speedsCmS, float radiusMm,
                                  const std::vector<float>* scaleSpeedsCmS = nullptr);

// The indices of the meshes of `role`.
std::vector<std::size_t> meshesOfRole(const render::Scene& scene, render::MeshRole role);

// Each mesh's velocity at `frame` for the flow texture (cm/s along LPS; the vessel's sampled
// `wallInsetMm` inside the lumen, where the wall's own velocity is 0) and, unless `colouring` is
// nullopt, its scalar; `from` is the point distances are measured from. A wall shear colouring
// colours the vessel wall from `wallShear` (computed on that wall: one value per vertex; other
// surfaces and the wall's caps have none and are drawn grey; so is the whole wall without it).
// Returns the scalars' default colour range (analysis::defaultColourRange), nullopt without a
// colouring.
std::optional<std::pair<float, float>> addSurfaceVelocity(
    render::Scene& scene, const FlowSeries& series, std::size_t frame, double wallInsetMm,
    std::optional<analysis::SurfaceColouring> colouring, const Eigen::Vector3f& from,
    const analysis::WallShear* wallShear = nullptr);

}  // namespace flowlens::review
