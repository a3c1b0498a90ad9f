#version 450 core
// Triangle meshes in patient space (LPS mm) to view space; the view matrix is rigid, so its
// upper 3x3 transforms normals too.
layout(location = 0) in vec3 positionLps;
layout(location = 1) in vec3 normalLps;
layout(location = 2) in uint componentId;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
out vec3 viewPosition;
out vec3 lpsPosition;  // for the cutaways
out vec3 viewNormal;
flat out uint component;

void main() {
  vec4 v = viewMatrix * vec4(positionLps, 1.0);
  viewPosition = v.xyz;
  lpsPosition = positionLps;
  viewNormal = mat3(viewMatrix) * normalLps;
  component = componentId;
  gl_Position = projectionMatrix * v;
}
