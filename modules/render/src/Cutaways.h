#pragma once
// Internal: the scene's cutaways as shaders/cutaways.glsl reads them.

#include "ShaderProgram.h"
#include "flowlens/render/Scene.h"

namespace flowlens::render::detail {

// Sets cutawayCount and cutaways (shaders/cutaway_shapes.glsl) on `program` (in use). Throws
// RenderError as setCutaways does.
void setCutawayShapes(const ShaderProgram& program, const std::vector<Cutaway>& cutaways);
// Sets the shapes and the cut lines' width (shaders/cutaways.glsl) on `program` (in use). Throws
// RenderError naming the cutaway when there are more than kMaxCutaways, or one's axes are not unit
// and orthogonal, or a size is not positive.
void setCutaways(const ShaderProgram& program, const Scene& scene);
// Per mesh, before it is drawn.
void setMeshCuttable(const ShaderProgram& program, const SceneMesh& mesh);

}  // namespace flowlens::render::detail
