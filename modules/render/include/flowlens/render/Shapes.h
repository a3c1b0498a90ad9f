#pragma once
// Triangle meshes of simple shapes with known answers, for tests, benchmarks and demos.

#include "flowlens/core/TriangleMesh.h"
#include "flowlens/render/Scene.h"

namespace flowlens::render {

// An open cylinder (no caps) about `axis` through `centre` (LPS mm), `segments` around and
// `rings` along, normals pointing away from the axis.
TriangleMesh openCylinder(const Eigen::Vector3f& centre, const Eigen::Vector3f& axis,
                          float radiusMm, float lengthMm, int segments = 64, int rings = 8);

// The test scene of the illustration-buffer tests and benchmarks: two open cylinders about S
// through the origin, radii 20 and 35 mm, 100 mm long (inner orange, outer light blue).
Scene concentricCylinders(int segments = 96, int rings = 4);

// A UV sphere with outward normals.
TriangleMesh sphere(const Eigen::Vector3f& centre, float radiusMm, int segments = 64,
                    int rings = 32);

}  // namespace flowlens::render
