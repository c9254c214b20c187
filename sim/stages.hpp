#pragma once
// The stages of a step as functions of what they read and what they write (docs/engine.md,
// "Model and state"): the constant model (ParticleModel, BondModel, MaterialTable, a wall's or
// a clamp's configuration) by const reference, the state they change (ParticleState, the pair
// contacts, a wall's or clamp's state) and the scratch they fill for a later stage. Simulation
// owns all of it and calls them in order (sim/simulation.cpp); each is defined in the file of
// its stage (simulation_neighbours.cpp, simulation_contacts.cpp, simulation_clamps.cpp,
// simulation_integration.cpp; the bonds' in bond_kernel.cpp, sim/bonds.hpp).
#include <cstdint>
#include <utility>
#include <vector>

#include "sim/bonds.hpp"
#include "sim/clamp.hpp"
#include "sim/material.hpp"
#include "sim/neighbor_grid.hpp"
#include "sim/particles.hpp"
#include "sim/walls.hpp"

namespace sim {

// The particle pairs within the skin and their contact history: state, since the tangential
// springs carry over from step to step and across a rebuild (for the pairs that persist).
struct PairContacts {
  std::vector<std::pair<int, int>> pairs;  // (i, j), i < j, sorted
  std::vector<Vec3> hist;                  // each pair's tangential spring, m
  std::vector<Vec3> roll;                  // each pair's rolling spring torque on j, N m (empty
                                           // unless a pair resists rolling with a spring)
  std::vector<std::uint8_t> touch;         // 1 while the pair overlaps
  bool keeps_rolling = false;              // set from MaterialTable::any_rolling_spring()
  int touching() const;
};

// What one stage writes for a later one in the same step (per pair and per wall slot, so that
// no two threads add to one particle), the lookup tables the gather uses, and the neighbour
// search's spare storage, kept between rebuilds so that a warmed-up rebuild allocates nothing.
struct StepScratch {
  struct SlotOut { Vec3 f, t, wall_t; };
  std::vector<Vec3> pair_force_j, pair_torque_i, pair_torque_j;
  std::vector<int> pair_csr_start, pair_csr;      // each particle's pairs
  std::vector<std::vector<SlotOut>> slot_out;     // per wall, per slot
  NeighborGrid grid;
  std::vector<Vec3> x_at_build;                   // positions at the last neighbour build
  double skin = 0;                                // m
  // Per particle, at the last build (sim/neighbor_grid.hpp): a lower bound on its surface gap to
  // every particle it is not listed with, m (the skin, or kClearSkins skins for a sphere flying
  // free), and to every wall it is not a candidate of (infinite when it is every wall's).
  std::vector<double> clearance, wall_clearance;
  // spare storage of the last list and history, and the rebuild's own scratch
  std::vector<std::pair<int, int>> spare_pairs;
  std::vector<Vec3> spare_hist, spare_roll;
  std::vector<std::uint8_t> spare_touch;
  std::vector<int> csr_fill;
  std::vector<std::vector<WallContactSlot>> spare_slots;
  std::vector<char> wall_near;
};

// Neighbours (simulation_neighbours.cpp).
// Walls on their prescribed path, or on the velocity a coupled body set, to the end of the step.
void move_walls(std::vector<Wall>& walls, double time, double dt);
// The farthest any wall has moved since the last build (its travel bound, Wall::moved_since_build), m.
double walls_moved(const std::vector<Wall>& walls);
// How far particle p may have moved since the last build, m, with the walls moved by `wmax`,
// before the lists may miss a contact: half its clearance (two particles that each moved less
// than half their clearance cannot close a gap of the larger), and its wall clearance less the
// walls' travel. A pair listed at the build, or a wall's candidate, is computed every step.
inline double allowed_displacement(const StepScratch& scratch, long p, double wmax) {
  return std::min(0.5 * scratch.clearance[p], scratch.wall_clearance[p] - wmax);
}
// New pair and wall-candidate lists, carrying the history of what persists.
void rebuild_neighbours(const ParticleModel& model, const ParticleState& state, std::vector<Wall>& walls,
                        PairContacts& contacts, StepScratch& scratch);

// Contacts (simulation_contacts.cpp): Hertz-Mindlin with rolling friction.
void pair_contacts(const ParticleModel& model, const MaterialTable& materials, const ParticleState& state,
                   double dt, PairContacts& contacts, StepScratch& scratch);
// Adds each wall's forces to its particles (serially, in slot order) and sets the wall's load cell.
void wall_contacts(const ParticleModel& model, const MaterialTable& materials, std::vector<Wall>& walls,
                   double dt, ParticleState& state, StepScratch& scratch);

// Clamps (simulation_clamps.cpp).
void drive_clamps(std::vector<Clamp>& clamps, ParticleState& state, double time, double dt);
void clamp_springs(std::vector<Clamp>& clamps, ParticleState& state);
// Load cells of the rigid clamps: the force on their particles less their true weight and the
// external loads.
void read_clamps(const ParticleModel& model, const ParticleState& state, const Vec3& weight,
                 const std::vector<Vec3>& external_force, std::vector<Clamp>& clamps);

// Integration (simulation_integration.cpp): each particle's pair and bond results summed into
// its force and torque, local damping, and (kick) the second half kick.
void gather_and_kick(const ParticleModel& model, const BondModel& bond_model, const BondState& bonds,
                     const PairContacts& contacts, const StepScratch& scratch, double local_damping,
                     double dt, bool kick, ParticleState& state);

}  // namespace sim
