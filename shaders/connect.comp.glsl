#version 450 core
// Neighbour search (thesis Algorithm 2): for every fragment and each of the four adjacent pixels,
// the best candidate there, kept only if the fragment is also that candidate's best (ties
// broken by buffer index, so the result is symmetric and deterministic). The fragments are read
// through a buffer texture.
layout(local_size_x = 8, local_size_y = 8) in;
uniform int imageWidth;
uniform int imageHeight;
#include "buffers_layers.glsl"
#include "textures_layers.glsl"
#include "continuity.glsl"

bool better(float e, uint index, float bestE, uint bestIndex) {
  return e < bestE || (e == bestE && index < bestIndex);
}

void main() {
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  if (xy.x >= imageWidth || xy.y >= imageHeight) return;
  uint p = uint(xy.y * imageWidth + xy.x);
  uint firstA = pixelFirst[p], countA = pixelCount[p];
  for (uint a = firstA; a < firstA + countA; ++a) {
    Fragment fa = sortedFragment(a);
    uint found[4] = uint[4](END, END, END, END);
    for (int d = 0; d < 4; ++d) {
      ivec2 q = xy + DIRECTIONS[d];
      if (q.x < 0 || q.y < 0 || q.x >= imageWidth || q.y >= imageHeight) continue;
      uint pq = uint(q.y * imageWidth + q.x);
      uint firstB = pixelFirst[pq], countB = pixelCount[pq];
      vec2 offset = vec2(DIRECTIONS[d]);
      uint best = END;
      float bestE = INFINITE;
      for (uint b = firstB; b < firstB + countB; ++b) {
        float e = continuity(fa, sortedFragment(b), offset);
        if (e < INFINITE && better(e, b, bestE, best)) {
          bestE = e;
          best = b;
        }
      }
      if (best == END) continue;
      bool mutual = true;
      Fragment fb = sortedFragment(best);
      for (uint a2 = firstA; a2 < firstA + countA && mutual; ++a2) {
        if (a2 == a) continue;
        float e2 = continuity(sortedFragment(a2), fb, offset);
        if (better(e2, a2, bestE, a)) mutual = false;
      }
      if (mutual) found[d] = best;
    }
    neighbours[a] = uvec4(found[0], found[1], found[2], found[3]);
  }
}
