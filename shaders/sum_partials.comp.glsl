#version 450 core
// The sum of partials[0 .. partialCount) by one work group, into partials[partialCount].x: the
// reduction's last step, so that one float is read back.
layout(local_size_x = 64) in;
uniform uint partialCount;
#include "buffers_lic.glsl"
shared float sums[64];

void main() {
  uint l = gl_LocalInvocationID.x;
  float own = 0.0;
  for (uint i = l; i < partialCount; i += 64u) own += partials[i].x;
  sums[l] = own;
  barrier();
  for (uint half_ = 32u; half_ > 0u; half_ >>= 1) {
    if (l < half_) sums[l] += sums[l + half_];
    barrier();
  }
  if (l == 0u) partials[partialCount] = vec4(sums[0]);
}
