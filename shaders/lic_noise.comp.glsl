#version 450 core
// LIC, the initial noise (thesis Algorithm 4 and Eq. 38), per sorted fragment at the points of
// lic_noise_points.comp.glsl: simplex noise at the two octaves blended with the variance kept;
// a fourth coordinate loops once per cycle (noisePhase), by cross-fading two stretches of 4D
// noise; then lowered where a pixel has many layers. With renewal < 1 the noise is mixed into
// the texture already there (animation).
layout(local_size_x = 64) in;
uniform uint fragmentTotal;
uniform float noisePhase;  // [0, 1)
uniform float renewal;     // 1: start again from noise
#include "buffers_lic.glsl"
#include "buffers_lic_noise.glsl"
#include "simplex_noise.glsl"

const float CYCLE_LENGTH = 2.0;  // noise units the fourth coordinate travels per cycle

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
  uint a = gl_GlobalInvocationID.x;
  if (a >= fragmentTotal) return;
  vec4 at = licNoisePoint[a];
  float lowered = licNoiseLowering[a];
  float rho0 = clamp(blend(cyclicNoise(at.xyz), cyclicNoise(2.0 * at.xyz), at.w), -1.0, 1.0);
  rho0 = (rho0 - lowered) / (1.0 - lowered);
  licRho[a] = renewal >= 1.0 ? rho0 : mix(licRho[a], rho0, renewal);
  licInitialNoise[a] = rho0;
}
