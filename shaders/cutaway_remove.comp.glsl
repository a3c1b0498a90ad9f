#version 450 core
// The cutaway objective's layers for one set of cutaways (render/src/CutawayObjective.h): each
// pixel's captured layers less the fragments of cuttable meshes inside a cutaway, in the same
// order and from the same first slot, with their interest in licScalar. The point of a fragment
// is its pixel's ray at its depth, the point the fill interpolated. The slots freed at the end
// of a pixel's range get no links, so the per-fragment solve changes nothing through them.
layout(local_size_x = 8, local_size_y = 8) in;
uniform mat4 inverseView;  // view space to LPS
#include "buffers_layers.glsl"
#include "buffers_lic.glsl"
#include "buffers_uncut.glsl"
#include "lic_common.glsl"
#include "cutaway_shapes.glsl"

void main() {
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  if (xy.x >= imageWidth || xy.y >= imageHeight) return;
  uint p = uint(xy.y * imageWidth + xy.x);
  uint first = uncutFirst[p], count = uncutCount[p], kept = 0u;
  for (uint a = first; a < first + count; ++a) {
    Fragment f = uncut[a];
    vec3 lps = (inverseView * vec4(viewPointOf(xy, f), 1.0)).xyz;
    if (meshCuttable[f.mesh] != 0u && insideAnyCutaway(lps)) continue;
    sorted[first + kept] = f;
    licScalar[first + kept] = uncutInterest[a];
    kept++;
  }
  for (uint a = first + kept; a < first + count; ++a) neighbours[a] = uvec4(END);
  pixelFirst[p] = first;
  pixelCount[p] = kept;
}
