#version 450 core
// Pointwise and local initialisation of the transparency fields (thesis 8.2.2, 8.2.3): alpha by
// the style (Eq. 16 or 17 for smart transparency), beta = gamma = 0, then the boundary
// conditions from the neighbour links and layer indices. The free bits (w of the fields, as a
// whole number): bit 0, 1, 2 set while alpha, beta, gamma are free (b = 1); a cleared bit fixes
// the value during the solve.
layout(local_size_x = 8, local_size_y = 8) in;
uniform int imageWidth;
uniform int imageHeight;
uniform int style;      // 0 constant alpha, 1 angle based, 2 normal variation, 3 smart
uniform int alphaInit;  // smart: 0 Eq. 16 (constant s), 1 Eq. 17 (layer adaptive)
uniform float s;
uniform float normalVariationGain;
#include "buffers_layers.glsl"
#include "buffers_transparency.glsl"

void main() {
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  if (xy.x >= imageWidth || xy.y >= imageHeight) return;
  uint p = uint(xy.y * imageWidth + xy.x);
  uint first = pixelFirst[p], count = pixelCount[p];
  for (uint a = first; a < first + count; ++a) {
    uvec4 nb = neighbours[a];
    float alpha = s, beta = 0.0, gamma = 0.0;
    uint free = 7u;
    if (style == 1) alpha = s + (1.0 - s) * (1.0 - sorted[a].facing);
    if (style == 2) {
      float variation = 0.0;
      for (int d = 0; d < 4; ++d) {
        if (nb[d] != END)
          variation = max(variation, 1.0 - dot(sorted[a].normalDepth.xyz, sorted[nb[d]].normalDepth.xyz));
      }
      alpha = s + (1.0 - s) * min(1.0, normalVariationGain * variation);
    }
    if (style == 3) {
      if (alphaInit == 1) alpha = 1.0 - pow(1.0 - s, 1.0 / float(count));
      int linked = 0;
      for (int d = 0; d < 4; ++d) linked += nb[d] != END ? 1 : 0;
      uint layer = a - first;
      if (linked < 4) {  // boundary or silhouette fragment
        beta = 1.0;
        free &= ~2u;
      }
      for (int d = 0; d < 4; ++d) {
        if (nb[d] == END) continue;
        ivec2 q = xy + DIRECTIONS[d];
        uint layerB = nb[d] - pixelFirst[uint(q.y * imageWidth + q.x)];
        if (layer < layerB) {  // in front of a neighbour that lies deeper: next to a silhouette
          gamma = 1.0;
          free &= ~4u;
        }
        if (layer > layerB && linked == 4) {  // underneath a silhouette
          beta = 0.0;
          free &= ~2u;
        }
      }
    }
    fields[a] = vec4(alpha, beta, gamma, float(free));
  }
}
