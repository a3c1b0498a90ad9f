// Storage buffers (included by text): the flow texture per sorted fragment, and the partial sums of
// its reductions.
// BINDING_* come from the one table in modules/render/src/BufferBindings.h.
// rho, the flux (g, h) of Eq. 29 in columns and rows, and the initial noise rho^0.
layout(std430, binding = BINDING_LIC_STATE) buffer LicState { vec4 licState[]; };
// The unit flow direction in columns and rows (0 where the field has no tangential part, and
// tangent to the boundary at boundary fragments), the colour scalar, the pixel's layer count.
layout(std430, binding = BINDING_LIC_FLOW) buffer LicFlow { vec4 licFlow[]; };
layout(std430, binding = BINDING_PARTIALS) buffer Partials { vec4 partials[]; };
