// The simulation's set-up (walls, clamps, the stable time step, mass scaling) and its step: the
// stages in their order. Each stage is in a file of its own: simulation_neighbours.cpp,
// simulation_contacts.cpp, sim/bond_kernel.cpp (bonds), simulation_clamps.cpp,
// simulation_integration.cpp.
#include "sim/simulation.hpp"

#include <omp.h>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/hertz_mindlin.hpp"
#include "sim/parallel.hpp"

namespace sim {

int Simulation::add_wall(Wall w) {
  walls.push_back(std::move(w));
  return static_cast<int>(walls.size()) - 1;
}

int Simulation::add_clamp(Clamp c) {
  if (c.motion.angular.squaredNorm() > 0) throw UserError("clamp '" + c.name + "': only translation is supported");
  if (c.particles.empty()) throw UserError("clamp '" + c.name + "' holds no particle");
  if (!(c.stiffness >= 0) || !(c.damping_ratio >= 0))
    throw UserError("clamp '" + c.name + "': stiffness and damping ratio must be >= 0");
  if (!c.spring_share.empty() && c.spring_share.size() != c.particles.size())
    throw UserError("clamp '" + c.name + "': " + std::to_string(c.spring_share.size()) + " spring shares for " +
                    std::to_string(c.particles.size()) + " particles");
  for (double share : c.spring_share)
    if (!(share > 0 && std::isfinite(share))) throw UserError("clamp '" + c.name + "': a spring share must be > 0 and finite");
  c.anchor.clear();
  c.spring.clear();
  c.damping.clear();
  for (size_t k = 0; k < c.particles.size(); ++k) {
    const int p = c.particles[k];
    if (p < 0 || p >= model.size()) throw UserError("clamp '" + c.name + "': particle index out of range");
    if (c.stiffness > 0) {
      const double kp = c.stiffness * (c.spring_share.empty() ? 1.0 : c.spring_share[k]);
      c.anchor.push_back(state.x[p]);
      c.spring.push_back(kp);
      c.damping.push_back(2 * c.damping_ratio * std::sqrt(kp * model.mass[p]));
    } else if (c.lock_rotation) {
      model.fix(p);
    } else {
      model.fix_translation(p);
    }
  }
  clamps.push_back(std::move(c));
  return static_cast<int>(clamps.size()) - 1;
}

ParticleStepLimits Simulation::particle_step_limits() const {
  // Bond limits: sqrt(m / sum k) translational (k_n A, k_s A) and sqrt(I_p / sum k_rot)
  // rotational (k_n I, k_s J, and the shear spring's lever arm k_s A (L/2)^2).
  const int n = model.size();
  std::vector<double> kt(n, 0.0), kr(n, 0.0);
  for (int b = 0; b < bond_model.size(); ++b) {
    const int i = bond_model.i[b], j = bond_model.j[b];
    const double A = bond_model.area(b);
    const double half = 0.5 * (state.x[j] - state.x[i]).norm();
    const double k_lin = (bond_model.kn[b] + bond_model.ks[b]) * A;
    const double k_rot = bond_model.kn[b] * bond_model.inertia(b) +
                         bond_model.ks[b] * bond_model.polar(b) +
                         bond_model.ks[b] * A * half * half;
    kt[i] += k_lin; kt[j] += k_lin;
    kr[i] += k_rot; kr[j] += k_rot;
  }
  for (const auto& c : clamps)  // a compliant clamp's springs stiffen its particles
    for (size_t k = 0; k < c.spring.size(); ++k) kt[c.particles[k]] += c.spring[k];
  ParticleStepLimits l;
  l.translation.assign(n, 1e300);
  l.rotation.assign(n, 1e300);
  for (int p = 0; p < n; ++p) {
    if (kt[p] > 0) l.translation[p] = std::sqrt(model.mass[p] / kt[p]);
    if (kr[p] > 0) l.rotation[p] = std::sqrt(model.inertia[p] / kr[p]);
  }
  return l;
}

TimeStepReport Simulation::stable_time_step() const {
  TimeStepReport r;
  r.rayleigh = r.bond_translation = r.bond_rotation = 1e300;
  const int n = model.size();
  // Rayleigh step for Hertz contact: pi R sqrt(rho / G) / (0.1631 nu + 0.8766)
  for (int p = 0; p < n; ++p) {
    const Material& m = materials[model.material[p]];
    const double rho = model.mass[p] / (4.0 / 3.0 * kPi * std::pow(model.radius[p], 3));
    const double tr = kPi * model.radius[p] * std::sqrt(rho / m.shear_modulus()) /
                      (0.1631 * m.poisson + 0.8766);
    r.rayleigh = std::min(r.rayleigh, tr);
  }
  const ParticleStepLimits l = particle_step_limits();
  for (int p = 0; p < n; ++p) {
    r.bond_translation = std::min(r.bond_translation, l.translation[p]);
    r.bond_rotation = std::min(r.bond_rotation, l.rotation[p]);
  }
  const double a = settings.rayleigh_fraction * r.rayleigh;
  const double b = settings.bond_fraction * std::min(r.bond_translation, r.bond_rotation);
  r.chosen = std::min(a, b);
  r.limited_by = a <= b ? "Rayleigh (Hertz contact)"
                        : (r.bond_translation <= r.bond_rotation ? "bond (translation)"
                                                                 : "bond (rotation)");
  return r;
}

// Density scaling (docs/engine.md, "Density scaling"): m and I times s for every particle, once;
// the bonds' and the compliant clamps' dampers keep their ratios (c = 2 zeta sqrt(k m) grows
// by sqrt(s); the contacts' follow from the masses at each step); gravity acts on the true mass.
void Simulation::apply_mass_scaling() {
  const double s = settings.mass_scaling;
  if (!(s >= 1) || !std::isfinite(s))
    throw UserError("solver.mass_scaling must be a finite number >= 1 (got " + std::to_string(s) + ")");
  if (s != 1 && true_mass_factor_ == 1) {
    for (int p = 0; p < model.size(); ++p) {
      model.mass[p] *= s;
      model.inertia[p] *= s;
      model.inv_mass[p] /= s;  // a held particle's 0 stays 0
      model.inv_inertia[p] /= s;
    }
    const double root = std::sqrt(s);
    for (auto& c : clamps)
      for (double& d : c.damping) d *= root;
    for (auto* c : {&bond_model.c_n, &bond_model.c_t, &bond_model.c_tw, &bond_model.c_b})
      for (float& d : *c) d = static_cast<float>(d * root);
    true_mass_factor_ = 1 / s;
  }
  weight_gravity_ = settings.gravity * true_mass_factor_;
}

// A bond whose two spheres one rigid clamp holds with their rotation locked: every step both
// get the clamp's velocity and zero spin (drive_clamps), so the bond's relative velocity and
// spin are exactly zero and its incremental forces never leave zero; its stiffness still
// counts in the stable step. Passing it by saves its update (the dog-bone's grips hold over
// a quarter of its bonds) and changes no result by a bit. Only a bond at rest is passed by (one
// that carries a force from earlier steps, before a clamp was added, is not).
void Simulation::mark_held_bonds() {
  const int nb = bond_model.size();
  std::vector<int> clamp_of(model.size(), -1);
  for (size_t c = 0; c < clamps.size(); ++c) {
    if (clamps[c].stiffness > 0 || !clamps[c].lock_rotation) continue;
    for (int p : clamps[c].particles) clamp_of[p] = static_cast<int>(c);
  }
  bond_held_.assign(nb, 0);
  held_bonds_ = 0;
  if (!settings.pass_by_held_bonds) return;
  for (int b = 0; b < nb; ++b) {
    const int ci = clamp_of[bond_model.i[b]];
    if (ci < 0 || ci != clamp_of[bond_model.j[b]] || !bonds.intact[b]) continue;
    if (bonds.fn[b] != 0 || bonds.mn[b] != 0 || bonds.ft[b].squaredNorm() != 0 || bonds.mt[b].squaredNorm() != 0) continue;
    bond_held_[b] = 1;
    ++held_bonds_;
    bonds.force_j.set_zero(b);
    bonds.torque_i.set_zero(b);
    bonds.torque_j.set_zero(b);
  }
}

TimeStepReport Simulation::prepare() {
  materials.finalize();
  contacts_.keeps_rolling = materials.any_rolling_spring();
  apply_mass_scaling();
  // Every material pair that can touch must have coefficients: the particles' materials among
  // themselves and with every wall's.
  {
    std::vector<char> used(materials.size(), 0);
    for (int m : model.material) {
      if (m < 0 || m >= materials.size()) materials.require_pair(m, m);  // names the bad index
      used[m] = 1;
    }
    for (int a = 0; a < materials.size(); ++a) {
      if (!used[a]) continue;
      for (int b = a; b < materials.size(); ++b)
        if (used[b]) materials.require_pair(a, b);
      for (const Wall& w : walls) materials.require_pair(a, w.material);
    }
  }
  // threads = 0 means the process default (OMP_NUM_THREADS, else all cores), also after an
  // earlier simulation in this process asked for another count
  static const int default_threads = omp_get_max_threads();
  omp_set_num_threads(settings.threads > 0 ? settings.threads : default_threads);
  const int n = model.size();
  if (static_cast<int>(state.x.size()) != n) throw UserError("particle state and model differ in size");
  state.f.assign(n, Vec3::Zero());
  state.t.assign(n, Vec3::Zero());
  if (bonds.intact.size() != static_cast<size_t>(bond_model.size())) bonds.init(bond_model, state);
  if (bond_model.csr_start.empty()) bond_model.build_csr(n);
  mark_held_bonds();
  apply_selective_mass_scaling();
  TimeStepReport r = stable_time_step();
  if (settings.dt > 0) {
    r.chosen = settings.dt;
    r.limited_by = "set by the scenario";
  }
  dt = r.chosen;
  if (!(dt > 0) || !std::isfinite(dt)) throw UserError("no valid time step could be formed");
  double rmax = 0;
  for (double rr : model.radius) rmax = std::max(rmax, rr);
  scratch_.skin = settings.skin > 0 ? settings.skin : 0.2 * rmax;
  rebuild();
  // Forces at t = 0, so that the first half kick uses them.
  zero_forces();
  pair_contacts(model, materials, state, dt, contacts_, scratch_);
  wall_contacts(model, materials, walls, dt, state, scratch_);
  clamp_springs(clamps, state);
  // bonds start stress-free: zero
  gather_and_kick(model, bond_model, bonds, contacts_, scratch_, settings.local_damping, dt, false, state);
  read_clamps(model, state, weight_gravity_, external_force, clamps);
  return r;
}

void Simulation::step() {
  const int n = model.size();
  const double h = 0.5 * dt;
  drive_clamps(clamps, state, time, dt);
  // Stage 1: walls move (prescribed or set by a coupled body); first half kick and drift
  // (velocity Verlet); the forces, once used, restart from gravity and the external loads; and
  // how far each sphere moved since the last build, against how far it may (allowed_displacement).
  move_walls(walls, time, dt);
  const double wmax = walls_moved(walls);
  const auto [d2max, over] = parallel_max2(n, [&](long p) {
    state.v[p] += h * model.inv_mass[p] * state.f[p];
    state.w[p] += h * model.inv_inertia[p] * state.t[p];
    state.x[p] += dt * state.v[p];
    reset_force(p);
    const double d2 = (state.x[p] - scratch_.x_at_build[p]).squaredNorm();
    const double allowed = allowed_displacement(scratch_, p, wmax);
    return std::pair<double, double>{d2, allowed > 0 && d2 < allowed * allowed ? 0.0 : 1.0};
  });
  // Stage 2: neighbours if needed. A sphere that moved more than 1000 skins since the last
  // neighbour build (d^2 > 1e6 skin^2) has blown up: say so now, before the search chases it.
  const double skin = scratch_.skin;
  if (!(d2max < 1e6 * skin * skin)) check_blow_up(true);
  if (over > 0) rebuild();
  // Stage 3: forces at the new positions. The incremental laws use the mid-step velocities,
  // which makes their displacement increments exact: v_half dt = x(t+dt) - x(t).
  pair_contacts(model, materials, state, dt, contacts_, scratch_);
  wall_contacts(model, materials, walls, dt, state, scratch_);
  clamp_springs(clamps, state);
  new_breaks.clear();
  update_bonds(bond_model, bonds, state, dt, step_count + 1, time + dt, model, new_breaks,
               held_bonds_ ? bond_held_.data() : nullptr);
  total_breaks += static_cast<std::int64_t>(new_breaks.size());
  // Stage 4: gather, damping, second half kick.
  gather_and_kick(model, bond_model, bonds, contacts_, scratch_, settings.local_damping, dt, true, state);
  read_clamps(model, state, weight_gravity_, external_force, clamps);
  ++step_count;
  time += dt;
  if (step_count % settings.check_interval == 0) check_blow_up();
}

double Simulation::kinetic_energy() const {
  double e = 0;
  for (int p = 0; p < model.size(); ++p)
    e += 0.5 * model.mass[p] * state.v[p].squaredNorm() + 0.5 * model.inertia[p] * state.w[p].squaredNorm();
  return e;
}

int Simulation::contact_count() const { return contacts_.touching(); }

void Simulation::rebuild() {
  ++rebuild_count;
  rebuild_neighbours(model, state, walls, contacts_, scratch_);
}


}  // namespace sim
