#pragma once
// Volume, centroid and inertia of a closed triangle mesh at unit density, from the signed
// tetrahedra it makes with the origin (Tonon, "Explicit exact formulas for the 3-D tetrahedron
// inertia tensor in terms of its vertex coordinates", J. Math. Stat. 1, 2004): for a tetrahedron
// (0, a, b, c) of signed volume V = a . (b x c) / 6,
//   integral of x x^T dV = V / 20 (a a^T + b b^T + c c^T + s s^T),  s = a + b + c,
// and the inertia about the centroid is I = tr(C) 1 - C with C = integral - V g g^T.
#include "sim/triangle_mesh.hpp"

namespace sim {

struct MassProperties {
  double volume = 0;                 // m^3 (positive for an outward-wound solid)
  Vec3 centroid = Vec3::Zero();      // m, mesh frame
  Mat3 inertia = Mat3::Zero();       // about the centroid, per unit density: m^5 (times kg/m^3 -> kg m^2)
};
MassProperties mass_properties(const TriangleMesh& mesh);

}  // namespace sim
