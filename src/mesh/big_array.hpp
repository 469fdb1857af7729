// Storage for NHMD's large arrays (CI, CJ, CK, coordinates): a std::vector whose resize()
// default-initialises (no zero fill of arrays that are written in full right after, which on a
// fresh mapping would touch every page twice), and whose large blocks are advised to the
// kernel as transparent-huge-page candidates (Linux madvise(MADV_HUGEPAGE); one fault per 2 MiB
// instead of per 4 KiB). NHMD_HUGE_PAGES=0 in the environment turns the advice off.
#pragma once
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace nhmd {

/// Advises [p, p + bytes) (its 2 MiB-aligned interior) for transparent huge pages, if the
/// platform has them and NHMD_HUGE_PAGES is not "0". Never fails.
void advise_huge_pages(void* p, std::size_t bytes) noexcept;
/// Whether advise_huge_pages does anything (platform support and NHMD_HUGE_PAGES).
[[nodiscard]] bool huge_page_advice_enabled() noexcept;

template <class T>
struct BigArrayAllocator {
  using value_type = T;
  static constexpr std::size_t kAdviseBytes = std::size_t(4) << 20;

  BigArrayAllocator() = default;
  template <class U>
  constexpr BigArrayAllocator(const BigArrayAllocator<U>&) noexcept {}

  [[nodiscard]] T* allocate(std::size_t n) {
    T* p = std::allocator<T>{}.allocate(n);
    if (n * sizeof(T) >= kAdviseBytes) advise_huge_pages(p, n * sizeof(T));
    return p;
  }
  void deallocate(T* p, std::size_t n) noexcept { std::allocator<T>{}.deallocate(p, n); }
  /// Default-initialisation: resize(n) leaves trivial elements unwritten.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  friend constexpr bool operator==(const BigArrayAllocator&, const BigArrayAllocator<U>&) noexcept {
    return true;
  }
};

template <class T>
using big_vector = std::vector<T, BigArrayAllocator<T>>;

}  // namespace nhmd
