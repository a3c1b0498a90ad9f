#version 450 core
// Compositing (thesis Algorithm 3), front to back. a_i = (1 - gamma)(alpha + (1 - alpha) beta),
// after the profile (Eq. 22 or 23) is applied to beta and gamma; the remaining transmittance is
// multiplied by (1 - a_i), not by (1 - alpha_i) as printed, so that a halo (gamma = 1) lets the
// layers behind show. Fragment colour: the mesh colour lit by a headlight.
layout(local_size_x = 8, local_size_y = 8) in;
uniform int imageWidth;
uniform int imageHeight;
uniform int profile;  // 0 none, 1 Eq. 22, 2 Eq. 23
uniform float profileP;
uniform vec3 background;
#include "buffers_layers.glsl"
#include "buffers_transparency.glsl"
#include "buffers_image.glsl"

float shapeProfile(float u) {
  if (profile == 1) return (exp(-profileP * (1.0 - u) * (1.0 - u)) - exp(-profileP)) / (1.0 - exp(-profileP));
  if (profile == 2) return pow(u, profileP);
  return u;
}

void main() {
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  if (xy.x >= imageWidth || xy.y >= imageHeight) return;
  uint p = uint(xy.y * imageWidth + xy.x);
  uint first = pixelFirst[p], count = pixelCount[p];
  float transmittance = 1.0;
  vec3 c = vec3(0.0);
  for (uint a = first; a < first + count; ++a) {
    vec3 f = fields[a].xyz;
    float beta = shapeProfile(f.y), gamma = shapeProfile(f.z);
    float ahat = (1.0 - gamma) * (f.x + (1.0 - f.x) * beta);
    vec3 ci = meshColours[sorted[a].mesh].rgb * (0.3 + 0.7 * sorted[a].facing);
    c += transmittance * ahat * ci;
    transmittance *= 1.0 - ahat;
  }
  colours[p] = vec4(c + transmittance * background, 1.0);
}
