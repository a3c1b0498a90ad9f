#pragma once
// Internal: the first texels of a storage buffer as a buffer texture of 16-byte texels (RGBA32F
// or RGBA32UI), for a pass that reads the buffer at many scattered places. llvmpipe reads a
// storage buffer one bounds-checked component of one invocation at a time, and a texel fetch
// takes the whole texel: the transparency's diffusion steps, which gather four neighbours'
// fields per fragment, and the linking, which compares fragments of adjacent pixels, are faster
// that way (docs/cutaways.md, Speed). Bound to a unit of BufferBindings.h's TextureUnit; the
// texture is deleted with the object, the buffer stays.

#include <algorithm>
#include <cstddef>

#include "BufferBindings.h"
#include "GlFunctions.h"

namespace flowlens::render::detail {

inline constexpr std::size_t kTexelBytes = 16;

// The most texels a buffer texture may have here (GL_MAX_TEXTURE_BUFFER_SIZE). The illustration
// buffer's fragment limit keeps every texture it makes within it.
inline std::size_t maxBufferTextureTexels(const GlFunctions& gl) {
  GLint most = 0;
  gl.GetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &most);
  return static_cast<std::size_t>(std::max(most, 0));
}

class BufferTexture {
 public:
  // `format`: GL_RGBA32F or GL_RGBA32UI; `texels` at most maxBufferTextureTexels.
  BufferTexture(const GlFunctions& gl, GLuint buffer, GLenum format, std::size_t texels) : gl_(gl) {
    gl.CreateTextures(GL_TEXTURE_BUFFER, 1, &texture_);
    gl.TextureBufferRange(texture_, format, buffer, 0,
                          static_cast<GLsizeiptr>(std::max<std::size_t>(texels, 1) * kTexelBytes));
  }
  ~BufferTexture() { gl_.DeleteTextures(1, &texture_); }
  BufferTexture(const BufferTexture&) = delete;
  BufferTexture& operator=(const BufferTexture&) = delete;

  void bindTo(TextureUnit unit) const { gl_.BindTextureUnit(static_cast<GLuint>(unit), texture_); }

 private:
  const GlFunctions& gl_;
  GLuint texture_ = 0;
};

}  // namespace flowlens::render::detail
