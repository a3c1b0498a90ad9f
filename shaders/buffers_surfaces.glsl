// Storage buffers (included by text): every mesh of the scene, for the passes that interpolate per-
// vertex data.
// BINDING_* come from the one table in modules/render/src/BufferBindings.h.
layout(std430, binding = BINDING_SURFACE_VERTICES) buffer SurfaceVertices { vec4 surfaceVertices[]; };
layout(std430, binding = BINDING_SURFACE_VECTORS) buffer SurfaceVectors { vec4 surfaceVectors[]; };
layout(std430, binding = BINDING_SURFACE_TRIANGLES) buffer SurfaceTriangles { uint surfaceTriangles[]; };
layout(std430, binding = BINDING_SURFACE_MESHES) buffer SurfaceMeshes { uint meshFirstTriangle[]; };
