#include "flowlens/core/VoxelArray.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace flowlens {
namespace {

constexpr std::size_t kMappedFromBytes = std::size_t{2} << 20;

std::size_t pageSize() {
  static const auto size = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  return size;
}

std::size_t roundUp(std::size_t n, std::size_t step) { return (n + step - 1) / step * step; }

// Blocks of at least 2 MiB (a 3 MB volume) are mapped by us rather than by malloc, so that they
// can be prefaulted in one call (prefaultVoxelMemory) by the threads that fill them, instead of
// ~700 page faults each at first touch. They are not marked for transparent huge pages: on the
// development VM the kernel's zeroing of fresh 2 MiB pages made a 230 MB import 0.1-0.4 s slower
// in most runs (median of 6: 0.78 s with, 0.68 s without; bench/README.md).
bool mappedByUs(std::size_t bytes) { return bytes >= kMappedFromBytes; }

}  // namespace

void* allocateVoxelMemory(std::size_t bytes) {
  if (!mappedByUs(bytes)) {
    void* p = std::malloc(bytes == 0 ? 1 : bytes);
    if (p == nullptr) throw std::bad_alloc();
    return p;
  }
  void* p = ::mmap(nullptr, roundUp(bytes, pageSize()), PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  return p;
}

void prefaultVoxelMemory(void* p, std::size_t bytes) noexcept {
  // Advice only: on kernels without MADV_POPULATE_WRITE the first writes fault instead.
  if (mappedByUs(bytes)) ::madvise(p, roundUp(bytes, pageSize()), MADV_POPULATE_WRITE);
}

void releaseVoxelMemory(void* p, std::size_t bytes) noexcept {
  if (!mappedByUs(bytes)) {
    std::free(p);
    return;
  }
  ::munmap(p, roundUp(bytes, pageSize()));
}

}  // namespace flowlens
