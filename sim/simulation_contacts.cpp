// The contacts' stage of a step: sphere-sphere and sphere-wall forces (Hertz-Mindlin with
// rolling friction, docs/physics.md), written per pair and gathered per particle later.
#include "sim/simulation.hpp"
#include "sim/stages.hpp"

#include <algorithm>
#include <cmath>

#include "sim/hertz_mindlin.hpp"
#include "sim/parallel.hpp"
#include "sim/rolling_resistance.hpp"

namespace sim {

// Forces back to gravity and the external loads; step() calls reset_force inside its first
// pass over the particles instead, to save a pass.
void Simulation::zero_forces() {
  parallel_for(model.size(), [&](long p) { reset_force(p); });
}

int PairContacts::touching() const {
  int c = 0;
  for (auto t : touch) c += t;
  return c;
}

void pair_contacts(const ParticleModel& model, const MaterialTable& materials, const ParticleState& state,
                   double dt, PairContacts& contacts, StepScratch& scratch) {
  const long np = static_cast<long>(contacts.pairs.size());
  auto& touch = contacts.touch;
  auto& hist = contacts.hist;
  Vec3* roll = contacts.roll.empty() ? nullptr : contacts.roll.data();
  auto& force_j = scratch.pair_force_j;
  auto& torque_i = scratch.pair_torque_i;
  auto& torque_j = scratch.pair_torque_j;
  parallel_for(np, [&](long k) {
    const int i = contacts.pairs[k].first, j = contacts.pairs[k].second;
    const Vec3 d = state.x[j] - state.x[i];
    const double ri = model.radius[i], rj = model.radius[j];
    const double dist2 = d.squaredNorm();
    if (dist2 >= (ri + rj) * (ri + rj)) {
      if (touch[k]) {
        touch[k] = 0;
        hist[k].setZero();
        if (roll) roll[k].setZero();
        force_j[k].setZero();
        torque_i[k].setZero();
        torque_j[k].setZero();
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
    touch[k] = 1;
    const ContactOutput out = hertz_mindlin(in, pp, dt, hist[k]);
    force_j[k] = out.force;
    torque_j[k] = (-aj * n).cross(out.force);
    torque_i[k] = (ai * n).cross(-out.force);
    if (pp.rolling == RollingModel::elastic_plastic) {  // then roll is kept (any_rolling_spring)
      const Vec3 m = rolling_spring_torque(pp.mu_r, out.fn_abs, out.kn_secant, 2 * ri * rj / (ri + rj), n,
                                           state.w[j] - state.w[i], dt, roll[k]);
      torque_j[k] += m;
      torque_i[k] -= m;
    } else {
      torque_j[k] += rolling_torque(pp.mu_r, out.fn_abs, rj, state.w[j], model.inertia[j], dt);
      torque_i[k] += rolling_torque(pp.mu_r, out.fn_abs, ri, state.w[i], model.inertia[i], dt);
    }
  });
}

void wall_contacts(const ParticleModel& model, const MaterialTable& materials, std::vector<Wall>& walls,
                   double dt, ParticleState& state, StepScratch& scratch) {
  using SlotOut = StepScratch::SlotOut;
  for (size_t wi = 0; wi < walls.size(); ++wi) {
    Wall& w = walls[wi];
    const long ns = static_cast<long>(w.state.slots.size());
    auto& out = scratch.slot_out[wi];
    parallel_for_dynamic(ns, w.kind == WallKind::mesh ? 16 : ns, [&](long s) {
      WallContactSlot& slot = w.state.slots[s];
      const int p = slot.particle;
      WallHit hits[4];
      const int nh = wall_hits(w, state.x[p], model.radius[p], hits);
      Vec3 new_normal[4], new_hist[4], new_roll[4];
      SlotOut o{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
      const PairProps& pp = materials.pair(model.material[p], w.material);
      for (int h = 0; h < nh; ++h) {
        // carry the tangential history of the contact with the nearest normal last step
        Vec3 hist = Vec3::Zero(), roll = Vec3::Zero();
        double best = 0.9;
        for (int q = 0; q < slot.n_hist; ++q)
          if (slot.normal[q].dot(hits[h].normal) > best) {
            best = slot.normal[q].dot(hits[h].normal);
            hist = slot.hist[q];
            roll = slot.roll[q];
          }
        const Vec3& n = hits[h].normal;
        const double a = model.radius[p] - 0.5 * hits[h].overlap;
        const Vec3 vrel = state.v[p] + state.w[p].cross(-a * n) - w.point_velocity(hits[h].point);
        ContactInput in{n, hits[h].overlap, vrel, model.radius[p], model.mass[p]};
        const ContactOutput co = hertz_mindlin(in, pp, dt, hist);
        o.f += co.force;
        o.t += (-a * n).cross(co.force);
        if (pp.rolling == RollingModel::elastic_plastic)
          o.t += rolling_spring_torque(pp.mu_r, co.fn_abs, co.kn_secant, model.radius[p], n,
                                       state.w[p] - w.state.angular_velocity, dt, roll);
        else
          o.t += rolling_torque(pp.mu_r, co.fn_abs, model.radius[p], state.w[p], model.inertia[p], dt);
        o.wall_t += (hits[h].point - w.state.origin).cross(-co.force);
        new_normal[h] = n;
        new_hist[h] = hist;
        new_roll[h] = roll;
      }
      slot.n_hist = nh;
      for (int h = 0; h < nh; ++h) {
        slot.normal[h] = new_normal[h];
        slot.hist[h] = new_hist[h];
        slot.roll[h] = new_roll[h];
      }
      out[s] = o;
    });
    Vec3 wf = Vec3::Zero(), wt = Vec3::Zero();
    for (long s = 0; s < ns; ++s) {
      const int p = w.state.slots[s].particle;
      state.f[p] += out[s].f;
      state.t[p] += out[s].t;
      wf -= out[s].f;
      wt += out[s].wall_t;
    }
    w.state.force = wf;
    w.state.torque = wt;
  }
}

}  // namespace sim
