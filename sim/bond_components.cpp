#include "sim/bond_components.hpp"

#include <algorithm>

namespace sim {

std::vector<int> bond_components(const Simulation& s) {
  const int n = s.model.size();
  std::vector<int> parent(n);
  for (int p = 0; p < n; ++p) parent[p] = p;
  auto find = [&](int p) {
    while (parent[p] != p) p = parent[p] = parent[parent[p]];
    return p;
  };
  for (int k = 0; k < s.bond_model.size(); ++k)
    if (s.bonds.intact[k]) {
      const int a = find(s.bond_model.i[k]), b = find(s.bond_model.j[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<int> label(n);
  for (int p = 0; p < n; ++p) label[p] = find(p);
  return label;
}

}  // namespace sim
