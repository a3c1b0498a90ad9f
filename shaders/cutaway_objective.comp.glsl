#version 450 core
// The cutaway objective's image term (thesis Eq. 1 and 3.4.1), per pixel: the degree of
// interest of the fragments (licScalar: the meshes' per-vertex interest interpolated by the flow
// pass), composited front to back with the opacity of composite_alpha.glsl, or with the nearest
// fragment alone when opaque, split into what is wanted in view (A_pos, interest > 0) and what
// is in the way (A_neg, interest < 0); per work group of 8 x 8 pixels, the sum of
// positiveWeight * A_pos - A_neg into partials.
layout(local_size_x = 8, local_size_y = 8) in;
uniform int imageWidth;
uniform int imageHeight;
uniform int opaque;            // 1: the nearest fragment only, fully opaque
uniform float positiveWeight;  // the thesis' alpha of Eq. 1
#include "buffers_layers.glsl"
#include "buffers_transparency.glsl"
#include "buffers_lic.glsl"
#include "composite_alpha.glsl"
shared float sums[64];

void main() {
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  uint l = gl_LocalInvocationIndex;
  float value = 0.0;
  if (xy.x < imageWidth && xy.y < imageHeight) {
    uint p = uint(xy.y * imageWidth + xy.x);
    uint first = pixelFirst[p], count = pixelCount[p];
    float transmittance = 1.0, wanted = 0.0, inTheWay = 0.0;
    for (uint a = first; a < first + count; ++a) {
      float ahat = opaque != 0 ? 1.0 : compositeAlpha(fields[a].xyz);
      float interest = licScalar[a];
      wanted += transmittance * ahat * max(interest, 0.0);
      inTheWay += transmittance * ahat * max(-interest, 0.0);
      transmittance *= 1.0 - ahat;
    }
    value = positiveWeight * wanted - inTheWay;
  }
  sums[l] = value;
  barrier();
  for (uint half_ = 32u; half_ > 0u; half_ >>= 1) {
    if (l < half_) sums[l] += sums[l + half_];
    barrier();
  }
  if (l == 0u) partials[gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x] = vec4(sums[0]);
}
