#pragma once
// The pieces a bonded specimen has broken into: spheres joined by intact bonds, directly or
// through others, share a label (union-find; the label is the piece's smallest sphere index).
#include <vector>

#include "sim/simulation.hpp"

namespace sim {

std::vector<int> bond_components(const Simulation& s);

}  // namespace sim
