#pragma once
// The DEM world: constant model data, mutable state, and the step as named stages
// (docs/engine.md). Knows nothing of stems or machines.
#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sim/bonds.hpp"
#include "sim/clamp.hpp"
#include "sim/material.hpp"
#include "sim/particles.hpp"
#include "sim/stages.hpp"
#include "sim/walls.hpp"

namespace sim {

struct SolverSettings {
  double dt = 0;               // s; 0 = computed by stable_time_step()
  double rayleigh_fraction = 0.2;  // of the Rayleigh step (EDEM advice for dense packings)
  double bond_fraction = 0.5;      // of sqrt(m / sum k) over a particle's bonds
  Vec3 gravity = Vec3(0, 0, -9.81);  // m/s^2
  double local_damping = 0;    // Cundall local (non-viscous) damping coefficient, 0..1
  double skin = 0;             // m; 0 = 0.2 x the largest particle radius
  int threads = 0;             // 0 = all cores
  double max_speed = 200;      // m/s; faster means the run blew up
  // Density scaling for quasi-static runs (docs/engine.md, "Density scaling"): every particle's
  // mass and moment of inertia times this factor, gravity still on the true mass. The stable
  // step grows by its square root; inertial forces grow by it, so a run that uses it must pass
  // the rate check. 1 = the true inertia.
  double mass_scaling = 1;
  int check_interval = 200;    // steps between blow-up checks
  // Pass by the bonds one rigid clamp holds (Simulation::held_bond_count): true. false
  // updates them too, to the same result bit for bit (tests/test_lab.cpp checks it).
  bool pass_by_held_bonds = true;
  // Coast through steps of free uniform motion (Simulation::coast; docs/engine.md, "Coasting")
  // where a caller asks for it: true. false steps them, to the same motion up to round-off.
  bool coast = true;
};

// Why the time step is what it is (printed by every run).
struct TimeStepReport {
  double rayleigh = 0, bond_translation = 0, bond_rotation = 0, chosen = 0;
  const char* limited_by = "";
};

// Each particle's own bond limits, s: sqrt(m / sum k) and sqrt(I / sum k_rot) over its bonds
// (and a compliant clamp's spring); 1e300 where it has none (docs/physics.md, "Stable time step").
struct ParticleStepLimits {
  std::vector<double> translation, rotation;
  double of(int p) const { return std::min(translation[p], rotation[p]); }
};

// What selective mass scaling did (Simulation::selective_mass_scaling; docs/engine.md).
struct SelectiveScalingReport {
  int listed = 0, scaled = 0;     // particles listed, and those whose mass it raised
  double target = 0;              // s, the smallest bond limit of the particles not listed
  double listed_limit = 0;        // s, the smallest bond limit of the listed ones before
  double max_factor = 1;          // the largest factor on a particle's mass and inertia
  double added_mass = 0;          // kg, the mass it added
  double total_mass = 0;          // kg, the whole model's true mass
  std::string describe() const;   // one line for a run log ("" when nothing was listed)
};

class Simulation {
 public:
  MaterialTable materials;
  ParticleModel model;
  ParticleState state;
  BondModel bond_model;
  BondState bonds;
  std::vector<Wall> walls;
  std::vector<Clamp> clamps;
  SolverSettings settings;

  std::int64_t step_count = 0;
  double time = 0;
  double dt = 0;
  std::vector<Vec3> external_force;  // N per particle, constant loads (empty = none)
  std::vector<BondBreakEvent> new_breaks;  // breaks of the last step, in bond order
  std::int64_t total_breaks = 0;
  std::int64_t rebuild_count = 0;  // neighbour-list builds so far (prepare's included)
  // A neighbour rebuild now, whatever the displacements (for benchmarks: its cost alone).
  void force_rebuild() { rebuild(); }

  // Selective mass scaling (docs/engine.md, "Selective mass scaling"): prepare() raises the
  // mass and moment of inertia of each listed particle whose own bond limit is below the
  // smallest limit of the particles not listed, to that limit, so that a few stiff joins (a
  // refined band's) do not set the stable step of the whole model (Abaqus's variable mass scaling
  // to a target increment; here the target is the rest of the model's own). Their weight stays
  // the true one; particles held by a clamp are left as they are. Empty: none.
  std::vector<int> selective_mass_scaling;
  const SelectiveScalingReport& selective_scaling_report() const { return selective_report_; }

  // Call once the particles, bonds and walls are in place.
  TimeStepReport prepare();
  // One step: kick and drift, walls, neighbours, forces (contacts, walls, bonds), then a
  // gather per particle with damping and the second kick.
  void step();
  // Coasting (sim/simulation_coast.cpp): whether the next `steps` steps may be taken as one
  // drift, x += v dt each, and the clamps and walls moved as stepping would: the model in free
  // uniform motion (every sphere at the clamps' velocity, no spin, no net force or torque, each
  // to kCoastTolerance skins of departure over the span) and no wall within reach of any sphere
  // meanwhile (its travel bound and the spheres' travel). coast() takes them if so (the
  // forces kept: a rigid drift does not change them) and returns whether it did. Off with
  // settings.coast = false.
  static constexpr double kCoastTolerance = 1e-9;
  bool can_coast(int steps) const;
  bool coast(int steps);
  std::int64_t coasted_steps = 0;  // steps coast() took so far
  int add_wall(Wall w);
  // Holds the clamp's particles (ParticleModel::fix) and drives them; call before prepare().
  int add_clamp(Clamp c);
  double kinetic_energy() const;
  // Bonds the bond stage passes by: both spheres in one rigid, rotation-locked clamp (set by
  // prepare(); their relative motion is zero, so they never leave their stress-free start).
  int held_bond_count() const { return held_bonds_; }
  int contact_count() const;  // particle-particle pairs in contact now
  double neighbour_skin() const { return scratch_.skin; }  // m, the Verlet skin prepare() chose

  // Stable-step estimate (docs/physics.md, "Stable time step").
  TimeStepReport stable_time_step() const;
  ParticleStepLimits particle_step_limits() const;
  // The true (unscaled) mass of particle p, kg: model.mass / settings.mass_scaling (and / its
  // selective factor) once prepare() has applied the scaling.
  double true_mass(int p) const { return weight_mass(p) * true_mass_factor_; }

 private:
  void rebuild();
  void zero_forces();
  void apply_mass_scaling();
  void apply_selective_mass_scaling();
  void mark_held_bonds();
  // the mass gravity acts on (before the global scaling's true_mass_factor_)
  double weight_mass(long p) const { return selective_factor_.empty() ? model.mass[p] : model.mass[p] / selective_factor_[p]; }
  void reset_force(long p) {
    state.f[p] = weight_mass(p) * weight_gravity_;
    if (!external_force.empty()) state.f[p] += external_force[p];
    state.t[p].setZero();
  }
  void check_blow_up(bool displaced = false);

  PairContacts contacts_;  // the pair list and its contact history (sim/stages.hpp)
  StepScratch scratch_;    // what one stage leaves for the next, and the rebuild's spares
  std::vector<std::uint8_t> bond_held_;  // per bond: 1 = passed by (mark_held_bonds)
  int held_bonds_ = 0;
  double true_mass_factor_ = 1;       // 1 / the mass scaling applied
  std::vector<double> selective_factor_;  // per particle, the selective scaling's factor (empty: none)
  SelectiveScalingReport selective_report_;
  Vec3 weight_gravity_ = Vec3::Zero();  // gravity x true_mass_factor_: the true weight from model.mass
};

}  // namespace sim
