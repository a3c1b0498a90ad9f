#pragma once
// Contiguous voxel storage that is not zero-filled on allocation.

#include <cstddef>
#include <memory>
#include <vector>

namespace flowlens {

// Memory for voxel arrays: blocks of 2 MiB or more are mapped on their own (so that
// prefaultVoxelMemory can map their pages in at once), smaller ones come from malloc. Release
// with the same byte count.
void* allocateVoxelMemory(std::size_t bytes);
void releaseVoxelMemory(void* p, std::size_t bytes) noexcept;
// Maps in a block's pages in one call instead of one page fault each on first touch (a fault is
// costly in a virtual machine). Zero-filled pages, as the kernel gives them; run it in the worker
// threads that will fill the blocks, so that the kernel's zeroing runs in parallel too.
void prefaultVoxelMemory(void* p, std::size_t bytes) noexcept;

// An allocator whose value-less construct() default-initialises: resize() of a float vector then
// leaves the memory untouched, so the first write (often from parallel loops) is also the
// first touch of each page. Zero-filling 230 MB first costs more than decoding it.
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  using value_type = T;
  DefaultInitAllocator() = default;
  template <typename U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocateVoxelMemory(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { releaseVoxelMemory(p, n * sizeof(T)); }
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

// One scalar volume (or one velocity component) in VolumeGeometry::linearIndex order.
using FloatVolume = std::vector<float, DefaultInitAllocator<float>>;

}  // namespace flowlens
