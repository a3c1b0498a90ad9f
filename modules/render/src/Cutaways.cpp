#include "Cutaways.h"

#include <cmath>
#include <string>

#include "flowlens/render/GlContext.h"

namespace flowlens::render::detail {
namespace {

void check(const Cutaway& c, std::size_t index) {
  const std::string which =
      "cutaway " + std::to_string(index + 1) + " (" + cutShapeName(c.shape) + ")";
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) {
      const float expected = a == b ? 1.0f : 0.0f;
      if (!(std::abs(glm::dot(c.axesLps[a], c.axesLps[b]) - expected) < 1e-3f))
        throw RenderError(which + ": its axes must be unit and orthogonal");
    }
  const bool sized = c.shape != CutShape::HalfSpace;
  const int sizes = c.shape == CutShape::Sphere ? 1 : 3;
  for (int a = 0; sized && a < sizes; ++a) {
    if (c.shape == CutShape::Cylinder && a == 1) continue;  // radius x, half length z
    if (!(c.halfSizeMm[a] > 0.0f) || !std::isfinite(c.halfSizeMm[a]))
      throw RenderError(which + ": its sizes must be positive mm");
  }
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(c.centreLps[a])) throw RenderError(which + ": its centre is not a number");
}

}  // namespace

void setCutawayShapes(const ShaderProgram& program, const std::vector<Cutaway>& cutaways) {
  if (cutaways.size() > static_cast<std::size_t>(kMaxCutaways))
    throw RenderError("the scene has " + std::to_string(cutaways.size()) + " cutaways; at most " +
                      std::to_string(kMaxCutaways) + " can be drawn");
  std::vector<glm::vec4> packed;
  for (std::size_t i = 0; i < cutaways.size(); ++i) {
    const Cutaway& c = cutaways[i];
    check(c, i);
    packed.emplace_back(c.centreLps, static_cast<float>(c.shape));
    for (int a = 0; a < 3; ++a) packed.emplace_back(c.axesLps[a], c.halfSizeMm[a]);
  }
  program.set("cutawayCount", static_cast<int>(cutaways.size()));
  program.set("cutaways", packed);
}

void setCutaways(const ShaderProgram& program, const Scene& scene) {
  setCutawayShapes(program, scene.cutaways);
  if (!(scene.cutLineWidthMm >= 0.0f) || !std::isfinite(scene.cutLineWidthMm))
    throw RenderError("the cut lines' width must be 0 or more mm");
  program.set("cutLineWidthMm", scene.cutLineWidthMm);
}

void setMeshCuttable(const ShaderProgram& program, const SceneMesh& mesh) {
  program.set("meshCuttable", mesh.cuttable ? 1 : 0);
}

}  // namespace flowlens::render::detail
