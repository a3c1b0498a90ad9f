// Shared by the illustration-buffer passes (included by text): one stored surface fragment,
// 48 bytes in std430.
struct Fragment {
  vec4 normalDepth;    // xyz: unit view-space normal as interpolated; w: view-space depth, mm
  vec2 depthGradient;  // d depth / d column and d depth / d row (rows run down), mm per pixel
  float facing;        // |n . v|, v the unit direction to the eye
  uint mesh;           // index into the scene's meshes
  uint component;      // connected component over all meshes (links never cross them)
  uint primitive;      // the triangle, for a deterministic order of equal depths
  uint next;           // fill: the next fragment of the pixel's list; END for the last
  uint cutLine;        // 1: on a cut line (cutaways.glsl), drawn in CUT_LINE_COLOUR
};
const uint END = 0xFFFFFFFFu;
// The same fragment from the three RGBA32UI texels of a buffer texture over these 48 bytes.
Fragment fragmentFromTexels(uvec4 t0, uvec4 t1, uvec4 t2) {
  return Fragment(uintBitsToFloat(t0), uintBitsToFloat(t1.xy), uintBitsToFloat(t1.z), t1.w, t2.x,
                  t2.y, t2.z, t2.w);
}
