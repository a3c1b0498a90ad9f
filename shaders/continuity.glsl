// The continuity measure of thesis Eq. 12-15 between fragments of adjacent pixels (included by
// text after buffers_layers.glsl). offset = pixel of j minus pixel of i (column, row).
// Differences from the printed equations: eps_z takes the absolute value (it is a distance), and
// the measure is symmetrised, (eps(i, j) + eps(j, i)) / 2, so that "mutual best" links are
// symmetric by construction. w_uv = 0: the surfaces carry no texture coordinates.
uniform float sceneRadius;  // r: radius of the bounding sphere, mm
uniform float weightDepth;  // w_z
uniform float weightNormal; // w_n

float continuityOneWay(Fragment i, Fragment j, vec2 offset) {
  float predicted = i.normalDepth.w + dot(offset, i.depthGradient);
  float epsZ = abs(predicted - j.normalDepth.w) / sceneRadius;
  float epsN = 1.0 - dot(i.normalDepth.xyz, j.normalDepth.xyz);
  return weightDepth * epsZ + weightNormal * epsN;
}

const float INFINITE = 3.0e38;

float continuity(Fragment i, Fragment j, vec2 offset) {
  if (i.component != j.component) return INFINITE;
  return 0.5 * (continuityOneWay(i, j, offset) + continuityOneWay(j, i, -offset));
}
