// Storage buffers (included by text): the flow texture per sorted fragment, and the partial sums of
// its reductions.
// BINDING_* come from the one table in modules/render/src/BufferBindings.h.
// One tight array per quantity rather than one vec4 per fragment: the diffusion passes gather
// a single quantity from four neighbours, and four times as many fragments' values then share
// a cache line (docs/lic.md, "Speed").
layout(std430, binding = BINDING_LIC_RHO) buffer LicRho { float licRho[]; };
// The flux (g, h) of Eq. 29 in columns and rows, as two halves (packHalf2x16): the update pass
// gathers four of them per fragment, and half the bytes made it a fifth faster. Each flux is
// stored once and read by both sides of a link, so the mass of rho stays conserved exactly.
layout(std430, binding = BINDING_LIC_FLUX) buffer LicFlux { uint licFlux[]; };
layout(std430, binding = BINDING_LIC_INITIAL_NOISE) buffer LicInitialNoise { float licInitialNoise[]; };
// The unit flow direction in columns and rows (0 where the field has no tangential part, and
// tangent to the boundary at boundary fragments).
layout(std430, binding = BINDING_LIC_DIRECTION) buffer LicDirection { vec2 licDirection[]; };
// The colour scalar.
layout(std430, binding = BINDING_LIC_SCALAR) buffer LicScalar { float licScalar[]; };
layout(std430, binding = BINDING_PARTIALS) buffer Partials { vec4 partials[]; };
