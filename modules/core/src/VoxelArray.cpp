#include "flowlens/core/VoxelArray.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace flowlens {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t pageSize() {
  static const auto size = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  return size;
}

std::size_t roundUp(std::size_t n, std::size_t step) { return (n + step - 1) / step * step; }

// Blocks of at least one huge page are mapped by us rather than by malloc: malloc would neither
// align them to 2 MiB nor keep them mapped between frees, and each fresh mapping of a 3 MB volume
// costs ~700 page faults of 4 KiB. Only the whole huge pages inside the block are marked, so the
// tail is not rounded up to 2 MiB of resident memory.
bool mappedByUs(std::size_t bytes) { return bytes >= kHugePage; }

}  // namespace

void* allocateVoxelMemory(std::size_t bytes) {
  if (!mappedByUs(bytes)) {
    void* p = std::malloc(bytes == 0 ? 1 : bytes);
    if (p == nullptr) throw std::bad_alloc();
    return p;
  }
  const std::size_t length = roundUp(bytes, pageSize());
  const std::size_t reserved = length + kHugePage;
  void* raw = ::mmap(nullptr, reserved, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = roundUp(start, kHugePage);
  if (aligned > start) ::munmap(raw, aligned - start);
  const std::uintptr_t end = aligned + length, reservedEnd = start + reserved;
  if (reservedEnd > end) ::munmap(reinterpret_cast<void*>(end), reservedEnd - end);
  // Advice only: where the kernel refuses it, nothing changes but speed.
  ::madvise(reinterpret_cast<void*>(aligned), bytes / kHugePage * kHugePage, MADV_HUGEPAGE);
  return reinterpret_cast<void*>(aligned);
}

void prefaultVoxelMemory(void* p, std::size_t bytes) noexcept {
  // Advice only, as above; on kernels without MADV_POPULATE_WRITE the first writes fault instead.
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
