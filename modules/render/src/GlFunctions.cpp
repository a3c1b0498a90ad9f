#include "GlFunctions.h"

#include <stdexcept>
#include <string>

namespace flowlens::render::detail {

GlFunctions::GlFunctions(const std::function<void*(const char*)>& getProcAddress) {
#define FLOWLENS_GL_LOAD(type, name)                         \
  name = reinterpret_cast<type>(getProcAddress("gl" #name)); \
  if (!name) throw std::runtime_error("OpenGL function gl" #name " is not available");
  FLOWLENS_GL_FUNCTIONS(FLOWLENS_GL_LOAD)
#undef FLOWLENS_GL_LOAD
}

}  // namespace flowlens::render::detail
