#pragma once
// The render benchmarks' scene: the render tests' two open concentric cylinders (96 segments,
// 8 rings) around a sphere of radius 12 mm at S 10 mm, three layers deep where they overlap.

#include "flowlens/render/Scene.h"
#include "flowlens/render/Shapes.h"

namespace flowlens::bench {

inline render::Scene cylindersAroundSphere() {
  render::Scene s = render::concentricCylinders(96, 8);
  s.meshes.push_back({"sphere", render::sphere({0, 0, 10}, 12.0f), {0.2f, 0.6f, 0.3f}});
  return s;
}

}  // namespace flowlens::bench
