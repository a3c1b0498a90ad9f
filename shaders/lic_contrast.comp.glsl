#version 450 core
// LIC, the contrast: per work group of 64 x 16 fragments, the sums of rho^2 and of
// the initial noise's square (the caller adds the groups up), so that compositing can give the
// diffused texture the initial noise's contrast back. Each invocation first adds up 16
// fragments on its own: on llvmpipe a barrier costs more than the additions it saves.
layout(local_size_x = 64) in;
uniform uint fragmentTotal;
#include "buffers_lic.glsl"
const uint PER_INVOCATION = 16u;
shared vec2 sums[64];

void main() {
  uint l = gl_LocalInvocationID.x;
  uint base = gl_WorkGroupID.x * 64u * PER_INVOCATION + l;
  vec2 own = vec2(0.0);
  for (uint k = 0u; k < PER_INVOCATION; ++k) {
    uint a = base + 64u * k;  // neighbouring invocations read neighbouring fragments
    if (a < fragmentTotal) {
      vec2 s = vec2(licRho[a], licInitialNoise[a]);
      own += s * s;
    }
  }
  sums[l] = own;
  barrier();
  for (uint half_ = 32u; half_ > 0u; half_ >>= 1) {
    if (l < half_) sums[l] += sums[l + half_];
    barrier();
  }
  if (l == 0u) partials[gl_WorkGroupID.x] = vec4(sums[0], 0.0, 0.0);
}
