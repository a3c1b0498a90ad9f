#version 450 core
// Opaque shading, two-sided, with a headlight: Phong (style 0) or Gooch cool-warm (style 1).
in vec3 viewPosition;
in vec3 viewNormal;
uniform vec3 baseColour;
uniform int style;
uniform float opacity;  // 1 for opaque rendering; below 1 for plain (unsorted) alpha blending
out vec4 colour;
#include "cutaways.glsl"

void main() {
  if (cutAway()) discard;
  vec3 n = normalize(viewNormal);
  vec3 v = normalize(-viewPosition);
  if (dot(n, v) < 0.0) n = -n;
  vec3 base = onCutLine() ? CUT_LINE_COLOUR : baseColour;
  vec3 h = v;  // headlight: light direction = view direction
  float specular = pow(max(dot(n, h), 0.0), 40.0);
  if (style == 0) {
    float diffuse = max(dot(n, v), 0.0);
    colour = vec4(base * (0.15 + 0.85 * diffuse) + vec3(0.25 * specular), opacity);
  } else {
    // Gooch et al. 1998: blend from a cool to a warm tone by the facing towards a light above
    // and to the left of the viewer; silhouettes stay readable without dark shadows.
    vec3 cool = vec3(0.0, 0.0, 0.45) + 0.25 * base;
    vec3 warm = vec3(0.45, 0.45, 0.0) + 0.6 * base;
    vec3 light = normalize(vec3(-0.4, 0.6, 0.7));
    float t = 0.5 * (1.0 + dot(n, light));
    colour = vec4(mix(cool, warm, t) + vec3(0.2 * specular), opacity);
  }
}
