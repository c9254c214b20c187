// The neighbour grid returns exactly the brute-force pairs.
#include <catch2/catch.hpp>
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
