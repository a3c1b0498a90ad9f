#version 450 core
// LIC, the flow (thesis 9.1.2): per sorted fragment, the mesh's per-vertex vectors and scalars
// interpolated at the fragment's point (barycentric in its triangle, found from the stored
// depth and triangle), the vector projected onto the tangent plane and then to the screen, and
// normalised. At a boundary fragment the direction loses its component along the outer normal
// of Eq. 33, so no texture flows out of the surface.
layout(local_size_x = 8, local_size_y = 8) in;
uniform mat4 inverseView;  // view space to LPS
uniform mat4 viewMatrix;
#include "buffers_layers.glsl"
#include "buffers_lic.glsl"
#include "buffers_surfaces.glsl"
#include "lic_common.glsl"

vec3 barycentric(vec3 p, vec3 a, vec3 b, vec3 c) {
  vec3 e0 = b - a, e1 = c - a, d = p - a;
  float d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1);
  float d20 = dot(d, e0), d21 = dot(d, e1);
  float det = d00 * d11 - d01 * d01;
  if (det <= 0.0) return vec3(1.0 / 3.0);
  float v = (d11 * d20 - d01 * d21) / det, w = (d00 * d21 - d01 * d20) / det;
  return clamp(vec3(1.0 - v - w, v, w), 0.0, 1.0);
}

void main() {
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  if (xy.x >= imageWidth || xy.y >= imageHeight) return;
  uint p = uint(xy.y * imageWidth + xy.x);
  uint first = pixelFirst[p], count = pixelCount[p];
  for (uint a = first; a < first + count; ++a) {
    Fragment f = sorted[a];
    vec3 viewPoint = viewPointOf(xy, f);
    vec3 lps = (inverseView * vec4(viewPoint, 1.0)).xyz;
    uint t = meshFirstTriangle[f.mesh] + f.primitive;
    uvec3 v = uvec3(surfaceTriangles[3u * t], surfaceTriangles[3u * t + 1u],
                    surfaceTriangles[3u * t + 2u]);
    vec3 w = barycentric(lps, surfaceVertices[v.x].xyz, surfaceVertices[v.y].xyz,
                         surfaceVertices[v.z].xyz);
    vec3 vector = w.x * surfaceVectors[v.x].xyz + w.y * surfaceVectors[v.y].xyz +
                  w.z * surfaceVectors[v.z].xyz;
    float scalar = w.x * surfaceVertices[v.x].w + w.y * surfaceVertices[v.y].w +
                   w.z * surfaceVertices[v.z].w;
    vec3 n = f.normalDepth.xyz;
    vec3 tangential = mat3(viewMatrix) * vector;
    tangential -= n * dot(n, tangential);
    vec2 u = vec2(0.0);
    float length3 = length(tangential);
    if (length3 > 1e-6 * max(length(vector), 1e-30)) {
      vec3 ahead = viewPoint + tangential * (1e-3 * f.normalDepth.w / length3);
      vec2 d = pixelOf(ahead) - pixelOf(viewPoint);
      if (dot(d, d) > 1e-20) u = normalize(d);
    }
    uvec4 nb = neighbours[a];
    vec2 outward = vec2(0.0);
    for (int k = 0; k < 4; ++k)
      if (nb[k] != END) outward -= vec2(DIRECTIONS[k]);
    if (dot(outward, outward) > 0.0) u -= outward * dot(u, outward) / dot(outward, outward);
    licDirection[a] = u;
    licScalar[a] = scalar;
  }
}
