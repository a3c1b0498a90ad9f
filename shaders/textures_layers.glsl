// The sorted fragments of buffers_layers.glsl as a buffer texture (included by text after it), for
// the passes that read many of them: llvmpipe fetches a texel at once and a storage buffer
// component by component (render/src/BufferTexture.h). TEXTURE_* come from BufferBindings.h.
layout(binding = TEXTURE_SORTED) uniform usamplerBuffer sortedTexels;  // three texels a fragment

Fragment sortedFragment(uint i) {
  int t = int(3u * i);
  return fragmentFromTexels(texelFetch(sortedTexels, t), texelFetch(sortedTexels, t + 1),
                            texelFetch(sortedTexels, t + 2));
}
