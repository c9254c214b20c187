#pragma once
// Neighbour search in O(N): a uniform cell grid with a Verlet skin. Pairs (i < j) whose
// surfaces are closer than `skin` are listed; the list stays valid until some particle has
// moved more than skin / 2 since the build (needs_rebuild in sim/stages.hpp checks it each step).
#include <utility>
#include <vector>

#include "sim/types.hpp"

namespace sim {

class NeighborGrid {
 public:
  // Builds the list of pairs with |xi - xj| < ri + rj + skin, sorted by (i, j).
  void build(const std::vector<Vec3>& x, const std::vector<double>& r, double skin,
             std::vector<std::pair<int, int>>& pairs);

 private:
  std::vector<int> cell_start_, cell_items_, cell_of_, fill_;  // kept between builds: no allocation once warm
};

// Reference O(N^2) search with the same criterion, for tests.
std::vector<std::pair<int, int>> brute_force_pairs(const std::vector<Vec3>& x,
                                                   const std::vector<double>& r, double skin);

}  // namespace sim
