// Replacement of the global operator new/delete (see bench_alloc.hpp). Every block carries a
// 16-byte header: the size the caller asked for, and the size of its mapping (0 = from malloc).
#include "bench_alloc.hpp"

#include <sys/mman.h>
#include <sys/prctl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <new>
#include <utility>

namespace nhmd::bench {
namespace {

constexpr std::size_t kHeader = 16;
constexpr std::size_t kLarge = std::size_t(1) << 20;
constexpr std::size_t kPage = 4096;

struct Header {
  std::size_t size;    // bytes requested by the caller
  std::size_t mapped;  // bytes of the mapping that holds the block; 0 for a malloc block
};
static_assert(sizeof(Header) == kHeader);
struct Kept {
  void* base = nullptr;  // start of the mapping (where the header lives)
  std::size_t mapped = 0;
};

std::atomic<std::size_t> g_live{0};
std::atomic<std::size_t> g_maps{0};
std::atomic<bool> g_warm{false};
std::atomic<PageAdvice> g_advice{PageAdvice::none};
std::mutex g_mutex;
std::array<Kept, 64> g_kept{};

std::size_t round_to_pages(std::size_t size) { return (size + kHeader + kPage - 1) / kPage * kPage; }

void* allocate(std::size_t size) {
  void* base = nullptr;
  std::size_t mapped = 0;
  if (size >= kLarge) {
    const std::size_t want = round_to_pages(size);
    if (g_warm.load()) {
      std::lock_guard lock(g_mutex);
      Kept* best = nullptr;
      for (Kept& k : g_kept)
        if (k.base && k.mapped >= want + kPage && (!best || k.mapped < best->mapped)) best = &k;
      if (best) {
        base = best->base;
        mapped = best->mapped;
        *best = Kept{};
      }
    }
    if (!base) {
      // One guard page after the block keeps it a VMA of its own (see huge_page_bytes).
      base = mmap(nullptr, want + kPage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (base == MAP_FAILED) throw std::bad_alloc();
      (void)mprotect(static_cast<char*>(base) + want, kPage, PROT_NONE);
      mapped = want + kPage;
      switch (g_advice.load()) {
        case PageAdvice::none: break;
        case PageAdvice::huge: (void)madvise(base, want, MADV_HUGEPAGE); break;
        case PageAdvice::no_huge: (void)madvise(base, want, MADV_NOHUGEPAGE); break;
      }
      g_maps.fetch_add(1, std::memory_order_relaxed);
    }
  } else {
    base = std::malloc(size + kHeader);
    if (!base) throw std::bad_alloc();
  }
  auto* h = static_cast<Header*>(base);
  h->size = size;
  h->mapped = mapped;
  g_live.fetch_add(size, std::memory_order_relaxed);
  return static_cast<char*>(base) + kHeader;
}

void deallocate(void* p) noexcept {
  if (!p) return;
  void* base = static_cast<char*>(p) - kHeader;
  const Header h = *static_cast<Header*>(base);
  g_live.fetch_sub(h.size, std::memory_order_relaxed);
  if (h.mapped == 0) {
    std::free(base);
    return;
  }
  if (g_warm.load()) {
    std::lock_guard lock(g_mutex);
    for (Kept& k : g_kept)
      if (!k.base) {
        k = Kept{base, h.mapped};
        return;
      }
  }
  munmap(base, h.mapped);
}

}  // namespace

void release_kept_blocks() {
  std::lock_guard lock(g_mutex);
  for (Kept& k : g_kept) {
    if (k.base) munmap(k.base, k.mapped);
    k = Kept{};
  }
}

void set_alloc_mode(AllocMode mode) {
  g_warm.store(mode == AllocMode::warm);
  if (mode == AllocMode::fresh) release_kept_blocks();
}

void set_page_advice(PageAdvice advice) {
  g_advice.store(advice);
  (void)prctl(PR_SET_THP_DISABLE, advice == PageAdvice::no_huge ? 1 : 0, 0, 0, 0);
}

void forbid_huge_pages(const void* p, std::size_t bytes) {
  const auto a = reinterpret_cast<std::uintptr_t>(p) / kPage * kPage;
  const auto b = (reinterpret_cast<std::uintptr_t>(p) + bytes + kPage - 1) / kPage * kPage;
  (void)madvise(reinterpret_cast<void*>(a), b - a, MADV_NOHUGEPAGE);
}

std::size_t huge_page_bytes(const void* p, std::size_t bytes) {
  std::FILE* f = std::fopen("/proc/self/smaps", "r");
  if (!f) return 0;
  const auto lo = reinterpret_cast<std::uintptr_t>(p), hi = lo + bytes;
  std::uintptr_t vma_lo = 0, vma_hi = 0;
  std::size_t total = 0;
  char line[512];
  while (std::fgets(line, sizeof line, f)) {
    unsigned long a = 0, b = 0;
    char dash = 0;
    if (std::sscanf(line, "%lx%c%lx ", &a, &dash, &b) == 3 && dash == '-') {
      vma_lo = a;
      vma_hi = b;
    } else if (std::strncmp(line, "AnonHugePages:", 14) == 0 && vma_lo < hi && lo < vma_hi) {
      const std::size_t kib = std::strtoul(line + 14, nullptr, 10);
      const std::size_t overlap = std::min<std::uintptr_t>(hi, vma_hi) - std::max<std::uintptr_t>(lo, vma_lo);
      total += std::min<std::size_t>(kib * 1024, overlap);
    }
  }
  std::fclose(f);
  return total;
}

std::size_t live_bytes() { return g_live.load(); }
std::size_t fresh_maps() { return g_maps.load(); }

}  // namespace nhmd::bench

// The replaceable global allocation functions ([new.delete]); the nothrow, sized and array
// forms of libstdc++ forward to these two, but are replaced too so no path can bypass them.
void* operator new(std::size_t size) { return nhmd::bench::allocate(size); }
void* operator new[](std::size_t size) { return nhmd::bench::allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return nhmd::bench::allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& t) noexcept { return operator new(size, t); }
void operator delete(void* p) noexcept { nhmd::bench::deallocate(p); }
void operator delete[](void* p) noexcept { nhmd::bench::deallocate(p); }
void operator delete(void* p, std::size_t) noexcept { nhmd::bench::deallocate(p); }
void operator delete[](void* p, std::size_t) noexcept { nhmd::bench::deallocate(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { nhmd::bench::deallocate(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { nhmd::bench::deallocate(p); }
