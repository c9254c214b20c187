#pragma once
// A clamp (a grip of a testing machine): a set of particles held on a prescribed path.
// Rigid (stiffness 0, the default): clamped particles keep their mass for the contact laws but
// the integrator never accelerates them; their velocity is the clamp's. The load cell reads
// what the rest of the specimen exerts on the clamped particles (the bonds and contacts that
// cross its boundary; forces between two clamped particles cancel in the sum).
// Compliant (stiffness > 0): jaws with pads, as a Winkler foundation. Each clamped particle is
// tied to its anchor (its start position, moved with the clamp) by a spring-damper,
//   F = k_p (x_anchor - x) + c_p (v_clamp - v),  k_p = stiffness s_p,  c_p = 2 zeta sqrt(k_p m),
// and is otherwise free; the load cell reads minus the sum of these forces. s_p is the
// particle's share (spring_share; 1 when not given): a pad of a stiffness per unit of held
// volume gives each particle the volume it stands for, so that a finer packing in the jaws
// (more, smaller particles) does not make the pads stiffer. The load then
// passes into the jaws along the whole clamped length instead of all at the jaws' edge, where
// a rigid clamp makes the lattice's weakest section.
#include <string>
#include <vector>

#include "sim/walls.hpp"

namespace sim {

// What a clamp does while the run steps, apart from its configuration (docs/engine.md,
// "Model and state").
struct ClampState {
  Vec3 velocity = Vec3::Zero();      // m/s, in the last step
  Vec3 displacement = Vec3::Zero();  // m, since the start
  Vec3 force = Vec3::Zero();         // N, on the clamp from the specimen, last step
};

struct Clamp {
  // configuration: set by a builder (and add_clamp), constant while stepping
  std::string name;
  std::vector<int> particles;  // indices
  PrescribedMotion motion;     // translation only (motion.angular must be zero)
  bool external_motion = false;  // velocity set from outside each step (a coupled body of machine/)
  double stiffness = 0;              // N/m per particle of share 1; 0: rigid
  std::vector<double> spring_share;  // compliant: each particle's spring over `stiffness` (> 0; empty: 1 each)
  // Rigid clamps: hold the particles' rotation too (true), or let them turn on their bonds
  // (false). A lattice sphere's spin is not the material's: a jaw grips the stem, not the spin
  // of each sphere, and locking it bends the bonds of the first free layer.
  bool lock_rotation = true;
  double damping_ratio = 1.0;        // of each particle's spring (compliant clamps only)
  std::vector<Vec3> anchor;          // compliant: the particles' start positions (set by add_clamp)
  std::vector<double> spring;        // compliant: each particle's k_p, N/m (set by add_clamp)
  std::vector<double> damping;       // compliant: each spring's c_p = 2 zeta sqrt(k_p m), N s/m (set by add_clamp)

  ClampState state;
};

}  // namespace sim
