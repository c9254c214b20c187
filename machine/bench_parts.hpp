#pragma once
// The bench's parts as meshes (frame, guide rails, carriage, clamp, pulleys, belt), as a user
// would export them from CAD: closed solids in the bench's frame, at their positions at t = 0.
// The bench's frame is the cutting run's world frame (machine/cutting_run.hpp): stem along x,
// feed along +y, z up. Each part rides with one body: the frame (static), the carriage (it
// translates), the cutter's shaft or the motor's (they turn). Their meshes give the bodies'
// mass properties (the carriage's mass, the pulleys' inertia) and what ParaView shows.
#include <memory>
#include <string>
#include <vector>

#include "sim/triangle_mesh.hpp"

namespace machine {

enum class Rides { frame, carriage, cutter, motor };

struct BenchPart {
  std::string name;
  Rides rides = Rides::frame;
  std::shared_ptr<sim::TriangleMesh> mesh;  // bench frame, m
};

// The parts a bench has, with the body each rides: frame, rail_left, rail_right, carriage,
// clamp, driven_pulley (on the cutter's shaft, with the shaft), driver_pulley (on the motor's),
// belt. The belt is drawn where it runs; it rides with the frame.
const std::vector<std::pair<std::string, Rides>>& bench_part_roles();

// Where the generated parts go (m, bench frame).
struct BenchLayout {
  sim::Vec3 cutter_centre = sim::Vec3(-0.02, 0.2035, 0);  // the default cutting placement
  double stem_end = -0.05;          // x of the stubble end
  double clamp_length = 0.02;
  double stem_diameter = 0.006;
  double driven_diameter = 0.2, driver_diameter = 0.08;
  double centre_distance = 0.35;    // between the pulleys, along +y
  double pulley_offset = 0.08;      // along the shaft (+x) from the cutter's centre plane
};

// Generates the parts (each a closed solid); for `stemcut mesh bench`.
std::vector<BenchPart> make_bench_parts(const BenchLayout& layout);

}  // namespace machine
