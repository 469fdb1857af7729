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

}  // namespace nhmd::bench
