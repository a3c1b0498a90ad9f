#pragma once
// Internal: the first `texels` texels of a storage buffer as a buffer texture, for a pass that
// reads the buffer at many scattered places. llvmpipe reads a storage buffer one bounds-checked
// component of one invocation at a time, and a texel fetch takes the whole texel: the
// transparency's diffusion steps, which gather four neighbours' fields per fragment, and the
// linking, which compares fragments of adjacent pixels, are faster that way (docs/cutaways.md,
// Speed). Bound to a unit of BufferBindings.h's
// TextureUnit; the texture is deleted with the object, the buffer stays.

#include <algorithm>
#include <cstddef>
#include <string>

#include "BufferBindings.h"
#include "GlFunctions.h"
#include "flowlens/render/GlContext.h"

namespace flowlens::render::detail {

// The most texels a buffer texture may have here (GL_MAX_TEXTURE_BUFFER_SIZE).
inline std::size_t maxBufferTextureTexels(const GlFunctions& gl) {
  GLint most = 0;
  gl.GetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &most);
  return static_cast<std::size_t>(std::max(most, 0));
}

class BufferTexture {
 public:
  // `format`: GL_RGBA32F or GL_RGBA32UI, whose texel is `texelBytes` long.
  BufferTexture(const GlFunctions& gl, GLuint buffer, GLenum format, std::size_t texelBytes,
                std::size_t texels)
      : gl_(gl) {
    const std::size_t most = maxBufferTextureTexels(gl);
    if (texels > most)
      throw RenderError("a buffer texture of " + std::to_string(texels) +
                        " texels: this OpenGL takes at most " + std::to_string(most) +
                        " (GL_MAX_TEXTURE_BUFFER_SIZE)");
    gl.CreateTextures(GL_TEXTURE_BUFFER, 1, &texture_);
    gl.TextureBufferRange(texture_, format, buffer, 0,
                          static_cast<GLsizeiptr>(std::max<std::size_t>(texels, 1) * texelBytes));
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
