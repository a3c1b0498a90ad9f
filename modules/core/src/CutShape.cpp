#include "flowlens/core/CutShape.h"

#include <utility>

#include "flowlens/core/Error.h"
#include "flowlens/core/NameTable.h"

namespace flowlens {
namespace {
constexpr std::pair<CutShape, const char*> kCutShapeNames[] = {{CutShape::Sphere, "sphere"},
                                                               {CutShape::Cuboid, "cuboid"},
                                                               {CutShape::Cylinder, "cylinder"},
                                                               {CutShape::HalfSpace, "half-space"}};
}  // namespace

std::string cutShapeName(CutShape shape) { return nameIn(kCutShapeNames, shape); }

CutShape parseCutShape(const std::string& name) {
  if (const auto shape = parseIn(kCutShapeNames, name)) return *shape;
  throw InputError("unknown cutaway shape '" + name + "' (known: " + namesIn(kCutShapeNames) + ")");
}

}  // namespace flowlens
