#include "sim/neighbor_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sim {

namespace {

// At most this many size classes: radii spread over more than a factor 2^kMaxClasses share the
// last class (correct, only slower).
constexpr int kMaxClasses = 4;

// A hashed grid's cell coordinates are clamped to [0, kMaxCoord] (21 bits each in the key): a
// clamp is monotone and moves no two coordinates further apart, so two particles within a cell
// edge still fall in the same or adjacent cells (only a blown-up run's far spheres are clamped).
constexpr int kMaxCoord = (1 << 21) - 1;
// Cell coordinate of position p along an axis: clamped in floating point before the conversion
// (a blown-up run's coordinates would overflow an int).
int cell_coord(double p, double lo, double edge, int dims) {
  return static_cast<int>(std::min(static_cast<double>(dims - 1), (p - lo) / edge));
}
std::uint64_t cell_key(int x, int y, int z) {
  return (static_cast<std::uint64_t>(z) << 42) | (static_cast<std::uint64_t>(y) << 21) | static_cast<std::uint64_t>(x);
}
// Bucket of a cell key in a table of `mask + 1` (a power of two) buckets (a 64-bit mix, splitmix64's).
long bucket_of(std::uint64_t k, std::uint64_t mask) {
  k ^= k >> 30;
  k *= 0xbf58476d1ce4e5b9ULL;
  k ^= k >> 27;
  k *= 0x94d049bb133111ebULL;
  k ^= k >> 31;
  return static_cast<long>(k & mask);
}

}  // namespace

// The pairs of particle i with the particles of grid g in the 27 cells around it (with own: of
// i's class, only j > i), appended as (min, max). Raw pointers: the appends cannot move them.
template <bool Hashed>
void NeighborGrid::find_pairs(const ClassGrid& g, int i, bool own, const std::vector<Vec3>& x,
                              const std::vector<double>& r, const Vec3& lo, double skin,
                              std::vector<std::pair<int, int>>& pairs, double* clearance) {
  const int* start = g.cell_start.data();
  const int* items = g.cell_items.data();
  const std::uint64_t* keys = g.item_cell.data();
  const std::uint64_t mask = static_cast<std::uint64_t>(g.cell_start.size() - 2);
  const Vec3 xi = x[i];
  const double ri = r[i];
  int cc[3];
  for (int d = 0; d < 3; ++d) cc[d] = cell_coord(xi[d], lo[d], g.edge, g.dims[d]);
  const int dims0 = g.dims[0], dims1 = g.dims[1], dims2 = g.dims[2];
  const double clear = NeighborGrid::kClearSkins * skin;
  for (int z = std::max(0, cc[2] - 1); z <= std::min(dims2 - 1, cc[2] + 1); ++z)
    for (int y = std::max(0, cc[1] - 1); y <= std::min(dims1 - 1, cc[1] + 1); ++y)
      for (int xx = std::max(0, cc[0] - 1); xx <= std::min(dims0 - 1, cc[0] + 1); ++xx) {
        long c;
        std::uint64_t key = 0;
        if constexpr (Hashed) {
          key = cell_key(xx, y, z);
          c = bucket_of(key, mask);  // the bucket holds this cell's items and maybe other cells'
        } else {
          c = (static_cast<long>(z) * dims1 + y) * dims0 + xx;
        }
        for (int k = start[c], e = start[c + 1]; k < e; ++k) {
          if constexpr (Hashed)
            if (keys[k] != key) continue;
          const int j = items[k];
          if (own && j <= i) continue;
          const double cut = ri + r[j] + skin;
          const double d2 = (x[j] - xi).squaredNorm();
          if (d2 < cut * cut) {
            pairs.emplace_back(std::min(i, j), std::max(i, j));
            if (clearance) clearance[i] = clearance[j] = skin;  // not flying free
          } else if (clearance) {
            const double near = ri + r[j] + clear;
            if (d2 < near * near) clearance[i] = clearance[j] = skin;  // unlisted, but nearer than clear
          }
        }
      }
}

// Whether particle i (listed with none) has no other particle's surface within `clear` of its
// own: every grid's cells within reach r_i + r_max(grid) + clear of i's cell are searched, and a
// particle in no such cell lies beyond the searched block's faces, at least that reach away.
bool NeighborGrid::flies_free(int i, const std::vector<Vec3>& x, const std::vector<double>& r, const Vec3& lo,
                              double clear) const {
  const Vec3 xi = x[i];
  const double ri = r[i];
  for (const ClassGrid& g : grids_) {
    const int reach = static_cast<int>(std::ceil((ri + g.rmax + clear) / g.edge));
    const std::uint64_t mask = static_cast<std::uint64_t>(g.cell_start.size() - 2);
    int cc[3];
    for (int d = 0; d < 3; ++d) cc[d] = cell_coord(xi[d], lo[d], g.edge, g.dims[d]);
    for (int z = std::max(0, cc[2] - reach); z <= std::min(g.dims[2] - 1, cc[2] + reach); ++z)
      for (int y = std::max(0, cc[1] - reach); y <= std::min(g.dims[1] - 1, cc[1] + reach); ++y)
        for (int xx = std::max(0, cc[0] - reach); xx <= std::min(g.dims[0] - 1, cc[0] + reach); ++xx) {
          const std::uint64_t key = cell_key(xx, y, z);
          const long c = g.hashed ? bucket_of(key, mask) : (static_cast<long>(z) * g.dims[1] + y) * g.dims[0] + xx;
          for (int k = g.cell_start[c]; k < g.cell_start[c + 1]; ++k) {
            if (g.hashed && g.item_cell[k] != key) continue;
            const int j = g.cell_items[k];
            if (j == i) continue;
            const double near = ri + r[j] + clear;
            if ((x[j] - xi).squaredNorm() < near * near) return false;
          }
        }
  }
  return true;
}

void NeighborGrid::build(const std::vector<Vec3>& x, const std::vector<double>& r, double skin,
                         std::vector<std::pair<int, int>>& pairs, std::vector<double>* clearance) {
  pairs.clear();
  const int n = static_cast<int>(x.size());
  if (clearance) clearance->assign(n, kClearSkins * skin);
  if (n == 0) return;
  double rmin = r[0], rmax = r[0];
  Vec3 lo = x[0], hi = x[0];
  for (int i = 0; i < n; ++i) {
    rmin = std::min(rmin, r[i]);
    rmax = std::max(rmax, r[i]);
    lo = lo.cwiseMin(x[i]);
    hi = hi.cwiseMax(x[i]);
  }
  for (int d = 0; d < 3; ++d)
    if (!std::isfinite(lo[d]) || !std::isfinite(hi[d])) throw UserError("neighbour grid: a particle position is not finite");
  // Size classes by octave of the radius above the smallest: class k holds r in [2^k, 2^(k+1)) rmin.
  auto octave = [&](double ri) {
    if (!(rmin > 0)) return 0;
    return std::min(kMaxClasses - 1, static_cast<int>(std::floor(std::log2(ri / rmin))));
  };
  std::array<int, kMaxClasses> used{}, index_of{};  // index_of: octave -> class (empty octaves dropped)
  class_of_.resize(n);
  for (int i = 0; i < n; ++i) used[octave(r[i])] = 1;
  int nclass = 0;
  for (int k = 0; k < kMaxClasses; ++k)
    if (used[k]) index_of[k] = nclass++;
  grids_.resize(nclass);
  for (auto& g : grids_) {
    g.members.clear();
    g.rmax = 0;
  }
  for (int i = 0; i < n; ++i) {
    const int c = index_of[octave(r[i])];
    class_of_[i] = c;
    grids_[c].members.push_back(i);  // ascending i
    grids_[c].rmax = std::max(grids_[c].rmax, r[i]);
  }

  for (ClassGrid& g : grids_) {
    const int m = static_cast<int>(g.members.size());
    // A cell of edge >= the class's largest interaction distance with a class of its own size or
    // smaller: those neighbours are in the 27 cells around. Dense while the box holds at most ~4
    // cells per particle of the class (and no axis more than 1024), hashed beyond.
    const double h = 2 * g.rmax + skin;
    g.edge = h;
    double cells = 1;
    for (int d = 0; d < 3; ++d) {
      g.dims[d] = static_cast<int>(std::min(static_cast<double>(kMaxCoord), std::floor((hi[d] - lo[d]) / h))) + 1;
      cells *= g.dims[d];
    }
    g.hashed = cells > std::max(64.0, 4.0 * m) || g.dims[0] > 1024 || g.dims[1] > 1024 || g.dims[2] > 1024;
    long ncell = static_cast<long>(cells);
    std::uint64_t mask = 0;
    if (g.hashed) {
      long t = 1;
      while (t < 2L * m) t <<= 1;
      ncell = t;
      mask = static_cast<std::uint64_t>(t - 1);
    }
    g.cell_of.resize(m);
    g.cell_start.assign(ncell + 1, 0);
    for (int q = 0; q < m; ++q) {
      const Vec3& p = x[g.members[q]];
      int cc[3];
      for (int d = 0; d < 3; ++d) cc[d] = cell_coord(p[d], lo[d], g.edge, g.dims[d]);
      const long c = g.hashed ? bucket_of(cell_key(cc[0], cc[1], cc[2]), mask)
                              : (static_cast<long>(cc[2]) * g.dims[1] + cc[1]) * g.dims[0] + cc[0];
      g.cell_of[q] = static_cast<int>(c);
      ++g.cell_start[c + 1];
    }
    for (long c = 0; c < ncell; ++c) g.cell_start[c + 1] += g.cell_start[c];
    g.cell_items.resize(m);
    g.fill.assign(g.cell_start.begin(), g.cell_start.end() - 1);
    for (int q = 0; q < m; ++q) g.cell_items[g.fill[g.cell_of[q]]++] = g.members[q];  // ascending i per cell
    if (g.hashed) {
      g.item_cell.resize(m);
      for (int k = 0; k < m; ++k) {
        const Vec3& p = x[g.cell_items[k]];
        int cc[3];
        for (int d = 0; d < 3; ++d) cc[d] = cell_coord(p[d], lo[d], g.edge, g.dims[d]);
        g.item_cell[k] = cell_key(cc[0], cc[1], cc[2]);
      }
    }
  }

  for (int i = 0; i < n; ++i) {
    const int ci = class_of_[i];
    // its own class (pairs j > i) and every larger class (each such pair found from i only)
    for (int cg = ci; cg < nclass; ++cg) {
      const ClassGrid& g = grids_[cg];
      double* c = clearance ? clearance->data() : nullptr;
      if (g.hashed)
        find_pairs<true>(g, i, cg == ci, x, r, lo, skin, pairs, c);
      else
        find_pairs<false>(g, i, cg == ci, x, r, lo, skin, pairs, c);
    }
  }
  // The spheres listed with none and with no unlisted neighbour nearer than the larger clearance
  // so far (the 27 cells): searched wider to confirm it, else the skin.
  if (clearance)
    for (int i = 0; i < n; ++i)
      if ((*clearance)[i] > skin && !flies_free(i, x, r, lo, kClearSkins * skin)) (*clearance)[i] = skin;
  std::sort(pairs.begin(), pairs.end());
}

std::vector<std::pair<int, int>> brute_force_pairs(const std::vector<Vec3>& x,
                                                   const std::vector<double>& r, double skin) {
  std::vector<std::pair<int, int>> out;
  const int n = static_cast<int>(x.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double cut = r[i] + r[j] + skin;
      if ((x[j] - x[i]).squaredNorm() < cut * cut) out.emplace_back(i, j);
    }
  return out;
}

}  // namespace sim
