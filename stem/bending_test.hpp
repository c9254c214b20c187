#pragma once
// The three-point bending test (physics.md, "The five physical tests"): the stem on two
// cylindrical supports `span` apart, a cylindrical indenter driven down at mid-span.
// The indenter is the load cell; the run stops after fracture or at max_displacement.
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "sim/simulation.hpp"
#include "stem/curve_analysis.hpp"
#include "stem/specimen.hpp"

namespace stem {

struct BendingSpec {
  double span = 80e-3;               // m, between the support axes
  double indenter_diameter = 10e-3;  // m
  double support_diameter = 10e-3;   // m
  double speed = 0.2;                // m/s, indenter
  double ramp_time = 2e-4;           // s, smooth start of the indenter
  double gap = 0.02e-3;              // m, indenter above the stem at the start
  double max_displacement = 10e-3;   // m, stop here even without fracture
  double stop_drop_fraction = 0.3;   // stop once the force falls below this x peak after it
  double record_interval = 0;        // s between curve rows; 0 = 1/2000 of the run
  int snapshots = 20;                // particle snapshots over the run (0 = none)
  // Optional: the indenter as a triangle mesh (axis along the mesh's y, centred at its
  // origin) instead of the analytic rod; contact then goes through FCL.
  std::shared_ptr<sim::TriangleMesh> indenter_mesh;
};

struct BendingSetup {
  CylinderSpec geometry;
  MaterialSpec materials;
  BondSpec bond;
  sim::SolverSettings solver;
  BendingSpec test;
  double reference_peak = 115.67;     // N
  double reference_modulus = 6.46e9;  // Pa
};

struct RunOptions {
  std::string output_dir;  // empty: write nothing
  std::string scenario_text;  // stored in the run file for provenance
  std::function<void(double fraction, double sim_time, const std::string& status)> progress;
  std::function<void(const std::string&)> log;
  const std::atomic<bool>* interrupt = nullptr;
};

struct BendingResult {
  CurveFeatures curve;
  double modulus = 0;        // Pa, apparent, from y = F S^3 / (48 E J)
  bool fractured = false;
  bool interrupted = false;
  std::int64_t steps = 0;
  double dt = 0, sim_time = 0, wall_seconds = 0;
  sim::TimeStepReport time_step;
  SpecimenInfo specimen;
  int bonds_intact_end = 0;
  std::int64_t breaks = 0;
  double equilibrium_error = 0;  // rms(F_indenter - (F_supports - weight)) / mean F, linear window
  std::vector<double> time, disp, force, support_force;
  std::string h5_path, csv_path;
};

// The rig ready to step: the stem on its supports, the indenter above it.
struct BendingRig {
  std::unique_ptr<sim::Simulation> sim;
  int support_left = -1, support_right = -1, indenter = -1;  // wall indices
  SpecimenInfo specimen;
  sim::TimeStepReport time_step;
};
BendingRig build_bending_rig(const BendingSetup& setup);

BendingResult run_bending(const BendingSetup& setup, const RunOptions& opt);

// y = F S^3 / (48 E J), J = pi D^4 / 64  ->  E = slope S^3 / (48 J)
double apparent_modulus(double slope, double span, double diameter);
// The slope that a beam of modulus E would show: 48 E J / S^3 (N/m).
double beam_slope(double modulus, double span, double diameter);

}  // namespace stem
