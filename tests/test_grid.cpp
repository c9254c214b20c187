// The neighbour grid returns exactly the brute-force pairs.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "sim/neighbor_grid.hpp"

TEST_CASE("Neighbour grid equals brute force on random packings", "[grid]") {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 6; ++trial) {
    const int n = 300 + 400 * trial;
    std::uniform_real_distribution<double> pos(0, 0.01 + 0.005 * trial), rad(0.2e-3, 0.6e-3);
    std::vector<sim::Vec3> x(n);
    std::vector<double> r(n);
    for (int i = 0; i < n; ++i) {
      x[i] = {pos(rng), pos(rng), trial % 2 ? pos(rng) * 0.1 : pos(rng)};  // also flat boxes
      r[i] = rad(rng);
    }
    const double skin = 0.1e-3 * trial;
    sim::NeighborGrid g;
    std::vector<std::pair<int, int>> pairs;
    g.build(x, r, skin, pairs);
    const auto ref = sim::brute_force_pairs(x, r, skin);
    INFO("trial " << trial << ": grid " << pairs.size() << " pairs, brute force " << ref.size());
    CHECK(!ref.empty());
    CHECK(pairs == ref);
  }
}

TEST_CASE("Neighbour grid equals brute force with size classes: a fine band in a coarse stem, and a wide spread",
          "[grid]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  // a coarse block of 0.5 mm spheres with a band of 0.22 mm ones across it (two classes), then
  // radii spread over a factor 40 (more octaves than the grid keeps classes: the top ones merged)
  // (trial 2: the band, and 60 spheres flung across a box 30 times the block's size: the grid is hashed)
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<sim::Vec3> x;
    std::vector<double> r;
    for (int i = 0; i < 2500; ++i) {
      const sim::Vec3 p(0.012 * u(rng), 0.006 * u(rng), 0.006 * u(rng));
      const bool band = p.x() > 0.004 && p.x() < 0.008;
      x.push_back(p);
      r.push_back(trial != 1 ? (band ? 0.22e-3 : 0.5e-3) : 0.05e-3 * std::pow(40.0, u(rng)));
    }
    if (trial == 2)
      for (int i = 0; i < 60; ++i) {
        x.emplace_back(0.36 * u(rng) - 0.18, 0.18 * u(rng) - 0.09, 0.18 * u(rng) - 0.09);
        r.push_back(i % 2 ? 0.22e-3 : 0.5e-3);
        if (i % 10 == 0) {  // some in pairs close enough to be listed
          x.push_back(x.back() + sim::Vec3(0.6e-3, 0.2e-3, 0));
          r.push_back(0.5e-3);
        }
      }
    const double skin = 0.1e-3;
    sim::NeighborGrid g;
    std::vector<std::pair<int, int>> pairs;
    g.build(x, r, skin, pairs);
    const auto ref = sim::brute_force_pairs(x, r, skin);
    INFO("trial " << trial << ": " << g.classes() << " classes, grid " << pairs.size() << " pairs, brute force " << ref.size());
    CHECK(g.classes() == (trial != 1 ? 2 : 4));
    if (trial != 1) CHECK(g.hashed() == (trial == 2));  // (trial 1's few smallest spheres are sparse: hashed too)
    CHECK(!ref.empty());
    CHECK(pairs == ref);
    // a second build with the grid warm gives the same list
    std::vector<std::pair<int, int>> again;
    g.build(x, r, skin, again);
    CHECK(again == ref);
  }
}

TEST_CASE("The grid's clearance holds against brute force: a sphere called free has no surface within 4 skins",
          "[grid]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  // a packed band-and-coarse block, and 80 spheres of both sizes flung across a box 30 times its size
  std::vector<sim::Vec3> x;
  std::vector<double> r;
  for (int i = 0; i < 2000; ++i) {
    const sim::Vec3 p(0.012 * u(rng), 0.006 * u(rng), 0.006 * u(rng));
    x.push_back(p);
    r.push_back(p.x() > 0.004 && p.x() < 0.008 ? 0.22e-3 : 0.5e-3);
  }
  for (int i = 0; i < 80; ++i) {
    x.emplace_back(0.36 * u(rng) - 0.18, 0.18 * u(rng) - 0.09, 0.18 * u(rng) - 0.09);
    r.push_back(i % 2 ? 0.22e-3 : 0.5e-3);
    if (i % 8 == 0) {  // a close neighbour 0.2-1.2 mm off: some within 4 skins, some listed
      x.push_back(x.back() + sim::Vec3(0.6e-3 + 1e-3 * u(rng), 0, 0));
      r.push_back(0.22e-3);
    }
  }
  const double skin = 0.1e-3, clear = sim::NeighborGrid::kClearSkins * skin;
  sim::NeighborGrid g;
  std::vector<std::pair<int, int>> pairs;
  std::vector<double> clearance;
  g.build(x, r, skin, pairs, &clearance);
  const int n = static_cast<int>(x.size());
  REQUIRE(clearance.size() == x.size());
  int free = 0, wrong = 0, missed = 0;
  for (int i = 0; i < n; ++i) {
    double nearest = 1e300;  // the smallest surface gap to any other sphere
    for (int j = 0; j < n; ++j)
      if (j != i) nearest = std::min(nearest, (x[j] - x[i]).norm() - r[i] - r[j]);
    if (clearance[i] == clear) {
      ++free;
      wrong += nearest < clear;  // called free with a surface nearer than 4 skins
    } else {
      CHECK(clearance[i] == skin);
      missed += nearest >= clear + 1e-12;  // free by brute force, but not called so
    }
  }
  INFO(free << " of " << n << " called free; " << wrong << " wrongly, " << missed << " free ones missed");
  CHECK(free > 40);
  CHECK(wrong == 0);
  CHECK(missed == 0);
}
