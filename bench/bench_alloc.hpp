// Allocation control for the benchmarks: this program replaces the global operator new/delete
// so that large blocks (>= 1 MiB) are either fresh pages every time (first-touch cost counted)
// or kept after delete and handed out again (warm buffers), for NHMD and VTK alike.
#pragma once
#include <cstddef>

namespace nhmd::bench {

enum class AllocMode {
  fresh,  // large blocks: mmap on new, munmap on delete: every build pays its page faults
  warm,   // large blocks: delete keeps them (pages stay resident); new reuses the best fit
};

/// Switches the mode; leaving warm releases every kept block.
void set_alloc_mode(AllocMode mode);
/// Unmaps every kept block (warm mode keeps going afterwards).
void release_kept_blocks();
/// Bytes currently held by live allocations made through operator new (kept blocks excluded).
[[nodiscard]] std::size_t live_bytes();
/// Number of large blocks that had to be freshly mapped so far (reuses are not counted).
[[nodiscard]] std::size_t fresh_maps();

/// Transparent-huge-page treatment of the large blocks mapped from now on (each large block is
/// its own mapping, followed by an inaccessible guard page so that the kernel never merges two
/// blocks into one VMA: /proc/self/smaps then reports each block's huge pages separately).
enum class PageAdvice {
  none,      // no advice: the system default (with THP "madvise", 4 KiB pages)
  huge,      // madvise(MADV_HUGEPAGE): 2 MiB pages where the kernel has them
  no_huge,   // madvise(MADV_NOHUGEPAGE), and THP disabled for the process (PR_SET_THP_DISABLE)
             // while this mode is set, so that a later MADV_HUGEPAGE (NHMD's big arrays advise
             // themselves) cannot give the block huge pages at its first touch either
};
void set_page_advice(PageAdvice advice);
/// Marks the pages of [p, p + bytes) MADV_NOHUGEPAGE (khugepaged then never collapses them).
void forbid_huge_pages(const void* p, std::size_t bytes);
/// Bytes of [p, p + bytes) that the kernel backs with transparent huge pages now: the
/// AnonHugePages of the VMAs that [p, p + bytes) overlaps (/proc/self/smaps; a large block is
/// its own VMA), clipped to the range; 0 where smaps is not available.
[[nodiscard]] std::size_t huge_page_bytes(const void* p, std::size_t bytes);

}  // namespace nhmd::bench
