#include "GlFunctions.h"

#include <string>

#include "flowlens/render/GlContext.h"

namespace flowlens::render::detail {

GlFunctions::GlFunctions(const std::function<void*(const char*)>& getProcAddress) {
#define FLOWLENS_GL_LOAD(type, name)                         \
  name = reinterpret_cast<type>(getProcAddress("gl" #name)); \
  if (!name) throw RenderError("OpenGL function gl" #name " is not available");
  FLOWLENS_GL_FUNCTIONS(FLOWLENS_GL_LOAD)
#undef FLOWLENS_GL_LOAD
}

}  // namespace flowlens::render::detail
