#version 450 core
// Illustration buffer, fill (thesis Algorithm 1): every fragment of every surface is appended to
// its pixel's linked list. The counter keeps counting past the capacity, so the caller sees how
// much room a repeat of the frame needs.
#include "fragment_layout.glsl"
in vec3 viewPosition;
in vec3 viewNormal;
uniform uint meshId;
uniform int imageWidth;
uniform int imageHeight;
uniform uint capacity;
layout(std430, binding = 0) buffer Counters { uint fragmentCount; uint sortedCount; uint deepest; };
layout(std430, binding = 1) buffer Heads { uint heads[]; };
layout(std430, binding = 2) buffer Fragments { Fragment fragments[]; };

void main() {
  uint index = atomicAdd(fragmentCount, 1u);
  if (index >= capacity) return;
  int x = int(gl_FragCoord.x);
  int y = imageHeight - 1 - int(gl_FragCoord.y);  // row 0 at the top, as in the images
  uint pixel = uint(y * imageWidth + x);
  fragments[index].normalDepth = vec4(normalize(viewNormal), -viewPosition.z);
  fragments[index].mesh = meshId;
  fragments[index].primitive = uint(gl_PrimitiveID);
  fragments[index].unused = 0u;
  fragments[index].next = atomicExchange(heads[pixel], index);
}
