// Buffer textures (included by text) over the storage buffers the diffusion step gathers from:
// the same data as buffers_transparency.glsl's fields and buffers_layers.glsl's links,
// read with texelFetch because llvmpipe fetches a texel at once and a storage buffer component
// by component (render/src/BufferTexture.h). TEXTURE_* come from BufferBindings.h.
layout(binding = TEXTURE_FIELDS) uniform samplerBuffer fieldTexels;  // alpha, beta, gamma, free
layout(binding = TEXTURE_NEIGHBOURS) uniform usamplerBuffer neighbourTexels;
