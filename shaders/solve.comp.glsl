#version 450 core
// One iteration of the transparency diffusion (thesis 8.2.4), per fragment: alpha by Eq. 20
// with the Laplacian taken as the mean over the linked neighbours minus the value (stable for
// lambda_alpha <= 1), beta and gamma by the max-propagation of Eq. 21. Fixed values stay, and so
// do the free bits in w. It reads through buffer textures and writes fieldsNext.
layout(local_size_x = 64) in;
uniform uint fragmentTotal;
uniform float lambdaAlpha;
uniform float lambdaBeta;
uniform float lambdaGamma;
#include "buffers_layers.glsl"
#include "buffers_transparency.glsl"
#include "textures_transparency.glsl"

void main() {
  uint a = gl_GlobalInvocationID.x;
  if (a >= fragmentTotal) return;
  vec4 f = texelFetch(fieldTexels, int(a));
  uvec4 nb = texelFetch(neighbourTexels, int(a));
  uint free = uint(f.w);
  float sumAlpha = 0.0, maxBeta = 0.0, maxGamma = 0.0;
  int m = 0;
  for (int d = 0; d < 4; ++d) {
    if (nb[d] == END) continue;
    vec4 g = texelFetch(fieldTexels, int(nb[d]));
    sumAlpha += g.x - f.x;
    maxBeta = max(maxBeta, g.y);
    maxGamma = max(maxGamma, g.z);
    m++;
  }
  vec4 out_ = f;
  if (m > 0) {
    if ((free & 1u) != 0u) out_.x = f.x + lambdaAlpha * sumAlpha / float(m);
    if ((free & 2u) != 0u) out_.y = max(f.y, maxBeta - lambdaBeta);
    if ((free & 4u) != 0u) out_.z = max(f.z, maxGamma - lambdaGamma);
  }
  fieldsNext[a] = out_;
}
