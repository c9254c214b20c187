#pragma once
// The four virtual lab tests of the source study (docs/physics.md, "The five physical tests") share
// one shape: a specimen, fixtures, one fixture driven at a constant speed (the crosshead) whose
// load cell gives the F-x curve, the others holding the specimen. This header is that shared
// part: the setup of any test, the rig ready to step, the run loop, and its result.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/curve_csv.hpp"
#include "sim/simulation.hpp"
#include "stem/curve_analysis.hpp"
#include "stem/dogbone.hpp"
#include "stem/specimen.hpp"

namespace stem {

enum class LabTest { bending, compression, tension, shear };
const char* lab_test_name(LabTest t);  // "three_point_bending", ...

// The crosshead: how the driven fixture moves and when the run stops.
struct LoadingSpec {
  double speed = 0.2;                // m/s
  double ramp_time = 2e-4;           // s, smooth start (half cosine)
  double gap = 0;                    // m, between the driven fixture and the specimen at the start
  double max_displacement = 10e-3;   // m, stop here even without fracture
  double stop_drop_fraction = 0.3;   // stop once the force falls below this x peak after breaks
  double record_interval = 0;        // s between curve rows; 0 = 1/2000 of the run
  int snapshots = 20;                // particle snapshots over the run (0 = none)
};

// Three-point bending: the stem on two cylindrical supports `span` apart, a cylindrical
// indenter at mid-span (the load cell).
struct BendingFixture {
  double span = 80e-3;               // m, between the support axes
  double indenter_diameter = 10e-3;  // m
  double support_diameter = 10e-3;   // m
  // Optional: the indenter as a triangle mesh (axis along the mesh's y, centred at its
  // origin) instead of the analytic rod; contact then goes through FCL.
  std::shared_ptr<sim::TriangleMesh> indenter_mesh;
};

// (Radial compression, a segment between two flat plates, has no settings of its own.)

// Shear fracture: the stem lies on two steel support blocks with a slot between them; a
// hold-down block above each support keeps the stem from lifting; a flat-edged steel blade
// is driven down through the slot (the load cell).
// With `planes` = 1 the stem is held on one side only (a support and a hold-down block at -x),
// the blade passing the block's face: one plane shears (a guillotine), the free side is pushed
// away. The study does not say which its fixture was (docs/stem.md, "Shear fracture").
struct ShearFixture {
  double blade_thickness = 2e-3;   // m, along the stem axis
  double clearance = 0.1e-3;       // m, between the blade and each support block
  double block_length = 20e-3;     // m, of each support and hold-down block along the stem
  int planes = 2;                  // shear planes: 2 (a block each side of the blade) or 1
};

// Axial tension: the dog-bone's shoulders are held by grips (clamped particles); the right
// grip is driven along +x (the load cell), the left one holds.
struct TensionFixture {
  double grip_length = 1.0e-3;  // m of each shoulder the grip holds, from its end
};

struct LabSetup {
  LabTest kind = LabTest::bending;
  CylinderSpec geometry;  // the stem (bending, compression, shear)
  DogboneSpec dogbone;    // the tension specimen
  MaterialSpec materials;
  BondSpec bond;
  sim::SolverSettings solver;
  LoadingSpec test;
  BendingFixture bending;
  ShearFixture shear;
  TensionFixture tension;
  double reference_peak = 0;       // N, physical mean
  double reference_peak_sd = 0;    // N, physical standard deviation (0 = not published)
  double reference_modulus = 0;    // Pa, bending only
};

// The rig ready to step.
struct LabRig {
  std::unique_ptr<sim::Simulation> sim;
  SpecimenInfo specimen;
  sim::TimeStepReport time_step;
  sim::Vec3 direction = -sim::Vec3::UnitZ();  // unit vector of the crosshead motion
  int load_wall = -1, load_clamp = -1;        // the load cell: a wall or a clamp
  std::vector<int> reaction_walls, reaction_clamps;  // every other fixture
  std::string notes;  // what the builder wants the log to say (e.g. parameter transfer)
  // Crosshead travel along `direction` (m); force of the specimen against the crosshead (N,
  // positive resisting); the other fixtures' reaction along `direction` less the specimen's
  // weight along it (N): quasi-static equilibrium makes the two forces equal.
  double displacement() const;
  double force() const;
  double reaction() const;
  double weight_along() const;  // N, m g . direction
};

LabRig build_rig(const LabSetup& setup);

// For the rig builders: a rig holding a simulation with the setup's solver settings and the
// stem cylinder (setup.geometry) in it; and the crosshead's motion along `direction`.
LabRig start_stem_rig(const LabSetup& setup);
sim::PrescribedMotion crosshead_motion(const LabSetup& setup, const sim::Vec3& direction);

struct RunOptions {
  std::string output_dir;  // empty: write nothing
  std::string scenario_text;  // stored in the run file for provenance
  std::function<void(double fraction, double sim_time, const std::string& status)> progress;
  std::function<void(const std::string&)> log;
  const std::atomic<bool>* interrupt = nullptr;
};

struct LabResult {
  LabTest kind = LabTest::bending;
  CurveFeatures curve;
  double modulus = 0;        // Pa, bending only: apparent, from y = F S^3 / (48 E J)
  bool fractured = false;
  bool interrupted = false;
  std::int64_t steps = 0;
  std::int64_t rebuilds = 0;  // neighbour-list builds
  double dt = 0, sim_time = 0, wall_seconds = 0;
  sim::TimeStepReport time_step;
  SpecimenInfo specimen;
  int bonds_intact_end = 0;
  std::int64_t breaks = 0;
  double equilibrium_error = 0;  // rms(force - reaction) / mean force over the linear window
  std::vector<double> time, disp, force, reaction;
  std::string h5_path, csv_path;
};

// A lab run's curve.csv: time, displacement, force (the load cell), reaction_force (sim/curve_csv.hpp).
const std::vector<sim::CurveColumn>& lab_curve_columns();

// Runs the test to fracture (or max_displacement); with an output folder writes run.h5 (and
// its XDMF) and curve.csv there.
LabResult run_lab(const LabSetup& setup, const RunOptions& opt);

}  // namespace stem
