#include "flowlens/render/Transparency.h"

#include "flowlens/render/GlContext.h"

namespace flowlens::render {

TransparencyStyle parseTransparencyStyle(const std::string& name) {
  if (name == "constant") return TransparencyStyle::ConstantAlpha;
  if (name == "angle") return TransparencyStyle::AngleBased;
  if (name == "normal-variation") return TransparencyStyle::NormalVariation;
  if (name == "smart") return TransparencyStyle::Smart;
  throw RenderError("unknown transparency style '" + name +
                    "' (known: constant, angle, normal-variation, smart)");
}

}  // namespace flowlens::render
