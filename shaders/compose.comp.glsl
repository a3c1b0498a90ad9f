#version 450 core
// Compositing (thesis Algorithm 3), front to back, with the opacity of composite_alpha.glsl.
// Fragment colour: the mesh colour lit by a headlight.
layout(local_size_x = 8, local_size_y = 8) in;
uniform int imageWidth;
uniform int imageHeight;
uniform vec3 background;
#include "buffers_layers.glsl"
#include "buffers_transparency.glsl"
#include "buffers_image.glsl"
#include "composite_alpha.glsl"
#include "cut_line.glsl"

void main() {
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  if (xy.x >= imageWidth || xy.y >= imageHeight) return;
  uint p = uint(xy.y * imageWidth + xy.x);
  uint first = pixelFirst[p], count = pixelCount[p];
  float transmittance = 1.0;
  vec3 c = vec3(0.0);
  for (uint a = first; a < first + count; ++a) {
    float ahat = compositeAlpha(fields[a].xyz);
    vec3 base = sorted[a].cutLine != 0u ? CUT_LINE_COLOUR : meshColours[sorted[a].mesh].rgb;
    vec3 ci = base * (0.3 + 0.7 * sorted[a].facing);
    c += transmittance * ahat * ci;
    transmittance *= 1.0 - ahat;
  }
  colours[p] = vec4(c + transmittance * background, 1.0);
}
