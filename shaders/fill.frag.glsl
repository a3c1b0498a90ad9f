#version 450 core
// Illustration buffer, fill (thesis Algorithm 1): every fragment of every surface is appended to
// its pixel's linked list. The counter keeps counting past the capacity, so the caller sees how
// much room a repeat of the frame needs.
in vec3 viewPosition;
in vec3 viewNormal;
flat in uint component;
uniform uint meshId;
uniform int imageWidth;
uniform int imageHeight;
uniform uint capacity;
#include "buffers_fill.glsl"
#include "cutaways.glsl"

void main() {
  // Derivatives first: every invocation of the quad must reach them.
  float depth = -viewPosition.z;
  vec2 gradient = vec2(dFdx(depth), -dFdy(depth));  // rows run down, GL's y up
  if (cutAway()) return;
  uint index = atomicAdd(fragmentCount, 1u);
  if (index >= capacity) return;
  int x = int(gl_FragCoord.x);
  int y = imageHeight - 1 - int(gl_FragCoord.y);  // row 0 at the top, as in the images
  uint pixel = uint(y * imageWidth + x);
  vec3 n = normalize(viewNormal);
  fragments[index].normalDepth = vec4(n, depth);
  fragments[index].depthGradient = gradient;
  fragments[index].facing = abs(dot(n, normalize(-viewPosition)));
  fragments[index].mesh = meshId;
  fragments[index].component = component;
  fragments[index].primitive = uint(gl_PrimitiveID);
  fragments[index].cutLine = onCutLine() ? 1u : 0u;
  fragments[index].next = atomicExchange(heads[pixel], index);
}
