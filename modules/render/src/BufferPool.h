#pragma once
// Internal: storage buffers kept between frames by role ("heads", "sorted", ...), so a frame of
// the same size or smaller allocates nothing (allocation, not drawing, dominated the clear pass).

#include <algorithm>
#include <map>
#include <string>

#include "GlFunctions.h"

namespace flowlens::render::detail {

class BufferPool {
 public:
  // `maxBytes`: no buffer grows past it by the extra margin (the storage-block limit).
  BufferPool(const GlFunctions& gl, std::size_t maxBytes) : gl_(gl), maxBytes_(maxBytes) {}
  ~BufferPool() {
    for (auto& [role, b] : buffers_) gl_.DeleteBuffers(1, &b.name);
  }
  BufferPool(const BufferPool&) = delete;
  BufferPool& operator=(const BufferPool&) = delete;

  // The size of the role's buffer now (0 when none yet).
  std::size_t size(const std::string& role) const {
    const auto it = buffers_.find(role);
    return it == buffers_.end() ? 0 : it->second.bytes;
  }

  // A buffer of at least `bytes` for `role`; its contents are undefined. Grows by 25 % extra so
  // that slowly growing frames do not reallocate every time.
  GLuint get(const std::string& role, std::size_t bytes) {
    bytes = bytes < 16 ? 16 : bytes;
    auto& b = buffers_[role];
    if (b.name != 0 && b.bytes >= bytes) return b.name;
    if (b.name != 0) gl_.DeleteBuffers(1, &b.name);
    // Multiples of 16 bytes: glClearNamedBufferData refuses (GL_INVALID_VALUE, clearing
    // nothing) a buffer whose size is not a multiple of its elements' size, and a head-pointer
    // buffer of 5 x pixels bytes, uncleared, linked lists into garbage.
    const auto multipleOf16 = [](std::size_t n) { return (n + 15) / 16 * 16; };
    b.bytes = std::max(multipleOf16(bytes),
                       std::min(multipleOf16(bytes + bytes / 4), maxBytes_ / 16 * 16));
    gl_.CreateBuffers(1, &b.name);
    gl_.NamedBufferData(b.name, static_cast<GLsizeiptr>(b.bytes), nullptr, GL_DYNAMIC_COPY);
    return b.name;
  }

 private:
  struct Buffer {
    GLuint name = 0;
    std::size_t bytes = 0;
  };
  const GlFunctions& gl_;
  std::size_t maxBytes_;
  std::map<std::string, Buffer> buffers_;
};

}  // namespace flowlens::render::detail
