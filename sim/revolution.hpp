#pragma once
// Is a triangle mesh a surface of revolution (a profile swept round an axis in equal steps, as
// machine/cutter_mesh.cpp builds a cutter without teeth)? If so, a spin about that axis moves
// its surface by at most a small, fixed distance, whatever the angle: the neighbour lists need
// no rebuild for it (Wall::moved_since_build).
#include "sim/triangle_mesh.hpp"

namespace sim {

struct Revolution {
  bool is_revolution = false;
  int segments = 0;       // meridians round the axis
  double tolerance = 0;   // m: how far any spin about the axis moves the surface, at most
};

// Vertices are grouped into rings by (distance from the axis, height along it), to within
// 1e-6 of the mesh's size (a file's single-precision coordinates); a mesh is a surface of
// revolution when every off-axis ring has the same number n of vertices at equal angles 2 pi / n
// and every triangle spans at most one step. Each facet then lies within the sagitta
// rho (1 - cos(w / 2)) of the swept surface (w: the widest angle a triangle spans), and the spun
// mesh within twice that, plus the vertices' rounding, of the mesh. `axis`: a unit vector through
// the mesh origin.
Revolution revolution_about(const TriangleMesh& mesh, const Vec3& axis);

}  // namespace sim
