// An allocator for the large, short-lived containers of one tessellation (CGAL's cell and vertex blocks, the
// tessellated sites): big requests are carved from 2 MiB-aligned arenas advised as transparent huge pages,
// so that the ~1 GB first touched by a 10^6-sphere tessellation costs one page fault per 2 MiB instead of
// one per 4 KiB (the kernel's fault path was ~20 % of the run). Small requests go to operator new.
// Per thread: an arena is released when the last large block carved from it on this thread is freed (a
// tessellation frees all its blocks when its CGAL triangulation goes). Deallocation must happen on the
// allocating thread. Only addresses change: the containers' contents and iteration order do not.
#pragma once

#include <cstddef>
#include <new>

namespace grainproof::tessellation {

namespace huge_pages {
void* allocate(std::size_t bytes);  // throws std::bad_alloc
void deallocate(void* p, std::size_t bytes) noexcept;
}  // namespace huge_pages

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(huge_pages::allocate(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { huge_pages::deallocate(p, n * sizeof(T)); }
  template <class U>
  struct rebind {
    using other = HugePageAllocator<U>;
  };
  friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }
  friend bool operator!=(const HugePageAllocator&, const HugePageAllocator&) { return false; }
};

}  // namespace grainproof::tessellation
