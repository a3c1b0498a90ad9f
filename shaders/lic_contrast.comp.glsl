#version 450 core
// LIC, the contrast: per work group of 256 fragments, the sums of rho^2 and of the initial
// noise's square (the caller adds the groups up), so that compositing can give the diffused
// texture the initial noise's contrast back.
layout(local_size_x = 256) in;
uniform uint fragmentTotal;
#include "buffers_lic.glsl"
shared vec2 sums[256];

void main() {
  uint a = gl_GlobalInvocationID.x, l = gl_LocalInvocationID.x;
  vec4 s = a < fragmentTotal ? licState[a] : vec4(0.0);
  sums[l] = vec2(s.x * s.x, s.w * s.w);
  barrier();
  for (uint half_ = 128u; half_ > 0u; half_ >>= 1) {
    if (l < half_) sums[l] += sums[l + half_];
    barrier();
  }
  if (l == 0u) partials[gl_WorkGroupID.x] = vec4(sums[0], 0.0, 0.0);
}
