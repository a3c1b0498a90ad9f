#pragma once
// Triangle meshes of simple shapes: with known answers, for tests, benchmarks and demos; and
// tubes along polylines, for drawing pathlines as surfaces.

#include <vector>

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

// An open tube of `radiusMm` along the polyline `points` (LPS mm), `sides` around, its rings
// square to the line and turned along it as little as can be (parallel transport), normals
// pointing away from the line. Repeated points are skipped; fewer than two distinct points give
// an empty mesh.
TriangleMesh tubeAlong(const std::vector<Eigen::Vector3f>& points, float radiusMm, int sides = 6);

// A UV sphere with outward normals.
TriangleMesh sphere(const Eigen::Vector3f& centre, float radiusMm, int segments = 64,
                    int rings = 32);

}  // namespace flowlens::render
