// Cutaway primitives (render/Scene.h) and the inside test (included by text): four vec4 per
// cutaway: the centre (LPS mm) and the shape; then each axis (LPS, unit) with the half size
// along it (mm). MAX_CUTAWAYS is defined from kMaxCutaways.
uniform int cutawayCount;
uniform vec4 cutaways[4 * MAX_CUTAWAYS];

const int CUT_SPHERE = 0, CUT_CUBOID = 1, CUT_CYLINDER = 2, CUT_HALF_SPACE = 3;

// Inside cutaway c grown by `grow` mm on every side.
bool insideCutaway(int c, vec3 lps, float grow) {
  vec3 d = lps - cutaways[4 * c].xyz;
  int shape = int(cutaways[4 * c].w);
  vec3 q = vec3(dot(d, cutaways[4 * c + 1].xyz), dot(d, cutaways[4 * c + 2].xyz),
                dot(d, cutaways[4 * c + 3].xyz));  // in the primitive's axes
  vec3 half_ = vec3(cutaways[4 * c + 1].w, cutaways[4 * c + 2].w, cutaways[4 * c + 3].w) + grow;
  if (shape == CUT_SPHERE) return dot(q, q) < half_.x * half_.x;
  if (shape == CUT_CUBOID) return all(lessThan(abs(q), half_));
  if (shape == CUT_CYLINDER) return dot(q.xy, q.xy) < half_.x * half_.x && abs(q.z) < half_.z;
  return q.z > -grow;
}

bool insideAnyCutaway(vec3 lps) {
  for (int c = 0; c < cutawayCount; ++c)
    if (insideCutaway(c, lps, 0.0)) return true;
  return false;
}
