#pragma once
// The benchmarks' stopwatch: wall-clock seconds of one call.

#include <chrono>

namespace flowlens::bench {

template <typename F>
double seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace flowlens::bench
