// sim::allocate (sim/large_pages.hpp): the stemcut executable's operator new puts blocks of 2 MiB
// or more on large pages. The test binary has an operator new of its own (test_allocation.cpp),
// so the policy is called here directly.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/large_pages.hpp"

namespace {
// The kernel's word on the mapping that holds p (/proc/self/smaps): whether its pages may be huge.
int thp_eligible(const void* p) {
  std::ifstream f("/proc/self/smaps");
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  std::string line;
  bool inside = false;
  while (std::getline(f, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= a && a < hi;
      continue;
    }
    if (inside && line.rfind("THPeligible:", 0) == 0) return std::stoi(line.substr(12));
  }
  return -1;  // not said
}
bool thp_offered() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string s;
  std::getline(f, s);
  return s.find("[always]") != std::string::npos || s.find("[madvise]") != std::string::npos;
}
bool aligned(const void* p, std::size_t a) { return reinterpret_cast<std::uintptr_t>(p) % a == 0; }
}  // namespace

TEST_CASE("Blocks of 2 MiB or more are aligned to 2 MiB and advised as huge-page memory, smaller ones are malloc's", "[large_pages]") {
  REQUIRE(sim::large_pages());  // the default
  const std::size_t big = 8 * sim::kLargePageBytes + 12345;
  void* p = sim::allocate(big);
  REQUIRE(p);
  CHECK(aligned(p, sim::kLargePageBytes));
  std::memset(p, 1, big);  // every byte is the caller's
  if (thp_offered()) {
    CHECK(thp_eligible(p) == 1);
  } else {
    WARN("transparent huge pages are off on this machine: the advice is refused, the block stays on small pages");
  }
  std::free(p);
  // an aligned request keeps its alignment, small or large
  void* q = sim::allocate(1000, 256);
  REQUIRE(q);
  CHECK(aligned(q, 256));
  std::free(q);
  void* r = sim::allocate(sim::kLargePageBytes, 64);
  REQUIRE(r);
  CHECK(aligned(r, sim::kLargePageBytes));
  std::free(r);
  // switched off, a large block is malloc's own, advised nothing (whether its pages may be huge
  // then depends on what the heap held before: not checked)
  sim::set_large_pages(false);
  CHECK_FALSE(sim::large_pages());
  void* s = sim::allocate(big);
  sim::set_large_pages(true);
  REQUIRE(s);
  std::memset(s, 1, big);
  std::free(s);
  void* z = sim::allocate(0);  // malloc's contract for 0 bytes: a unique pointer
  CHECK(z != nullptr);
  std::free(z);
}
