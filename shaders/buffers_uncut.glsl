// Storage buffers (included by text): the cutaway objective's layers as captured once without
// the cutaways being evaluated (sorted fragments, each pixel's range, each fragment's interest),
// and which meshes a cutaway may cut (1) or not (0).
// BINDING_* come from the one table in modules/render/src/BufferBindings.h.
#include "fragment_layout.glsl"
layout(std430, binding = BINDING_UNCUT_FRAGMENTS) buffer UncutFragments { Fragment uncut[]; };
layout(std430, binding = BINDING_UNCUT_FIRST) buffer UncutFirst { uint uncutFirst[]; };
layout(std430, binding = BINDING_UNCUT_COUNT) buffer UncutCount { uint uncutCount[]; };
layout(std430, binding = BINDING_UNCUT_INTEREST) buffer UncutInterest { float uncutInterest[]; };
layout(std430, binding = BINDING_MESH_CUTTABLE) buffer MeshCuttable { uint meshCuttable[]; };
