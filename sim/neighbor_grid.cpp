#include "sim/neighbor_grid.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

void NeighborGrid::build(const std::vector<Vec3>& x, const std::vector<double>& r, double skin,
                         std::vector<std::pair<int, int>>& pairs) {
  pairs.clear();
  const int n = static_cast<int>(x.size());
  if (n == 0) return;
  double rmax = 0;
  Vec3 lo = x[0], hi = x[0];
  for (int i = 0; i < n; ++i) {
    rmax = std::max(rmax, r[i]);
    lo = lo.cwiseMin(x[i]);
    hi = hi.cwiseMax(x[i]);
  }
  // A cell of edge >= the largest interaction distance: neighbours are in the 27 cells around.
  const double h = 2 * rmax + skin;
  // Cell edge per axis: at least h, and coarse enough that no axis has more than 1024 cells.
  // Coarser still if the box is huge for its particle count (a run that blows up scatters
  // its spheres): never more than ~4 cells per particle, so memory stays O(N).
  int dims[3];
  double edge[3];
  for (int d = 0; d < 3; ++d) {
    if (!std::isfinite(lo[d]) || !std::isfinite(hi[d])) throw UserError("neighbour grid: a particle position is not finite");
    edge[d] = std::max(h, (hi[d] - lo[d]) / 1000.0);
  }
  const double max_cells = std::max(64.0, 4.0 * n);
  for (;;) {
    double cells = 1;
    for (int d = 0; d < 3; ++d) {
      dims[d] = static_cast<int>((hi[d] - lo[d]) / edge[d]) + 1;
      cells *= dims[d];
    }
    if (cells <= max_cells) break;
    for (double& e : edge) e *= 1.5;
  }
  const long ncell = static_cast<long>(dims[0]) * dims[1] * dims[2];
  cell_of_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  auto coord = [&](const Vec3& p, int d) {
    return std::min(dims[d] - 1, static_cast<int>((p[d] - lo[d]) / edge[d]));
  };
  for (int i = 0; i < n; ++i) {
    const long c = (static_cast<long>(coord(x[i], 2)) * dims[1] + coord(x[i], 1)) * dims[0] +
                   coord(x[i], 0);
    cell_of_[i] = static_cast<int>(c);
    ++cell_start_[c + 1];
  }
  for (long c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  std::vector<int>& fill = fill_;
  fill.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) cell_items_[fill[cell_of_[i]]++] = i;  // ascending i per cell

  for (int i = 0; i < n; ++i) {
    const int cx = coord(x[i], 0), cy = coord(x[i], 1), cz = coord(x[i], 2);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= dims[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= dims[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = cx + dx;
          if (xx < 0 || xx >= dims[0]) continue;
          const long c = (static_cast<long>(z) * dims[1] + y) * dims[0] + xx;
          for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
            const int j = cell_items_[k];
            if (j <= i) continue;
            const double cut = r[i] + r[j] + skin;
            if ((x[j] - x[i]).squaredNorm() < cut * cut) pairs.emplace_back(i, j);
          }
        }
      }
    }
  }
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
