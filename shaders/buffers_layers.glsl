// Storage buffers (included by text): the sorted layers and their links, which every pass after the
// sort reads.
// BINDING_* come from the one table in modules/render/src/BufferBindings.h.
#include "fragment_layout.glsl"
layout(std430, binding = BINDING_SORTED) buffer Sorted { Fragment sorted[]; };
layout(std430, binding = BINDING_PIXEL_FIRST) buffer PixelFirst { uint pixelFirst[]; };
layout(std430, binding = BINDING_PIXEL_COUNT) buffer PixelCount { uint pixelCount[]; };
// Left, right, up, down (columns -1, +1, rows -1, +1); END where a fragment has no link.
layout(std430, binding = BINDING_NEIGHBOURS) buffer Neighbours { uvec4 neighbours[]; };
// The pixel step to each of those neighbours, in that order.
const ivec2 DIRECTIONS[4] = ivec2[4](ivec2(-1, 0), ivec2(1, 0), ivec2(0, -1), ivec2(0, 1));
