#pragma once
// A cutting run on the bench (docs/physics.md, "The cutting bench"): the stem, its stubble end held
// by the clamp on the carriage, is fed into the spinning cutter. Bullet runs the machine
// (motor, belt, cutter, carriage, sensor), the DEM the stem and its contact with the cutter's
// mesh, coupled by BenchCoupling. The recorded cutting force is the sensor's, as on the rig.
//
// Placement: the stem's axis is x, centred at the origin, its stubble end at -length/2. The
// cut plane is x = cut_position; the cutter's axis is +x when its flat face is toward the
// stubble, -x when its bevelled face is. The carriage feeds along +y; the stem meets the rim
// at `radial_angle` from the cutter's line of feed (0: head-on), the rim starting `approach_gap`
// from the stem's surface at every angle.
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "machine/bench.hpp"
#include "machine/bench_parts.hpp"
#include "sim/h5_output.hpp"
#include "sim/simulation.hpp"
#include "stem/section_quality.hpp"
#include "stem/specimen.hpp"

namespace machine {

struct CuttingSetup {
  stem::CylinderSpec geometry;
  stem::MaterialSpec materials;
  stem::BondSpec bond;
  sim::SolverSettings solver;
  BenchSpec bench;  // its cutter_centre, cutter_axis, feed_direction are set by the placement
  std::shared_ptr<sim::TriangleMesh> cutter_mesh;  // local frame: axis z, flat face at -z
  // The bench's parts (machine/bench_parts.hpp), any of them, in the bench frame. Unless the
  // values below are given, the bodies' mass properties come from the meshes at the steel's
  // density: the cutter's mass and inertia from its mesh and the driven pulley's (with the
  // shaft), the carriage's mass from the carriage's and the clamp's, and the driver pulley's
  // inertia is added to the motor rotor's.
  std::vector<BenchPart> parts;
  bool cutter_mass_given = false, cutter_inertia_given = false, carriage_mass_given = false;
  bool flat_face_to_stubble = true;
  double cut_position = -20e-3;     // m, x of the cut plane
  double clamp_length = 20e-3;      // m, of the stubble end in the fixture
  double top_clamp_length = 0;      // m, of the free end's tip also held by the fixture (0: the free end is free)
  double clamp_stiffness = 0;       // N/m per clamped sphere of geometry.particle_radius, a band's by held volume (machine/fixture_clamp.hpp); 0: rigid
  bool clamp_surface_only = false;   // the jaws hold the outer ring of spheres only (the bark), the core rides on its bonds
  bool clamp_locks_rotation = true;  // a rigid clamp also holds its spheres' spin (sim/clamp.hpp)
  double radial_angle = 0;          // rad, where on the rim the stem meets the cutter (0: head-on, the rim point on the line of feed)
  double tilt = 0;                  // rad, of the cutter's axis from the stem's axis, about the feed direction
  double approach_gap = 0.5e-3;     // m, rim to stem surface at the start
  double cutter_speed = 600;        // rpm at the start (the motor then holds what it can)
  double max_travel = 0;            // m, carriage travel to stop; 0 = diameter + gap + 2 mm
  double travel_after_separation = -1;  // m: stop this far past full separation; < 0: run to max_travel
  // [rate_of_loading]: the bonds' strengths rise with the loading rate (sim::BondModel::rate_*;
  // docs/physics.md, "Rate of loading"). A cut runs in the rig's own time, so its bonds' load
  // times are physical; the lab tests, simulated faster than their rigs, are the reference (g = 1).
  double rate_sensitivity = 0;      // beta, per decade; 0: off
  double rate_reference_time = 0;   // s
  double rate_max_factor = 1;
  double record_interval = 1e-4;    // s
  double snapshot_interval = 5e-4;  // s, of the HDF5 snapshots
};

// Where the cutter sits: its centre and spin axis (world), for a stem along x centred at the
// origin, fed along +y. The radius at `radial_angle` round the disc from the line of feed passes
// through the stem's axis (in the cut plane), and its rim point, the rim's nearest to the axis,
// lies `approach_gap` from the stem's surface. With the setup's cutter mesh, no vertex of the
// blade along the stem is nearer its surface than `approach_gap` either: where one would be (a
// tilted blade at a radial angle), the cutter is moved back along the same radius until none is.
struct CutterPlacement {
  sim::Vec3 centre, axis;
  sim::Vec3 contact_point;  // that rim point
};
CutterPlacement place_cutter(const CuttingSetup& setup, double cutter_radius);

struct CuttingSample {
  double time, travel, sensor_force, cutter_rpm, motor_torque, belt_force, carriage_speed;
  double force_on_cutter;  // N, the stem's push on the cutter against the feed (DEM, averaged over the Bullet step)
  double clamp_force;      // N, the stem's pull on the clamp against the feed (DEM): what the carriage carries
  long intact_bonds;
};

struct CuttingResult {
  std::vector<CuttingSample> samples;
  double peak_force = 0;      // N, the sensor's largest reading
  double travel_at_peak = 0;  // m
  double peak_clamp_force = 0;  // N, the largest stem-on-clamp force (averaged over a Bullet step)
  double first_contact_time = -1, separation_time = -1;  // s; -1: not reached
  double travel_at_separation = -1;                      // m
  double wall_to_separation = -1;  // s of wall time from first contact to full separation
  double min_cutter_rpm = 0;
  int substeps = 0;           // DEM steps per Bullet step
  double dem_dt = 0;          // s
  long dem_steps_coasted = 0;  // DEM steps taken as one drift (the stem in free flight: sim::Simulation::coast)
  sim::SelectiveScalingReport selective_scaling;  // the band's joins (sim::Simulation::selective_mass_scaling)
  long dem_steps = 0, rebuilds = 0;  // DEM steps, neighbour-list builds
  long initial_bonds = 0, broken_bonds = 0;
  // broken bonds whose midpoint, as it broke, lay within kAtBladeMargin of the blade's faces
  // (|distance to the blade's mid-plane| <= half thickness + margin): "severed at the blade"
  long breaks_at_blade = 0;
  // m: the depth below the edge's tip (toward the stubble) within which 90 % of the broken bonds
  // lay as they broke; NaN when none broke. Unlike breaks_at_blade it does not depend on how much
  // of the blade's body lies below its tip (1 mm of margin below the tip with the flat face to the
  // stubble, 4 mm with the bevel to it: docs/machine.md, "The cutter's own geometry").
  double break_depth_below_tip_p90 = NAN;
  double edge_tip_height = 0;  // m: the edge's tip from the blade's mid-plane, + toward the free end
  int particles = 0;
  int clamped = 0;  // spheres the clamp holds
  double cutter_mass = 0, cutter_inertia = 0, carriage_mass = 0, rotor_inertia = 0;  // as used: kg, kg m^2
  int particles_inside_cutter = 0;  // at the end: sphere centres inside the cutter's solid (should be 0)
  bool interrupted = false;
  // the two faces of the cut (stem/section_quality.hpp), from the bonds and pieces at the end
  stem::FaceQuality stubble_face, free_face;
};

// The margin round the blade's faces within which a break counts as at the blade: a coarse
// sphere's diameter (issue 14's criterion; scripts/cut_breaks.py and tests/check_output.py count with
// the same 1 mm from run.h5's break table).
constexpr double kAtBladeMargin = 1e-3;  // m

// The curve's columns (CSV and HDF5), with their units.
// The cut's curve (run.h5's curve and curve.csv): these columns, a row per record.
const std::vector<sim::CurveColumn>& cutting_curve_columns();
std::vector<double> cutting_curve_row(const CuttingSample& c);

struct CuttingHooks {
  std::function<void(const CuttingSample&)> on_sample;  // at each record (progress lines)
  std::function<void(const std::string&)> on_note;      // once the stem is built: its refined band, if any
  sim::H5Output* out = nullptr;                         // curve, bond breaks, snapshots
  const std::atomic<bool>* interrupt = nullptr;         // stops the run at the next Bullet step
};

// The set-up's geometry against the blade: bond values given, the clamps clear of the cut plane,
// the jaws short of the blade's path (a lever > 0), a refined band holding that path two band
// layers inside its ends. Throws sim::UserError; run_cutting calls it first, and a caller may
// call it before opening any output.
void check_cutting_setup(const CuttingSetup& S);

CuttingResult run_cutting(const CuttingSetup& setup, const CuttingHooks& hooks = {});

}  // namespace machine
