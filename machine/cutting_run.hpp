#pragma once
// A cutting run on the bench (physics.md, "The cutting bench"): the stem, its stubble end held
// by the clamp on the carriage, is fed into the spinning cutter. Bullet runs the machine
// (motor, belt, cutter, carriage, sensor), the DEM the stem and its contact with the cutter's
// mesh, coupled by BenchCoupling. The recorded cutting force is the sensor's, as on the rig.
//
// Placement: the stem's axis is x, centred at the origin, its stubble end at -length/2. The
// cut plane is x = cut_position; the cutter's axis is +x when its flat face is toward the
// stubble, -x when its bevelled face is. The carriage feeds along +y; the stem meets the rim
// at `radial_angle` from the cutter's line of feed (0: head-on, at the rim point nearest the
// stem), starting `approach_gap` away.
#include <functional>
#include <memory>
#include <vector>

#include "machine/bench.hpp"
#include "sim/simulation.hpp"
#include "stem/specimen.hpp"

namespace machine {

struct CuttingSetup {
  stem::CylinderSpec geometry;
  stem::MaterialSpec materials;
  stem::BondSpec bond;
  sim::SolverSettings solver;
  BenchSpec bench;  // its cutter_centre, cutter_axis, feed_direction are set by the placement
  std::shared_ptr<sim::TriangleMesh> cutter_mesh;  // local frame: axis z, flat face at -z
  bool flat_face_to_stubble = true;
  double cut_position = -20e-3;     // m, x of the cut plane
  double clamp_length = 20e-3;      // m, of the stubble end in the fixture
  double radial_angle = 0;          // rad
  double approach_gap = 0.5e-3;     // m, rim to stem surface at the start
  double cutter_speed = 600;        // rpm at the start (the motor then holds what it can)
  double max_travel = 0;            // m, carriage travel to stop; 0 = diameter + gap + 2 mm
  double record_interval = 1e-4;    // s
};

struct CuttingSample {
  double time, travel, sensor_force, cutter_rpm, motor_torque, belt_force, carriage_speed, force_on_cutter;
  long intact_bonds;
};

struct CuttingResult {
  std::vector<CuttingSample> samples;
  double peak_force = 0;      // N, the sensor's largest reading
  double travel_at_peak = 0;  // m
  double min_cutter_rpm = 0;
  int substeps = 0;           // DEM steps per Bullet step
  double dem_dt = 0;          // s
  long initial_bonds = 0, broken_bonds = 0;
  int particles = 0;
};

// on_sample: called at each record (for progress lines); may be empty.
CuttingResult run_cutting(const CuttingSetup& setup, const std::function<void(const CuttingSample&)>& on_sample = {});

}  // namespace machine
