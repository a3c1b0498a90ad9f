// Included by text: the opacity a fragment composites with (thesis Algorithm 3),
// a_i = (1 - gamma)(alpha + (1 - alpha) beta) after the profile (Eq. 22 or 23) is applied to
// beta and gamma. The remaining transmittance is multiplied by (1 - a_i), not by (1 - alpha_i)
// as printed, so that a halo (gamma = 1) lets the layers behind show.
uniform int profile;  // 0 none, 1 Eq. 22, 2 Eq. 23
uniform float profileP;

float shapeProfile(float u) {
  if (profile == 1) return (exp(-profileP * (1.0 - u) * (1.0 - u)) - exp(-profileP)) / (1.0 - exp(-profileP));
  if (profile == 2) return pow(u, profileP);
  return u;
}

// From a fragment's alpha, beta and gamma.
float compositeAlpha(vec3 fields) {
  float beta = shapeProfile(fields.y), gamma = shapeProfile(fields.z);
  return (1.0 - gamma) * (fields.x + (1.0 - fields.x) * beta);
}
