#pragma once
// Triangle meshes from files (STL, OBJ, ... anything assimp reads), scaled to metres.
#include <memory>
#include <string>

#include "sim/triangle_mesh.hpp"

namespace sim {
// `length_unit` is the size of one file unit in metres (1e-3 for a CAD export in mm).
// Throws UserError naming the file if it is missing, unreadable or holds no triangles, or,
// with `closed_solid`, if it has open edges (a body that must enclose a volume: a cutter,
// a clamp) or is wound inside out.
std::shared_ptr<TriangleMesh> load_mesh(const std::string& path, double length_unit, bool closed_solid = false);
}  // namespace sim
