#pragma once
// The circular cutter of the bench (docs/physics.md, "The cutting bench") as a closed triangle
// mesh: a disc about the local z axis, centred at the origin, its flat face at z = -t/2 and
// its other face at z = +t/2. The edge is ground on one side (single bevel: the flat face
// runs straight out to the tip, the bevel comes down from the other face) or on both (double
// bevel, tip at mid-thickness), with a land of `edge_land` at the tip; optional teeth cut a
// sawtooth of `tooth_depth` into the rim. A surface of revolution of the edge profile, so
// every edge of the mesh is shared by exactly two triangles.
#include <memory>

#include "sim/triangle_mesh.hpp"

namespace machine {

struct CutterSpec {
  double diameter = 0.400;        // m
  double thickness = 3e-3;        // m, of the body
  double bore_diameter = 30e-3;   // m, the arbor hole
  double bevel_angle = 25.0;      // degrees, between the bevel and the flat face
  bool double_bevel = false;
  double edge_land = 0.05e-3;     // m, thickness of the tip (a real edge is never a line)
  int teeth = 0;                  // 0 = a plain edge
  double tooth_depth = 0;         // m, radial, of each tooth's gullet
  double max_edge_length = 0.5e-3;  // m, of the rim's segments: the particle scale
  double face_growth = 2.0;       // width ratio of successive rings on the faces, from the edge in
  double fine_depth = 12e-3;      // m, how far in from the edge the faces have rings (the stem's reach)
};

// Throws sim::UserError naming the offending parameter when the spec is not a solid.
std::shared_ptr<sim::TriangleMesh> make_cutter_mesh(const CutterSpec& s);

// The bevel's radial width (m): where the bevel starts, measured in from the tip.
double bevel_width(const CutterSpec& s);

}  // namespace machine
