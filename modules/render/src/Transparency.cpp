#include "flowlens/render/Transparency.h"

#include <utility>

#include "flowlens/render/GlContext.h"

namespace flowlens::render {

namespace {

constexpr std::pair<TransparencyStyle, const char*> kStyleNames[] = {
    {TransparencyStyle::ConstantAlpha, "constant"},
    {TransparencyStyle::AngleBased, "angle"},
    {TransparencyStyle::NormalVariation, "normal-variation"},
    {TransparencyStyle::Smart, "smart"}};

}  // namespace

std::string transparencyStyleName(TransparencyStyle style) {
  for (const auto& [s, name] : kStyleNames)
    if (s == style) return name;
  return "";
}

TransparencyStyle parseTransparencyStyle(const std::string& name) {
  for (const auto& [s, known] : kStyleNames)
    if (name == known) return s;
  throw RenderError("unknown transparency style '" + name +
                    "' (known: constant, angle, normal-variation, smart)");
}

}  // namespace flowlens::render
