// The clamps' stage of a step: their prescribed motion, the springs of a compliant clamp, and
// their load cells read back (sim/clamp.hpp).
#include "sim/stages.hpp"

namespace sim {

// The clamped particles move at the clamp's mid-step velocity (the drift then uses it).
void drive_clamps(std::vector<Clamp>& clamps, ParticleState& state, double time, double dt) {
  for (auto& c : clamps) {
    if (!c.external_motion) c.state.velocity = c.motion.factor(time + 0.5 * dt) * c.motion.velocity;
    c.state.displacement += c.state.velocity * dt;
    if (c.stiffness > 0) continue;  // compliant: pulled by its springs (clamp_springs)
    for (int p : c.particles) {
      state.v[p] = c.state.velocity;
      if (c.lock_rotation) state.w[p].setZero();
    }
  }
}

// Compliant clamps: each particle's spring-damper to its anchor, at the new positions; the
// velocities are the mid-step ones, as for the other incremental laws.
void clamp_springs(std::vector<Clamp>& clamps, ParticleState& state) {
  for (auto& c : clamps) {
    if (!(c.stiffness > 0)) continue;
    Vec3 sum = Vec3::Zero();
    for (size_t k = 0; k < c.particles.size(); ++k) {
      const int p = c.particles[k];
      const Vec3 f = c.spring[k] * (c.anchor[k] + c.state.displacement - state.x[p]) + c.damping[k] * (c.state.velocity - state.v[p]);
      state.f[p] += f;
      sum -= f;
    }
    c.state.force = sum;
  }
}

// Load cell: the force on the clamped particles less their own weight and external loads.
void read_clamps(const ParticleModel& model, const ParticleState& state, const Vec3& weight,
                 const std::vector<Vec3>& external_force, std::vector<Clamp>& clamps) {
  for (auto& c : clamps) {
    if (c.stiffness > 0) continue;  // its springs' reaction, from clamp_springs
    Vec3 sum = Vec3::Zero();
    for (int p : c.particles) {
      sum += state.f[p] - model.mass[p] * weight;
      if (!external_force.empty()) sum -= external_force[p];
    }
    c.state.force = sum;
  }
}

}  // namespace sim
