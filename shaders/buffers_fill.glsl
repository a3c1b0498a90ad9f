// Storage buffers (included by text): the fill's lists: the counters, each pixel's list head and
// the fragments as filled.
// BINDING_* come from the one table in modules/render/src/BufferBindings.h.
#include "fragment_layout.glsl"
layout(std430, binding = BINDING_COUNTERS) buffer Counters { uint fragmentCount; uint sortedCount; uint deepest; };
layout(std430, binding = BINDING_HEADS) buffer Heads { uint heads[]; };
layout(std430, binding = BINDING_UNSORTED) buffer Unsorted { Fragment fragments[]; };
