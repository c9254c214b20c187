#include "sim/bonds.hpp"

#include <algorithm>
#include <cmath>

#include "sim/neighbor_grid.hpp"
#include "sim/parallel.hpp"

namespace sim {

int BondModel::add(int a, int b, const BondParams& p) {
  if (a > b) std::swap(a, b);
  i.push_back(a);
  j.push_back(b);
  kn.push_back(p.kn);
  ks.push_back(p.ks);
  sigma_max.push_back(p.sigma_max);
  tau_max.push_back(p.tau_max);
  radius.push_back(p.radius);
  grain_angle.push_back(p.grain_angle);
  softening.push_back(p.softening);
  if (p.softening > 1) softens = true;
  const double r2 = p.radius * p.radius;
  area.push_back(kPi * r2);             // A = pi R_B^2
  inertia.push_back(kPi * r2 * r2 / 4);  // I = pi R_B^4 / 4 (bending)
  polar.push_back(kPi * r2 * r2 / 2);    // J = pi R_B^4 / 2 (twist)
  knA.push_back(p.kn * area.back());
  ksA.push_back(p.ks * area.back());
  knI.push_back(p.kn * inertia.back());
  ksJ.push_back(p.ks * polar.back());
  inv_area.push_back(1.0 / area.back());
  rb_over_I.push_back(p.radius / inertia.back());
  rb_over_J.push_back(p.radius / polar.back());
  inv_sigma_max.push_back(1.0 / p.sigma_max);
  inv_tau_max.push_back(1.0 / p.tau_max);
  return size() - 1;
}

void BondModel::set_damping(double zeta, const ParticleModel& pm) {
  const int nb = size();
  c_n.assign(nb, 0.0); c_t.assign(nb, 0.0); c_tw.assign(nb, 0.0); c_b.assign(nb, 0.0);
  if (zeta <= 0) { c_n.clear(); c_t.clear(); c_tw.clear(); c_b.clear(); return; }
  for (int k = 0; k < nb; ++k) {
    const double mi = pm.mass[i[k]], mj = pm.mass[j[k]];
    const double Ii = pm.inertia[i[k]], Ij = pm.inertia[j[k]];
    const double m_star = mi * mj / (mi + mj), I_star = Ii * Ij / (Ii + Ij);
    c_n[k] = 2 * zeta * std::sqrt(knA[k] * m_star);
    c_t[k] = 2 * zeta * std::sqrt(ksA[k] * m_star);
    c_tw[k] = 2 * zeta * std::sqrt(ksJ[k] * I_star);
    c_b[k] = 2 * zeta * std::sqrt(knI[k] * I_star);
  }
}

void BondModel::build_csr(int n_particles) {
  csr_start.assign(n_particles + 1, 0);
  for (int b = 0; b < size(); ++b) {
    ++csr_start[i[b] + 1];
    ++csr_start[j[b] + 1];
  }
  for (int p = 0; p < n_particles; ++p) csr_start[p + 1] += csr_start[p];
  csr_bond.resize(2 * size());
  std::vector<int> fill(csr_start.begin(), csr_start.end() - 1);
  for (int b = 0; b < size(); ++b) {
    csr_bond[fill[i[b]]++] = b;
    csr_bond[fill[j[b]]++] = b;
  }
}

int create_bonds(BondModel& bonds, const ParticleModel& pm, const ParticleState& ps,
                 double factor, const std::function<BondParams(int, int)>& params_for) {
  // Pairs with |xi - xj| < factor (ri + rj): the grid finds pairs within ri + rj + skin, so a
  // skin of (factor - 1) 2 r_max covers every candidate; the exact test follows.
  double rmax = 0;
  for (double r : pm.radius) rmax = std::max(rmax, r);
  std::vector<std::pair<int, int>> pairs;
  NeighborGrid grid;
  grid.build(ps.x, pm.radius, std::max(0.0, (factor - 1) * 2 * rmax), pairs);
  int made = 0;
  for (auto [a, b] : pairs) {
    const double cut = factor * (pm.radius[a] + pm.radius[b]);
    if ((ps.x[b] - ps.x[a]).squaredNorm() < cut * cut) {
      bonds.add(a, b, params_for(a, b));
      ++made;
    }
  }
  bonds.build_csr(pm.size());
  return made;
}

void BondState::init(const BondModel& m, const ParticleState& s) {
  const int nb = m.size();
  fn.assign(nb, 0.0);
  ft.assign(nb, Vec3::Zero());
  mn.assign(nb, 0.0);
  mt.assign(nb, Vec3::Zero());
  n.resize(nb);
  for (int b = 0; b < nb; ++b) n[b] = (s.x[m.j[b]] - s.x[m.i[b]]).normalized();
  intact.assign(nb, 1);
  force_j.assign(nb, Vec3::Zero());
  torque_i.assign(nb, Vec3::Zero());
  torque_j.assign(nb, Vec3::Zero());
  sigma.assign(nb, 0.f);
  tau.assign(nb, 0.f);
  if (m.softens) damage.assign(nb, 0.0); else damage.clear();
}

int BondState::count_intact() const {
  int c = 0;
  for (auto v : intact) c += v;
  return c;
}

// Turns a vector stored in the old bond frame with the bond, by the small rotation theta (the
// one that carries the old normal onto the new one, plus the mean spin of the two spheres
// about the normal; Potyondy & Cundall 2004, sec. 2.3). Second order in theta, so the length
// is kept to O(theta^3) per step without a renormalisation; then projected onto the new plane.
static inline void turn_with_bond(Vec3& h, const Vec3& theta, const Vec3& n_new) {
  const Vec3 th = theta.cross(h);
  h += th + 0.5 * theta.cross(th);
  h -= h.dot(n_new) * n_new;
}

void update_bonds(const BondModel& m, BondState& b, const ParticleState& s, double dt,
                  std::int64_t step, double time, const ParticleModel& pm,
                  std::vector<BondBreakEvent>& events) {
  const int nb = m.size();
  // Raw, non-aliasing views: with vectors the compiler must reload every data pointer after
  // each store, which doubled the cost of this loop.
  const int* __restrict bi = m.i.data();
  const int* __restrict bj = m.j.data();
  const double* __restrict knA = m.knA.data();
  const double* __restrict ksA = m.ksA.data();
  const double* __restrict knI = m.knI.data();
  const double* __restrict ksJ = m.ksJ.data();
  const double* __restrict inv_area = m.inv_area.data();
  const double* __restrict rb_I = m.rb_over_I.data();
  const double* __restrict rb_J = m.rb_over_J.data();
  const double* __restrict inv_smax = m.inv_sigma_max.data();
  const double* __restrict inv_tmax = m.inv_tau_max.data();
  const Vec3* __restrict x = s.x.data();
  const Vec3* __restrict v = s.v.data();
  const Vec3* __restrict w = s.w.data();
  double* __restrict fn = b.fn.data();
  double* __restrict mn = b.mn.data();
  Vec3* __restrict ft = b.ft.data();
  Vec3* __restrict mt = b.mt.data();
  Vec3* __restrict nv = b.n.data();
  Vec3* __restrict force_j = b.force_j.data();
  Vec3* __restrict torque_i = b.torque_i.data();
  Vec3* __restrict torque_j = b.torque_j.data();
  float* __restrict sig = b.sigma.data();
  float* __restrict ta = b.tau.data();
  std::uint8_t* __restrict intact = b.intact.data();
  const bool damped = !m.c_n.empty();
  const bool softens = m.softens;
  const double* __restrict lambda = m.softening.data();
  double* __restrict damage = b.damage.data();
  parallel_for(nb, [&](long k) {
    if (!intact[k]) return;
    const int i = bi[k], j = bj[k];
    const Vec3 d = x[j] - x[i];
    const double len = d.norm();
    const Vec3 n = d * (1.0 / len);
    const Vec3 n_old = nv[k];
    // The velocities are mid-step ones, so the kinematics are split along the mid-step normal
    // (second-order accurate: a rigidly turning pair then shows no relative motion). Its
    // length is cos(phi/2) for a turn phi per step (~1e-5 rad): 1 to within 1e-11.
    const Vec3 nm = 0.5 * (n_old + n);
    const double half = 0.5 * len;  // the bond's contact point is the midpoint
    // Relative velocity of j with respect to i at the midpoint, and relative spin.
    const Vec3 wsum = w[i] + w[j];
    const Vec3 vrel = v[j] - v[i] - (half * wsum).cross(nm);
    const double vn = vrel.dot(nm);
    const Vec3 vt = vrel - vn * nm;
    const Vec3 wrel = w[j] - w[i];
    const double wn = wrel.dot(nm);
    const Vec3 wt = wrel - wn * nm;
    const Vec3 theta = n_old.cross(n) + (0.5 * dt * wsum.dot(n)) * n;
    Vec3 f_t = ft[k], m_t = mt[k];
    turn_with_bond(f_t, theta, n);
    turn_with_bond(m_t, theta, n);
    nv[k] = n;
    // dF_n = -k_n A v_n dt ; dF_t = -k_s A v_t dt ; dM_n = -k_s J w_n dt ; dM_t = -k_n I w_t dt
    // (tangential increments projected onto the new plane, where the stored vectors live)
    const double f_n = fn[k] - knA[k] * dt * vn;
    f_t -= ksA[k] * dt * (vt - vt.dot(n) * n);
    const double m_n = mn[k] - ksJ[k] * dt * wn;
    m_t -= knI[k] * dt * (wt - wt.dot(n) * n);
    fn[k] = f_n;
    ft[k] = f_t;
    mn[k] = m_n;
    mt[k] = m_t;
    // sigma = -F_n/A + |M_t| R_B / I ; tau = |F_t|/A + |M_n| R_B / J  (tension positive)
    const double s_pull = -f_n * inv_area[k], s_bend = m_t.norm() * rb_I[k];
    const double t_shear = f_t.norm() * inv_area[k], t_twist = std::abs(m_n) * rb_J[k];
    const double sigma = s_pull + s_bend;
    const double tau = t_shear + t_twist;
    const double rs = sigma * inv_smax[k], rt = tau * inv_tmax[k];
    // Brittle: broken once sigma > sigma_max or tau > tau_max. Softening (docs/physics.md,
    // "Bond softening"): with r = max(sigma / sigma_max, tau / tau_max) on the elastic
    // (undamaged) stresses, the carried stress follows the strength down a line to zero at
    // r = lambda: (1 - D) r = (lambda - r) / (lambda - 1), so D = 1 - (lambda - r) / ((lambda - 1) r);
    // D only grows (unloading and reloading go along the secant), the bond breaks at r >= lambda.
    double keep = 1.0;
    bool breaks;
    if (softens && lambda[k] > 1.0) {
      const double r = std::max(rs, rt), lam = lambda[k];
      breaks = r >= lam;
      if (!breaks && r > 1.0) damage[k] = std::max(damage[k], 1.0 - (lam - r) / ((lam - 1.0) * r));
      keep = 1.0 - damage[k];
    } else {
      breaks = rs > 1.0 || rt > 1.0;
    }
    sig[k] = static_cast<float>(keep * sigma);
    ta[k] = static_cast<float>(keep * tau);
    if (breaks) {
      intact[k] = 0;
      force_j[k].setZero();
      torque_i[k].setZero();
      torque_j[k].setZero();
      // the dominant term, each as a fraction of the strength it counts toward
      const double terms[4] = {s_pull * inv_smax[k], t_shear * inv_tmax[k], s_bend * inv_smax[k], t_twist * inv_tmax[k]};
      int dom = 0;
      for (int q = 1; q < 4; ++q)
        if (terms[q] > terms[dom]) dom = q;
      BondBreakEvent e{step, time, static_cast<std::int32_t>(k), pm.id[i], pm.id[j], 0.5 * (x[i] + x[j]),
                       rs >= rt ? BreakMode::tension : BreakMode::shear, sigma, tau,
                       static_cast<BreakTerm>(dom + 1), s_pull, s_bend, t_shear, t_twist, m.grain_angle[k]};
#pragma omp critical(bond_events)
      events.push_back(e);
      return;
    }
    Vec3 F = f_n * n + f_t;  // on j; -F on i
    Vec3 M = m_n * n + m_t;  // on j; -M on i
    if (damped) {  // viscous parts: in the force, not in the stored (elastic) state
      F -= m.c_n[k] * vn * nm + m.c_t[k] * vt;
      M -= m.c_tw[k] * wn * nm + m.c_b[k] * wt;
    }
    if (keep != 1.0) {
      // A damaged bond carries (1 - D) of its springs and dashpots, except an elastic normal
      // compression: a crack closes and passes compression on (unilateral damage).
      const double closed = f_n > 0 ? f_n : 0.0;
      F = keep * (F - closed * n) + closed * n;
      M *= keep;
    }
    const Vec3 arm = half * n.cross(F);
    force_j[k] = F;
    torque_j[k] = M - arm;   // (-half n) x F
    torque_i[k] = -M - arm;  // (half n) x (-F)
  });
  // Events from threads arrive in any order: sort so output is identical for any thread count.
  if (!events.empty())
    std::sort(events.begin(), events.end(), [](const BondBreakEvent& a, const BondBreakEvent& c) {
      return a.step != c.step ? a.step < c.step : a.bond < c.bond;
    });
}

double bond_energy(const BondModel& m, const BondState& b) {
  double e = 0;
  for (int k = 0; k < m.size(); ++k) {
    if (!b.intact[k]) continue;
    const double keep = b.damage.empty() ? 1.0 : 1.0 - b.damage[k];
    const double normal = b.fn[k] * b.fn[k] / (2 * m.kn[k] * m.area[k]);
    e += (b.fn[k] > 0 ? normal : keep * normal) + keep * (b.ft[k].squaredNorm() / (2 * m.ks[k] * m.area[k]) +
         b.mn[k] * b.mn[k] / (2 * m.ks[k] * m.polar[k]) +
         b.mt[k].squaredNorm() / (2 * m.kn[k] * m.inertia[k]));
  }
  return e;
}

}  // namespace sim
