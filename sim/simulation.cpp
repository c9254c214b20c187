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
  c.anchor.clear();
  c.damping.clear();
  for (int p : c.particles) {
    if (p < 0 || p >= model.size()) throw UserError("clamp '" + c.name + "': particle index out of range");
    if (c.stiffness > 0) {
      c.anchor.push_back(state.x[p]);
      c.damping.push_back(2 * c.damping_ratio * std::sqrt(c.stiffness * model.mass[p]));
    } else if (c.lock_rotation) {
      model.fix(p);
    } else {
      model.fix_translation(p);
    }
  }
  clamps.push_back(std::move(c));
  return static_cast<int>(clamps.size()) - 1;
}

// The clamped particles move at the clamp's mid-step velocity (the drift then uses it).
void Simulation::drive_clamps() {
  for (auto& c : clamps) {
    if (!c.external_motion) c.velocity = c.motion.factor(time + 0.5 * dt) * c.motion.velocity;
    c.displacement += c.velocity * dt;
    if (c.stiffness > 0) continue;  // compliant: pulled by its springs (clamp_springs)
    for (int p : c.particles) {
      state.v[p] = c.velocity;
      if (c.lock_rotation) state.w[p].setZero();
    }
  }
}

// Compliant clamps: each particle's spring-damper to its anchor, at the new positions; the
// velocities are the mid-step ones, as for the other incremental laws.
void Simulation::clamp_springs() {
  for (auto& c : clamps) {
    if (!(c.stiffness > 0)) continue;
    Vec3 sum = Vec3::Zero();
    for (size_t k = 0; k < c.particles.size(); ++k) {
      const int p = c.particles[k];
      const Vec3 f = c.stiffness * (c.anchor[k] + c.displacement - state.x[p]) + c.damping[k] * (c.velocity - state.v[p]);
      state.f[p] += f;
      sum -= f;
    }
    c.force = sum;
  }
}

// Load cell: the force on the clamped particles less their own weight and external loads.
void Simulation::read_clamps() {
  for (auto& c : clamps) {
    if (c.stiffness > 0) continue;  // its springs' reaction, from clamp_springs
    Vec3 sum = Vec3::Zero();
    for (int p : c.particles) {
      sum += state.f[p] - model.mass[p] * weight_gravity_;
      if (!external_force.empty()) sum -= external_force[p];
    }
    c.force = sum;
  }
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
  // Bond limits: sqrt(m / sum k) translational (k_n A, k_s A) and sqrt(I_p / sum k_rot)
  // rotational (k_n I, k_s J, and the shear spring's lever arm k_s A (L/2)^2).
  std::vector<double> kt(n, 0.0), kr(n, 0.0);
  for (int b = 0; b < bond_model.size(); ++b) {
    const int i = bond_model.i[b], j = bond_model.j[b];
    const double A = bond_model.area[b];
    const double half = 0.5 * (state.x[j] - state.x[i]).norm();
    const double k_lin = (bond_model.kn[b] + bond_model.ks[b]) * A;
    const double k_rot = bond_model.kn[b] * bond_model.inertia[b] +
                         bond_model.ks[b] * bond_model.polar[b] +
                         bond_model.ks[b] * A * half * half;
    kt[i] += k_lin; kt[j] += k_lin;
    kr[i] += k_rot; kr[j] += k_rot;
  }
  for (const auto& c : clamps)  // a compliant clamp's springs stiffen its particles
    for (int p : c.particles) kt[p] += c.stiffness;
  for (int p = 0; p < n; ++p) {
    if (kt[p] > 0) r.bond_translation = std::min(r.bond_translation, std::sqrt(model.mass[p] / kt[p]));
    if (kr[p] > 0) r.bond_rotation = std::min(r.bond_rotation, std::sqrt(model.inertia[p] / kr[p]));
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
      for (double& d : *c) d *= root;
    true_mass_factor_ = 1 / s;
  }
  weight_gravity_ = settings.gravity * true_mass_factor_;
}

TimeStepReport Simulation::prepare() {
  materials.finalize();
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
  TimeStepReport r = stable_time_step();
  if (settings.dt > 0) {
    r.chosen = settings.dt;
    r.limited_by = "set by the scenario";
  }
  dt = r.chosen;
  if (!(dt > 0) || !std::isfinite(dt)) throw UserError("no valid time step could be formed");
  double rmax = 0;
  for (double rr : model.radius) rmax = std::max(rmax, rr);
  skin_ = settings.skin > 0 ? settings.skin : 0.2 * rmax;
  slot_out_.assign(walls.size(), {});
  rebuild();
  // Forces at t = 0, so that the first half kick uses them.
  zero_forces();
  pair_contacts();
  wall_contacts();
  clamp_springs();
  gather_and_kick(false);  // bonds start stress-free: zero
  read_clamps();
  return r;
}

void Simulation::move_walls() {
  const double t_mid = time + 0.5 * dt;
  for (auto& w : walls) {
    if (!w.external_motion) {
      const double f = w.motion.factor(t_mid);
      w.velocity = f * w.motion.velocity;
      w.angular_velocity = f * w.motion.angular;
    }
    w.origin += w.velocity * dt;
    w.displacement += w.velocity * dt;
    const double wn = w.angular_velocity.norm();
    if (wn > 0)
      w.orientation = (Quat(Eigen::AngleAxisd(wn * dt, w.angular_velocity / wn)) * w.orientation).normalized();
  }
}

void Simulation::maybe_rebuild(double dmax) {
  double wmax = 0;
  for (const auto& w : walls) wmax = std::max(wmax, w.moved_since_build());
  if (2 * dmax >= skin_ || dmax + wmax >= skin_) rebuild();
}

void Simulation::rebuild() {
  ++rebuild_count;
  // New pair list; carry the tangential history of pairs that persist (both lists sorted).
  // The last list becomes the spare and the spare the new one: once warmed up, a rebuild
  // reuses their storage and allocates nothing (tests/test_allocation.cpp).
  std::vector<std::pair<int, int>>& old_pairs = spare_pairs_;
  old_pairs.swap(pairs_);
  std::vector<Vec3>& old_hist = spare_hist_;
  old_hist.swap(pair_hist_);
  std::vector<std::uint8_t>& old_touch = spare_touch_;
  old_touch.swap(pair_touch_);
  grid_.build(state.x, model.radius, skin_, pairs_);
  const size_t np = pairs_.size();
  pair_hist_.assign(np, Vec3::Zero());
  pair_touch_.assign(np, 0);
  for (size_t a = 0, b = 0; a < np && b < old_pairs.size();) {
    if (pairs_[a] == old_pairs[b]) {
      pair_hist_[a] = old_hist[b];
      pair_touch_[a] = old_touch[b];
      ++a; ++b;
    } else if (pairs_[a] < old_pairs[b]) {
      ++a;
    } else {
      ++b;
    }
  }
  pair_force_j_.assign(np, Vec3::Zero());
  pair_torque_i_.assign(np, Vec3::Zero());
  pair_torque_j_.assign(np, Vec3::Zero());
  const int n = model.size();
  pair_csr_start_.assign(n + 1, 0);
  for (auto [i, j] : pairs_) { ++pair_csr_start_[i + 1]; ++pair_csr_start_[j + 1]; }
  for (int p = 0; p < n; ++p) pair_csr_start_[p + 1] += pair_csr_start_[p];
  pair_csr_.resize(2 * np);
  std::vector<int>& fill = csr_fill_;
  fill.assign(pair_csr_start_.begin(), pair_csr_start_.end() - 1);
  for (size_t k = 0; k < np; ++k) {
    pair_csr_[fill[pairs_[k].first]++] = static_cast<int>(k);
    pair_csr_[fill[pairs_[k].second]++] = static_cast<int>(k);
  }
  x_at_build_ = state.x;
  // Wall candidate lists: particles within the skin of each wall, history kept by particle.
  spare_slots_.resize(walls.size());
  for (size_t wi = 0; wi < walls.size(); ++wi) {
    Wall& w = walls[wi];
    std::vector<WallContactSlot>& old = spare_slots_[wi];
    old.swap(w.slots);
    w.slots.clear();
    std::vector<char>& near = wall_near_;
    near.assign(n, 0);
    parallel_for_dynamic(n, kParallelMin, [&](long p) { near[p] = wall_near(w, state.x[p], model.radius[p], skin_); });
    size_t b = 0;
    for (int p = 0; p < n; ++p) {
      if (!near[p]) continue;
      WallContactSlot s;
      s.particle = p;
      while (b < old.size() && old[b].particle < p) ++b;
      if (b < old.size() && old[b].particle == p) s = old[b];
      w.slots.push_back(s);
    }
    w.origin_at_build = w.origin;
    w.orientation_at_build = w.orientation;
    slot_out_[wi].assign(w.slots.size(), SlotOut{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  }
}

// Forces back to gravity and the external loads; step() calls reset_force inside its first
// pass over the particles instead, to save a pass.
void Simulation::zero_forces() {
  parallel_for(model.size(), [&](long p) { reset_force(p); });
}

void Simulation::pair_contacts() {
  const long np = static_cast<long>(pairs_.size());
  parallel_for(np, [&](long k) {
    const int i = pairs_[k].first, j = pairs_[k].second;
    const Vec3 d = state.x[j] - state.x[i];
    const double ri = model.radius[i], rj = model.radius[j];
    const double dist2 = d.squaredNorm();
    if (dist2 >= (ri + rj) * (ri + rj)) {
      if (pair_touch_[k]) {
        pair_touch_[k] = 0;
        pair_hist_[k].setZero();
        pair_force_j_[k].setZero();
        pair_torque_i_[k].setZero();
        pair_torque_j_[k].setZero();
      }
      return;
    }
    const double dist = std::sqrt(dist2);
    const double delta = ri + rj - dist;
    const Vec3 n = d / dist;
    const double ai = ri - 0.5 * delta, aj = rj - 0.5 * delta;  // centre to contact point
    const Vec3 vrel = state.v[j] - state.v[i] - (aj * state.w[j] + ai * state.w[i]).cross(n);
    const PairProps& pp = materials.pair(model.material[i], model.material[j]);
    ContactInput in{n, delta, vrel, ri * rj / (ri + rj),
                    model.mass[i] * model.mass[j] / (model.mass[i] + model.mass[j])};
    pair_touch_[k] = 1;
    const ContactOutput out = hertz_mindlin(in, pp, dt, pair_hist_[k]);
    pair_force_j_[k] = out.force;
    pair_torque_j_[k] = (-aj * n).cross(out.force) +
                        rolling_torque(pp.mu_r, out.fn_abs, rj, state.w[j], model.inertia[j], dt);
    pair_torque_i_[k] = (ai * n).cross(-out.force) +
                        rolling_torque(pp.mu_r, out.fn_abs, ri, state.w[i], model.inertia[i], dt);
  });
}

void Simulation::wall_contacts() {
  for (size_t wi = 0; wi < walls.size(); ++wi) {
    Wall& w = walls[wi];
    const long ns = static_cast<long>(w.slots.size());
    auto& out = slot_out_[wi];
    parallel_for_dynamic(ns, w.kind == WallKind::mesh ? 16 : ns, [&](long s) {
      WallContactSlot& slot = w.slots[s];
      const int p = slot.particle;
      WallHit hits[4];
      const int nh = wall_hits(w, state.x[p], model.radius[p], hits);
      Vec3 new_normal[4], new_hist[4];
      SlotOut o{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
      const PairProps& pp = materials.pair(model.material[p], w.material);
      for (int h = 0; h < nh; ++h) {
        // carry the tangential history of the contact with the nearest normal last step
        Vec3 hist = Vec3::Zero();
        double best = 0.9;
        for (int q = 0; q < slot.n_hist; ++q)
          if (slot.normal[q].dot(hits[h].normal) > best) { best = slot.normal[q].dot(hits[h].normal); hist = slot.hist[q]; }
        const Vec3& n = hits[h].normal;
        const double a = model.radius[p] - 0.5 * hits[h].overlap;
        const Vec3 vrel = state.v[p] + state.w[p].cross(-a * n) - w.point_velocity(hits[h].point);
        ContactInput in{n, hits[h].overlap, vrel, model.radius[p], model.mass[p]};
        const ContactOutput co = hertz_mindlin(in, pp, dt, hist);
        o.f += co.force;
        o.t += (-a * n).cross(co.force) +
               rolling_torque(pp.mu_r, co.fn_abs, model.radius[p], state.w[p], model.inertia[p], dt);
        o.wall_t += (hits[h].point - w.origin).cross(-co.force);
        new_normal[h] = n;
        new_hist[h] = hist;
      }
      slot.n_hist = nh;
      for (int h = 0; h < nh; ++h) { slot.normal[h] = new_normal[h]; slot.hist[h] = new_hist[h]; }
      out[s] = o;
    });
    Vec3 wf = Vec3::Zero(), wt = Vec3::Zero();
    for (long s = 0; s < ns; ++s) {
      const int p = w.slots[s].particle;
      state.f[p] += out[s].f;
      state.t[p] += out[s].t;
      wf -= out[s].f;
      wt += out[s].wall_t;
    }
    w.force = wf;
    w.torque = wt;
  }
}

void Simulation::gather_and_kick(bool kick) {
  // One pass per particle: the pair and bond results of this step (written per pair and per
  // bond, so no two threads ever add to one particle), local damping, the second half kick.
  const int n = model.size();
  const double a = settings.local_damping;
  const double h = 0.5 * dt;
  const bool bonded = !bond_model.csr_start.empty();
  parallel_for(n, [&](long p) {
    Vec3 f = state.f[p], t = state.t[p];
    for (int q = pair_csr_start_[p]; q < pair_csr_start_[p + 1]; ++q) {
      const int k = pair_csr_[q];
      if (!pair_touch_[k]) continue;
      if (pairs_[k].second == p) { f += pair_force_j_[k]; t += pair_torque_j_[k]; }
      else { f -= pair_force_j_[k]; t += pair_torque_i_[k]; }
    }
    if (bonded)
      for (int q = bond_model.csr_start[p]; q < bond_model.csr_start[p + 1]; ++q) {
        const int k = bond_model.csr_bond[q];
        if (!bonds.intact[k]) continue;
        if (bond_model.j[k] == p) { f += bonds.force_j[k]; t += bonds.torque_j[k]; }
        else { f -= bonds.force_j[k]; t += bonds.torque_i[k]; }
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

void Simulation::step() {
  const int n = model.size();
  const double h = 0.5 * dt;
  drive_clamps();
  // Stage 1: first half kick and drift (velocity Verlet); the forces, once used, restart
  // from gravity and the external loads; and how far the spheres moved since the last build.
  const double d2max = parallel_max(n, [&](long p) {
    state.v[p] += h * model.inv_mass[p] * state.f[p];
    state.w[p] += h * model.inv_inertia[p] * state.t[p];
    state.x[p] += dt * state.v[p];
    reset_force(p);
    return (state.x[p] - x_at_build_[p]).squaredNorm();
  });
  // Stage 2: walls move (prescribed or set by a coupled body), neighbours if needed.
  move_walls();
  // A sphere that moved more than 1000 skins since the last neighbour build (d^2 > 1e6 skin^2)
  // has blown up: say so now, before the neighbour search chases it.
  if (!(d2max < 1e6 * skin_ * skin_)) check_blow_up(true);
  maybe_rebuild(std::sqrt(d2max));
  // Stage 3: forces at the new positions. The incremental laws use the mid-step velocities,
  // which makes their displacement increments exact: v_half dt = x(t+dt) - x(t).
  pair_contacts();
  wall_contacts();
  clamp_springs();
  new_breaks.clear();
  update_bonds(bond_model, bonds, state, dt, step_count + 1, time + dt, model, new_breaks);
  total_breaks += static_cast<std::int64_t>(new_breaks.size());
  // Stage 4: gather, damping, second half kick.
  gather_and_kick(true);
  read_clamps();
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

int Simulation::contact_count() const {
  int c = 0;
  for (auto t : pair_touch_) c += t;
  return c;
}

}  // namespace sim
