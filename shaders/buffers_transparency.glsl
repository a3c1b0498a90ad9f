// Storage buffers (included by text): the transparency fields of chapter 8, and in w which of them
// are free (initialise.comp.glsl's bits, as a float that holds a whole number exactly).
// BINDING_* come from the one table in modules/render/src/BufferBindings.h.
layout(std430, binding = BINDING_FIELDS) buffer Fields { vec4 fields[]; };  // alpha, beta, gamma, free
layout(std430, binding = BINDING_FIELDS_NEXT) buffer FieldsNext { vec4 fieldsNext[]; };
