// Storage buffers (included by text): the transparency fields of chapter 8 and which of them are
// free.
// BINDING_* come from the one table in modules/render/src/BufferBindings.h.
layout(std430, binding = BINDING_FIELDS) buffer Fields { vec4 fields[]; };  // alpha, beta, gamma
layout(std430, binding = BINDING_FIELDS_NEXT) buffer FieldsNext { vec4 fieldsNext[]; };
layout(std430, binding = BINDING_FLAGS) buffer Flags { uint flags[]; };
