#include "flowlens/render/Transparency.h"

#include <utility>

#include "flowlens/core/NameTable.h"
#include "flowlens/render/GlContext.h"

namespace flowlens::render {

namespace {

constexpr std::pair<TransparencyStyle, const char*> kStyleNames[] = {
    {TransparencyStyle::ConstantAlpha, "constant"},
    {TransparencyStyle::AngleBased, "angle"},
    {TransparencyStyle::NormalVariation, "normal-variation"},
    {TransparencyStyle::Smart, "smart"}};

}  // namespace

std::string transparencyStyleName(TransparencyStyle style) { return nameIn(kStyleNames, style); }

TransparencyStyle parseTransparencyStyle(const std::string& name) {
  if (const auto style = parseIn(kStyleNames, name)) return *style;
  throw RenderError("unknown transparency style '" + name + "' (known: " + namesIn(kStyleNames) +
                    ")");
}

}  // namespace flowlens::render
