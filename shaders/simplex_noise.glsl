// Four-dimensional simplex noise (Perlin's simplex lattice; included by text): smooth, about
// one spot per unit, values in about [-1, 1]. Gradients come from an integer hash of the
// lattice point, so no table is needed.

uint latticeHash(ivec4 c) {
  uint h = uint(c.x) * 0x8da6b343u ^ uint(c.y) * 0xd8163841u ^ uint(c.z) * 0xcb1ab31fu ^
           uint(c.w) * 0x165667b1u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

// One of the 32 edge midpoints of the tesseract: three components +-1, one zero.
vec4 latticeGradient(uint h) {
  vec4 g = vec4((h & 1u) != 0u ? -1.0 : 1.0, (h & 2u) != 0u ? -1.0 : 1.0,
                (h & 4u) != 0u ? -1.0 : 1.0, (h & 8u) != 0u ? -1.0 : 1.0);
  g[(h >> 4) & 3u] = 0.0;
  return g;
}

float simplexNoise4(vec4 p) {
  const float F4 = 0.309016994;  // (sqrt(5) - 1) / 4: skews the grid to the simplex lattice
  const float G4 = 0.138196601;  // (5 - sqrt(5)) / 20: skews back
  vec4 cell = floor(p + dot(p, vec4(F4)));
  vec4 x0 = p - cell + dot(cell, vec4(G4));
  // The simplex holding x0: walk the axes in decreasing order of x0's components.
  vec4 rank = vec4(0.0);
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) {
      if (x0[a] > x0[b])
        rank[a] += 1.0;
      else
        rank[b] += 1.0;
    }
  vec4 step1 = step(2.5, rank), step2 = step(1.5, rank), step3 = step(0.5, rank);
  vec4 corners[5] = vec4[5](vec4(0.0), step1, step2, step3, vec4(1.0));
  float sum = 0.0;
  for (int k = 0; k < 5; ++k) {
    vec4 d = x0 - corners[k] + float(k) * G4;
    float t = 0.5 - dot(d, d);  // 0.5: each contribution ends at its simplex's faces
    if (t <= 0.0) continue;
    t *= t;
    sum += t * t * dot(latticeGradient(latticeHash(ivec4(cell + corners[k]))), d);
  }
  return 27.0 * 2.7 * sum;
}
