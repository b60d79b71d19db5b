// Arenas of transparent huge pages for lib/tessellation/huge_page_allocator.hpp.
#include "lib/tessellation/huge_page_allocator.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace grainproof::tessellation::huge_pages {

namespace {

constexpr std::size_t small_limit = std::size_t(64) << 10;  // below: operator new (CGAL's first blocks)
constexpr std::size_t huge_page = std::size_t(2) << 20;
constexpr std::size_t arena_bytes = std::size_t(64) << 20;  // one mmap serves many blocks

#if defined(__linux__)
struct Arena {
  char* base = nullptr;  // as mapped
  std::size_t mapped = 0;
  char* next = nullptr;  // bump pointer (2 MiB-aligned region [first, end))
  char* end = nullptr;
};

struct State {
  std::vector<Arena> arenas;  // the last one is the one carved from
  std::size_t live = 0;       // large blocks not yet freed
  ~State() { release(); }
  void release() {
    for (const Arena& a : arenas) munmap(a.base, a.mapped);
    arenas.clear();
  }
};

thread_local State state;

std::size_t round_up(std::size_t x, std::size_t to) { return (x + to - 1) / to * to; }

void* carve(std::size_t bytes) {
  bytes = round_up(bytes, 64);  // cache-line aligned blocks
  if (state.arenas.empty() || std::size_t(state.arenas.back().end - state.arenas.back().next) < bytes) {
    const std::size_t usable = round_up(std::max(bytes, arena_bytes), huge_page);
    const std::size_t mapped = usable + huge_page;  // room to align the start to 2 MiB
    void* m = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) throw std::bad_alloc();
    Arena a;
    a.base = static_cast<char*>(m);
    a.mapped = mapped;
    a.next = reinterpret_cast<char*>(round_up(reinterpret_cast<std::uintptr_t>(a.base), huge_page));
    a.end = a.next + usable;
    madvise(a.next, usable, MADV_HUGEPAGE);  // advice only: without THP this is plain anonymous memory
    state.arenas.push_back(a);
  }
  Arena& a = state.arenas.back();
  void* p = a.next;
  a.next += bytes;
  ++state.live;
  return p;
}
#endif

}  // namespace

void* allocate(std::size_t bytes) {
#if defined(__linux__)
  if (bytes >= small_limit) return carve(bytes);
#endif
  return ::operator new(bytes);
}

void deallocate(void* p, std::size_t bytes) noexcept {
#if defined(__linux__)
  if (bytes >= small_limit) {
    if (--state.live == 0) state.release();
    return;
  }
#endif
  ::operator delete(p);
}

}  // namespace grainproof::tessellation::huge_pages
