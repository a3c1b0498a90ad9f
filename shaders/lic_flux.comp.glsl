#version 450 core
// LIC, the flux pass (Eq. 29 with alpha = 1): (g, h) = u (u . grad rho), the gradient by
// central differences over the linked neighbours (Eq. 31-32). A missing neighbour mirrors the
// fragment itself, so no gradient points across a boundary.
layout(local_size_x = 64) in;
uniform uint fragmentTotal;
#include "buffers_layers.glsl"
#include "buffers_lic.glsl"

void main() {
  uint a = gl_GlobalInvocationID.x;
  if (a >= fragmentTotal) return;
  uvec4 nb = neighbours[a];
  float self = licRho[a];
  float r[4];
  for (int k = 0; k < 4; ++k) r[k] = nb[k] != END ? licRho[nb[k]] : self;
  vec2 gradient = 0.5 * vec2(r[1] - r[0], r[3] - r[2]);
  vec2 u = licDirection[a];
  licFlux[a] = packHalf2x16(u * dot(u, gradient));
}
