// Shared by the illustration-buffer passes (included by text): one stored surface fragment,
// 32 bytes in std430. normalDepth.xyz is the unit view-space normal, .w the view-space depth in
// mm (positive in front of the eye).
struct Fragment {
  vec4 normalDepth;
  uint mesh;
  uint next;       // fill: the next fragment of the pixel's list; END when it is the last
  uint primitive;  // the triangle, for deterministic ordering of equal depths
  uint unused;
};
const uint END = 0xFFFFFFFFu;
