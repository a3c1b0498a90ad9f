#version 450 core
// LIC, the update pass (Eq. 30-32): rho += dt (D_x g + D_y h). A missing neighbour's flux is
// minus the fragment's own, so the flux through every boundary, silhouette included, averages
// to zero and each linked patch keeps its mass of rho (docs/lic.md).
layout(local_size_x = 64) in;
uniform uint fragmentTotal;
uniform float timeStep;
#include "buffers_layers.glsl"
#include "buffers_lic.glsl"

void main() {
  uint a = gl_GlobalInvocationID.x;
  if (a >= fragmentTotal) return;
  uvec4 nb = neighbours[a];
  vec2 own = unpackHalf2x16(licFlux[a]);
  vec2 f[4];
  for (int k = 0; k < 4; ++k) f[k] = nb[k] != END ? unpackHalf2x16(licFlux[nb[k]]) : -own;
  float divergence = 0.5 * (f[1].x - f[0].x) + 0.5 * (f[3].y - f[2].y);
  licRho[a] += timeStep * divergence;
}
