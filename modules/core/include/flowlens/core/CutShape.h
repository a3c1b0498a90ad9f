#pragma once
// The shapes of a cutaway, the region a picture leaves out (thesis chapter 3): the renderer draws
// them (render/Scene.h) and the optimiser places them (cutaway/).

#include <string>

namespace flowlens {

enum class CutShape { Sphere, Cuboid, Cylinder, HalfSpace };

// "sphere", "cuboid", "cylinder", "half-space"; and back (InputError naming the known ones).
std::string cutShapeName(CutShape shape);
CutShape parseCutShape(const std::string& name);

}  // namespace flowlens
