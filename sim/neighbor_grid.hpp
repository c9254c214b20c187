#pragma once
// Neighbour search in O(N): uniform cell grids with a Verlet skin. Pairs (i < j) whose
// surfaces are closer than `skin` are listed; the list stays valid until some particle has
// moved more than its allowance since the build (allowed_displacement in sim/stages.hpp: half a
// skin, or more for a sphere flying free; Simulation::step checks it each step).
//
// Polydisperse packings (a refined band of small spheres in a coarse stem) get one grid per size
// class, each with cells sized for its own largest sphere: a single grid sized for the largest
// sphere puts (r_max / r_small)^3 small spheres in each cell, and each small sphere then tests
// 27 such cells (the refined band's 0.22 mm spheres in cells sized for 0.5 mm: some 400
// candidates each instead of some 40). A pair of one class is found in its class's grid; a pair
// of two classes is found once, from the smaller sphere, in the larger class's grid, whose cells
// cover every reach r_small + r_large + skin <= 2 r_large + skin (the scheme of LAMMPS's
// `neighbor multi`). The list is the same pair for pair.
//
// A grid whose cells over the particles' bounding box would outnumber the particles several times
// (a cut's free end and debris flying off spread the box to 30,000 times the stem's volume) is
// hashed instead: cells of the same edge, kept in a table of ~2 buckets per particle, so the
// cells never grow coarse with the box (a dense grid capped at 4 cells per particle had cells of
// 6 mm there, each holding hundreds of the stem's spheres).
#include <cstdint>
#include <utility>
#include <vector>

#include "sim/types.hpp"

namespace sim {

class NeighborGrid {
 public:
  // Builds the list of pairs with |xi - xj| < ri + rj + skin, sorted by (i, j).
  // With `clearance`: per particle a lower bound, at this build, on its surface gap to every
  // particle it is not listed with: kClearSkins x skin for a sphere flying free (listed with
  // none, and no other surface that near), else the skin (any unlisted pair is a skin apart).
  void build(const std::vector<Vec3>& x, const std::vector<double>& r, double skin,
             std::vector<std::pair<int, int>>& pairs, std::vector<double>* clearance = nullptr);
  static constexpr double kClearSkins = 4;
  // The size classes of the last build (1 for a packing whose radii lie within a factor 2).
  int classes() const { return static_cast<int>(grids_.size()); }
  // Whether the last build hashed any class's cells (sparse box).
  bool hashed() const {
    for (const auto& g : grids_)
      if (g.hashed) return true;
    return false;
  }

 private:
  // One size class's grid over the common box: its particles, in ascending index per cell.
  struct ClassGrid {
    double rmax = 0;
    bool hashed = false;  // cells in a hash table (sparse box) rather than a dense array
    int dims[3] = {1, 1, 1};
    double edge = 1;  // m, the cells' edge, 2 rmax + skin (the same along every axis)
    std::vector<int> members, cell_start, cell_items, cell_of, fill;  // cell_start: per cell or bucket
    std::vector<std::uint64_t> item_cell;  // hashed: each item's cell key (a bucket holds several cells)
  };
  template <bool Hashed>
  static void find_pairs(const ClassGrid& g, int i, bool own, const std::vector<Vec3>& x, const std::vector<double>& r,
                         const Vec3& lo, double skin, std::vector<std::pair<int, int>>& pairs, double* clearance);
  bool flies_free(int i, const std::vector<Vec3>& x, const std::vector<double>& r, const Vec3& lo, double clear) const;
  std::vector<ClassGrid> grids_;  // kept between builds: no allocation once warm
  std::vector<int> class_of_;
};

// Reference O(N^2) search with the same criterion, for tests.
std::vector<std::pair<int, int>> brute_force_pairs(const std::vector<Vec3>& x,
                                                   const std::vector<double>& r, double skin);

}  // namespace sim
