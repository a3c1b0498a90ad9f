#pragma once
// Internal: wall-clock timing of a GPU pass (a glFinish when the scope ends, so the time is the
// pass's own), and the 8 x 8 work-group count of a per-pixel dispatch.

#include <chrono>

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

}  // namespace flowlens::render::detail
