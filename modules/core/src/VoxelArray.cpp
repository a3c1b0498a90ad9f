#include "flowlens/core/VoxelArray.h"

#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace flowlens {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

}  // namespace

void* allocateVoxelMemory(std::size_t bytes) {
  if (bytes < 2 * kHugePage) {
    void* p = std::malloc(bytes == 0 ? 1 : bytes);
    if (p == nullptr) throw std::bad_alloc();
    return p;
  }
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (p == nullptr) throw std::bad_alloc();
  ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure changes nothing but speed
  return p;
}

void releaseVoxelMemory(void* p) noexcept { std::free(p); }

}  // namespace flowlens
