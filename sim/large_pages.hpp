#pragma once
// Large arrays on 2 MiB pages. A stem of 1e5 spheres or more keeps its bonds' and spheres' state in
// arrays of megabytes that the step streams through every step; on 4 KiB pages each of its some
// 25 streams crosses a page every 512 doubles, and each crossing can be a miss in the translation
// buffers (in a virtual machine, a two-level page walk). With the arrays on 2 MiB pages the
// 1e6-sphere stem's step was 1.8 to 14.3 % faster in 7 of 7 comparisons inside one process on this
// project's 2-vCPU machine, the 1e5-sphere one in 5 of 7 (benchmarks/2026-12-25-large-pages.md).
//
// The stemcut executable's global operator new (app/operator_new.cpp) calls allocate(): a block
// of at least kLargePageBytes is aligned to 2 MiB and advised to the kernel as huge-page memory
// (madvise MADV_HUGEPAGE: Linux's transparent huge pages, where they are enabled as `madvise` or
// `always`; elsewhere the advice is refused and the block stays on ordinary pages). Everything is
// freed with std::free. No result depends on it: it changes where bytes live, not what is computed.
#include <cstddef>

namespace sim {

constexpr std::size_t kLargePageBytes = std::size_t(2) << 20;  // 2 MiB: the x86-64 huge page

// Whether blocks of kLargePageBytes or more are put on large pages (default: yes). Read at each
// allocation, so a benchmark can build one model with it and one without (stemcut bench --scale
// --large-pages on off).
void set_large_pages(bool on);
bool large_pages();

// malloc's contract (nullptr when out of memory), the block aligned to at least `align` (a power
// of two; 0: malloc's own); blocks of kLargePageBytes or more to 2 MiB and advised as above.
void* allocate(std::size_t bytes, std::size_t align = 0) noexcept;

}  // namespace sim
