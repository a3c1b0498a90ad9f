#pragma once
// A small parallel loop over an index range, on std::thread.

#include <algorithm>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace flowlens {

// Number of worker threads used by parallelFor: the hardware concurrency, at least 1.
inline unsigned defaultThreadCount() { return std::max(1u, std::thread::hardware_concurrency()); }

// Calls body(index) for every index in [begin, end), split into contiguous chunks over
// `threads` threads (0: defaultThreadCount()). The first exception thrown by a body is rethrown
// on the calling thread after all workers stopped.
template <typename Body>
void parallelFor(std::size_t begin, std::size_t end, Body&& body, unsigned threads = 0) {
  if (end <= begin) {
    return;
  }
  const std::size_t count = end - begin;
  const std::size_t workers =
      std::min<std::size_t>(threads == 0 ? defaultThreadCount() : threads, count);
  if (workers <= 1) {
    for (std::size_t i = begin; i < end; ++i) {
      body(i);
    }
    return;
  }
  std::exception_ptr firstError;
  std::mutex errorMutex;
  std::vector<std::thread> pool;
  pool.reserve(workers);
  for (std::size_t w = 0; w < workers; ++w) {
    const std::size_t chunkBegin = begin + count * w / workers;
    const std::size_t chunkEnd = begin + count * (w + 1) / workers;
    pool.emplace_back([&, chunkBegin, chunkEnd] {
      try {
        for (std::size_t i = chunkBegin; i < chunkEnd; ++i) {
          body(i);
        }
      } catch (...) {
        std::lock_guard lock(errorMutex);
        if (!firstError) {
          firstError = std::current_exception();
        }
      }
    });
  }
  for (auto& t : pool) {
    t.join();
  }
  if (firstError) {
    std::rethrow_exception(firstError);
  }
}

}  // namespace flowlens
