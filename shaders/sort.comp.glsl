#version 450 core
// Illustration buffer, sort and compaction: each pixel's list is sorted front to back (depth,
// then mesh and triangle, so equal depths come out the same every run) and copied into one
// contiguous range of the sorted buffer: pixelFirst / pixelCount address it.
layout(local_size_x = 8, local_size_y = 8) in;
const int MAX_LAYERS = 128;
uniform int imageWidth;
uniform int imageHeight;
#include "buffers_fill.glsl"
#include "buffers_layers.glsl"

bool before(uint a, uint b) {
  float da = fragments[a].normalDepth.w, db = fragments[b].normalDepth.w;
  if (da != db) return da < db;
  if (fragments[a].mesh != fragments[b].mesh) return fragments[a].mesh < fragments[b].mesh;
  return fragments[a].primitive < fragments[b].primitive;
}

void main() {
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  if (xy.x >= imageWidth || xy.y >= imageHeight) return;
  uint pixel = uint(xy.y * imageWidth + xy.x);
  uint order[MAX_LAYERS];
  int n = 0;
  uint total = 0u;
  for (uint i = heads[pixel]; i != END; i = fragments[i].next) {
    if (n < MAX_LAYERS) order[n++] = i;
    total++;
  }
  atomicMax(deepest, total);
  for (int a = 1; a < n; ++a) {
    uint key = order[a];
    int b = a - 1;
    while (b >= 0 && before(key, order[b])) {
      order[b + 1] = order[b];
      b--;
    }
    order[b + 1] = key;
  }
  uint first = atomicAdd(sortedCount, uint(n));
  for (int a = 0; a < n; ++a) {
    sorted[first + uint(a)] = fragments[order[a]];
    sorted[first + uint(a)].next = END;
  }
  pixelFirst[pixel] = first;
  pixelCount[pixel] = uint(n);
}
