#version 450 core
// LIC, where the initial noise is sampled (thesis Algorithm 4 and Eq. 38), per sorted fragment:
// its LPS point scaled to the lower of the two octaves s_l, 2 s_l around the scale that makes
// spots spotSize pixels wide, the weight of the upper octave, and how far the noise is lowered
// where the pixel has many layers. These depend on the view only, so an animation over the
// cycle samples the noise again (lic_noise.comp.glsl) without them being made again.
layout(local_size_x = 8, local_size_y = 8) in;
uniform mat4 inverseView;
uniform float spotSize;         // pixels
uniform float densityOffset;    // k3
uniform float densityPerLayer;  // k4
uniform float maxLowering;      // kMaxDensityLowering
#include "buffers_layers.glsl"
#include "buffers_lic_noise.glsl"
#include "lic_common.glsl"

// A bright or dark spot of this noise is about half a unit across (measured: tests/render/
// LicTest.cpp), so a spot of spotSize pixels needs half a unit per spotSize pixels.
const float UNITS_PER_SPOT = 0.5;

void main() {
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  if (xy.x >= imageWidth || xy.y >= imageHeight) return;
  uint p = uint(xy.y * imageWidth + xy.x);
  uint first = pixelFirst[p], count = pixelCount[p];
  float lowered = min(densityOffset + densityPerLayer * float(count), maxLowering);
  for (uint a = first; a < first + count; ++a) {
    Fragment f = sorted[a];
    vec3 lps = (inverseView * vec4(viewPointOf(xy, f), 1.0)).xyz;
    mat2x3 d = viewPointDerivatives(xy, f);
    float pixelArea = max(length(cross(d[0], d[1])), 1e-12);  // mm^2 of surface per pixel
    float s = UNITS_PER_SPOT / (spotSize * sqrt(pixelArea));
    float s1 = exp2(floor(log2(s)));
    licNoisePoint[a] = vec4(s1 * lps, (s - s1) / s1);  // the weight of 2 s1: (s - s1) / (2 s1 - s1)
    licNoiseLowering[a] = lowered;
  }
}
