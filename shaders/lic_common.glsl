// Shared by the LIC passes (included by text after buffers_layers.glsl): the view-space point of a
// sorted fragment from its pixel and depth, and the pixel a view-space point projects to.
uniform int imageWidth;
uniform int imageHeight;
uniform mat4 projectionMatrix;
uniform mat4 inverseProjection;

// The view-space direction through the centre of pixel (column, row), row 0 at the top, scaled
// to z = -1 so that depth times it is the point at that depth.
vec3 rayAt(vec2 pixel) {
  vec2 ndc = vec2(2.0 * (pixel.x + 0.5) / float(imageWidth) - 1.0,
                  1.0 - 2.0 * (pixel.y + 0.5) / float(imageHeight));
  vec4 onNear = inverseProjection * vec4(ndc, -1.0, 1.0);
  vec3 r = onNear.xyz / onNear.w;
  return r / -r.z;
}

vec3 viewPointOf(ivec2 pixel, Fragment f) { return rayAt(vec2(pixel)) * f.normalDepth.w; }

// d point / d column and d point / d row at the fragment, mm per pixel (the depth gradient is
// stored per fragment; the ray is linear in the pixel).
mat2x3 viewPointDerivatives(ivec2 pixel, Fragment f) {
  vec3 r = rayAt(vec2(pixel));
  vec3 dRayColumn = rayAt(vec2(pixel) + vec2(1.0, 0.0)) - r;
  vec3 dRayRow = rayAt(vec2(pixel) + vec2(0.0, 1.0)) - r;
  float depth = f.normalDepth.w;
  return mat2x3(dRayColumn * depth + r * f.depthGradient.x, dRayRow * depth + r * f.depthGradient.y);
}

vec2 pixelOf(vec3 viewPoint) {
  vec4 clip = projectionMatrix * vec4(viewPoint, 1.0);
  vec2 ndc = clip.xy / clip.w;
  return vec2((ndc.x + 1.0) * 0.5 * float(imageWidth) - 0.5,
              (1.0 - ndc.y) * 0.5 * float(imageHeight) - 0.5);
}
