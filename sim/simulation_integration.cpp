// The integration stage of a step: each particle's forces gathered from its pairs, walls and
// bonds, and the velocity-Verlet kick; the blow-up check (docs/engine.md).
#include "sim/simulation.hpp"
#include "sim/stages.hpp"

#include <cmath>
#include <sstream>

#include "sim/parallel.hpp"

namespace sim {

void gather_and_kick(const ParticleModel& model, const BondModel& bond_model, const BondState& bonds,
                     const PairContacts& contacts, const StepScratch& scratch, double local_damping,
                     double dt, bool kick, ParticleState& state) {
  // One pass per particle: the pair and bond results of this step (written per pair and per
  // bond, so no two threads ever add to one particle), local damping, the second half kick.
  const int n = model.size();
  const double a = local_damping;
  const double h = 0.5 * dt;
  const bool bonded = !bond_model.csr_start.empty();
  const auto& csr_start = scratch.pair_csr_start;
  const auto& csr = scratch.pair_csr;
  parallel_for(n, [&](long p) {
    Vec3 f = state.f[p], t = state.t[p];
    for (int q = csr_start[p]; q < csr_start[p + 1]; ++q) {
      const int k = csr[q];
      if (!contacts.touch[k]) continue;
      if (contacts.pairs[k].second == p) { f += scratch.pair_force_j[k]; t += scratch.pair_torque_j[k]; }
      else { f -= scratch.pair_force_j[k]; t += scratch.pair_torque_i[k]; }
    }
    if (bonded)
      // A broken bond's outputs are zero (the kernel zeroes them as it breaks; a bond a grip
      // holds never had any), so no test of intact[] is needed: one sequential stream, the side
      // in the sign.
      for (int q = bond_model.csr_start[p]; q < bond_model.csr_start[p + 1]; ++q) {
        const int c = bond_model.csr_bond[q];
        if (c < 0) { bonds.force_j.add_to(~c, f); bonds.torque_j.add_to(~c, t); }
        else { bonds.force_j.subtract_from(c, f); bonds.torque_i.add_to(c, t); }
      }
    if (kick && a > 0 && model.inv_mass[p] > 0) {  // (clamped particles: no damping)
      // Cundall local damping: F_d = -alpha |F| sign(v), per component (Potyondy & Cundall
      // 2004, eq. 1); it removes kinetic energy without touching the static equilibrium.
      for (int d = 0; d < 3; ++d) {
        const double v = state.v[p][d], w = state.w[p][d];
        f[d] -= a * std::abs(f[d]) * (v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0);
        t[d] -= a * std::abs(t[d]) * (w > 0 ? 1.0 : w < 0 ? -1.0 : 0.0);
      }
    }
    state.f[p] = f;
    state.t[p] = t;
    if (kick) {
      state.v[p] += h * model.inv_mass[p] * f;
      state.w[p] += h * model.inv_inertia[p] * t;
    }
  });
}

void Simulation::check_blow_up(bool displaced) {
  const int n = model.size();
  double vmax = 0;
  bool bad = false;
  for (int p = 0; p < n; ++p) {
    const double v2 = state.v[p].squaredNorm();
    if (!std::isfinite(v2) || !state.x[p].allFinite()) { bad = true; break; }
    vmax = std::max(vmax, v2);
  }
  vmax = std::sqrt(vmax);
  if (bad || displaced || vmax > settings.max_speed) {
    std::ostringstream m;
    m << "the run blew up at step " << step_count << " (t = " << time << " s): ";
    if (bad) m << "a particle position or velocity is NaN/inf";
    else if (displaced) m << "a particle moved more than 1000 neighbour skins since the last neighbour search";
    else m << "a particle moves at " << vmax << " m/s (limit solver.max_speed = " << settings.max_speed << " m/s)";
    m << ". Likely cause: the time step (" << dt << " s) is too large for the stiffest bond or "
      << "contact (lower solver.time_step or the safety fractions), or particles overlap at the start.";
    throw UserError(m.str());
  }
}

}  // namespace sim
