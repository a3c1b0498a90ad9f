#pragma once
// Internal: wall-clock timing of a GPU pass (a glFinish when the scope ends, so the time is the
// pass's own), and the work-group counts of per-pixel (8 x 8) and per-fragment dispatches.

#include <chrono>
#include <cstddef>

#include "GlFunctions.h"

namespace flowlens::render::detail {

class PassTimer {
 public:
  PassTimer(const GlFunctions& gl, double& into) : gl_(gl), into_(into) {}
  ~PassTimer() {
    gl_.Finish();
    into_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

 private:
  const GlFunctions& gl_;
  double& into_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

inline GLuint pixelGroups(int n) { return static_cast<GLuint>((n + 7) / 8); }
// The work groups of `size` invocations that a per-fragment dispatch over n fragments needs.
inline GLuint fragmentGroups(std::size_t n, std::size_t size) {
  return static_cast<GLuint>((n + size - 1) / size);
}

}  // namespace flowlens::render::detail
