#version 450 core
// LIC, the initial noise (thesis Algorithm 4 and Eq. 38): simplex noise of the fragment's LPS
// point at the two octaves s_l, 2 s_l around the scale that makes spots spotSize pixels wide,
// blended with the variance kept; a fourth coordinate loops once per cycle (noisePhase), by
// cross-fading two stretches of 4D noise; then lowered where a pixel has many layers. With
// renewal < 1 the noise is mixed into the texture already there (animation).
layout(local_size_x = 8, local_size_y = 8) in;
uniform mat4 inverseView;
uniform float spotSize;         // pixels
uniform float noisePhase;       // [0, 1)
uniform float densityOffset;    // k3
uniform float densityPerLayer;  // k4
uniform float maxLowering;      // kMaxDensityLowering
uniform float renewal;          // 1: start again from noise
#include "buffers_layers.glsl"
#include "buffers_lic.glsl"
#include "lic_common.glsl"
#include "simplex_noise.glsl"

const float CYCLE_LENGTH = 2.0;  // noise units the fourth coordinate travels per cycle
// A bright or dark spot of this noise is about half a unit across (measured: tests/render/
// LicTest.cpp), so a spot of spotSize pixels needs half a unit per spotSize pixels.
const float UNITS_PER_SPOT = 0.5;

// Equal-variance blend of two uncorrelated noises (Algorithm 4, lines 7-8).
float blend(float n1, float n2, float a) {
  return ((1.0 - a) * n1 + a * n2) / sqrt(a * a + (1.0 - a) * (1.0 - a));
}

float cyclicNoise(vec3 x) {
  float now = simplexNoise4(vec4(x, CYCLE_LENGTH * noisePhase));
  float aCycleBack = simplexNoise4(vec4(x, CYCLE_LENGTH * (noisePhase - 1.0)));
  return blend(now, aCycleBack, noisePhase);
}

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
    float level = floor(log2(s));
    float s1 = exp2(level), s2 = 2.0 * s1;
    float rho0 = blend(cyclicNoise(s1 * lps), cyclicNoise(s2 * lps), (s - s1) / (s2 - s1));
    rho0 = clamp(rho0, -1.0, 1.0);
    rho0 = (rho0 - lowered) / (1.0 - lowered);
    float rho = renewal >= 1.0 ? rho0 : mix(licState[a].x, rho0, renewal);
    licState[a] = vec4(rho, 0.0, 0.0, rho0);
  }
}
