#include "sim/large_pages.hpp"

#include <atomic>
#include <cstdlib>
#include <sys/mman.h>
#include <unistd.h>

namespace sim {

namespace {
std::atomic<bool> g_large_pages{true};
}

void set_large_pages(bool on) { g_large_pages.store(on, std::memory_order_relaxed); }
bool large_pages() { return g_large_pages.load(std::memory_order_relaxed); }

void* allocate(std::size_t bytes, std::size_t align) noexcept {
  if (bytes == 0) bytes = 1;
  if (bytes >= kLargePageBytes && large_pages()) {
    void* p = nullptr;
    if (posix_memalign(&p, align > kLargePageBytes ? align : kLargePageBytes, bytes) != 0) return nullptr;
    // the whole block, to the end of its last small page: the kernel backs each 2 MiB of it that
    // lies wholly in the mapping with a huge page at first touch, the rest with small pages
    static const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    madvise(p, (bytes + page - 1) / page * page, MADV_HUGEPAGE);  // refused where THP is off: then small pages
    return p;
  }
  if (align <= alignof(std::max_align_t)) return std::malloc(bytes);
  void* p = nullptr;
  return posix_memalign(&p, align < sizeof(void*) ? sizeof(void*) : align, bytes) == 0 ? p : nullptr;
}

}  // namespace sim
