// No allocation while stepping or rebuilding once warmed up (issue "speed and scale"): the pair
// list, the tangential history, the grid's and the walls' scratch keep their storage between
// rebuilds. Counted by replacing the global operator new in this test binary.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "helpers.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

TEST_CASE("A warmed-up rebuild allocates nothing: a bonded block flying past a wall", "[allocation]") {
  sim::Simulation s;
  testing::two_materials(s, 0.5, 0.3, 0.0);
  s.settings.gravity.setZero();
  s.settings.threads = 1;
  const double r = 0.5e-3, pitch = 1.02e-3;
  // a 6 x 6 x 6 block of bonded spheres, its bottom layer just above a plane wall (within the
  // skin: in the wall's candidate list, not touching), moving parallel to it at 2 m/s
  testing::add_bonded_block(s, 6, r, pitch, sim::Vec3(0, 0, r + 0.05e-3));
  for (auto& v : s.state.v) v = sim::Vec3(2.0, 0, 0);
  s.add_wall(testing::plane_wall(sim::Vec3::Zero(), sim::Vec3::UnitZ()));
  s.prepare();
  // warm-up: the first rebuilds size the spare buffers
  while (s.rebuild_count < 4) s.step();
  const long before = g_allocations.load();
  const std::int64_t rebuilds_before = s.rebuild_count;
  for (int k = 0; k < 3000; ++k) s.step();
  const long allocated = g_allocations.load() - before;
  const std::int64_t rebuilds = s.rebuild_count - rebuilds_before;
  INFO("rebuilds in the window: " << rebuilds << ", allocations: " << allocated);
  REQUIRE(rebuilds >= 3);
  REQUIRE(!s.walls[0].state.slots.empty());
  CHECK(allocated == 0);
}
