// Storage buffers (included by text): what compositing reads and writes: the meshes' colours and
// the pixels' colours.
// BINDING_* come from the one table in modules/render/src/BufferBindings.h.
layout(std430, binding = BINDING_MESH_COLOURS) buffer MeshColours { vec4 meshColours[]; };
layout(std430, binding = BINDING_COLOURS) buffer Colours { vec4 colours[]; };
