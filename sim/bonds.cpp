#include "sim/bonds.hpp"

#include <algorithm>
#include <cmath>

#include "sim/neighbor_grid.hpp"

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
  const double r2 = p.radius * p.radius;
  area.push_back(kPi * r2);             // A = pi R_B^2
  inertia.push_back(kPi * r2 * r2 / 4);  // I = pi R_B^4 / 4 (bending)
  polar.push_back(kPi * r2 * r2 / 2);    // J = pi R_B^4 / 2 (twist)
  return size() - 1;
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
}

int BondState::count_intact() const {
  int c = 0;
  for (auto v : intact) c += v;
  return c;
}

// Turns a vector stored in the old bond frame with the bond: the rotation that carries the
// old normal onto the new one, then the mean spin of the two spheres about the normal
// (Potyondy & Cundall 2004, sec. 2.3; the same small-rotation update as LIGGGHTS).
static inline void turn_with_bond(Vec3& h, const Vec3& n_old, const Vec3& n_new,
                                  const Vec3& spin_dt) {
  if (h.squaredNorm() == 0.0) return;
  const double len = h.norm();
  const Vec3 theta = n_old.cross(n_new) + spin_dt.dot(n_new) * n_new;
  h += theta.cross(h);
  h -= h.dot(n_new) * n_new;  // stay tangential
  const double len2 = h.norm();
  if (len2 > 0) h *= len / len2;  // a rotation keeps the length
}

void update_bonds(const BondModel& m, BondState& b, const ParticleState& s, double dt,
                  std::int64_t step, double time, const ParticleModel& pm,
                  std::vector<BondBreakEvent>& events) {
  const int nb = m.size();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < nb; ++k) {
    if (!b.intact[k]) continue;
    const int i = m.i[k], j = m.j[k];
    const Vec3 d = s.x[j] - s.x[i];
    const double len = d.norm();
    const Vec3 n = d / len;
    const double half = 0.5 * len;  // the bond's contact point is the midpoint
    // Relative velocity of j with respect to i at the midpoint, and relative spin.
    const Vec3 vrel = s.v[j] - s.v[i] - (half * (s.w[i] + s.w[j])).cross(n);
    const double vn = vrel.dot(n);
    const Vec3 vt = vrel - vn * n;
    const Vec3 wrel = s.w[j] - s.w[i];
    const double wn = wrel.dot(n);
    const Vec3 wt = wrel - wn * n;
    const Vec3 spin_dt = 0.5 * (s.w[i] + s.w[j]) * dt;
    turn_with_bond(b.ft[k], b.n[k], n, spin_dt);
    turn_with_bond(b.mt[k], b.n[k], n, spin_dt);
    b.n[k] = n;
    const double A = m.area[k], I = m.inertia[k], J = m.polar[k];
    // dF_n = -k_n A v_n dt ; dF_t = -k_s A v_t dt ; dM_n = -k_s J w_n dt ; dM_t = -k_n I w_t dt
    b.fn[k] -= m.kn[k] * A * vn * dt;
    b.ft[k] -= m.ks[k] * A * dt * vt;
    b.mn[k] -= m.ks[k] * J * wn * dt;
    b.mt[k] -= m.kn[k] * I * dt * wt;
    // sigma = -F_n/A + |M_t| R_B / I ; tau = |F_t|/A + |M_n| R_B / J  (tension positive)
    const double rb = m.radius[k];
    const double sigma = -b.fn[k] / A + b.mt[k].norm() * rb / I;
    const double tau = b.ft[k].norm() / A + std::abs(b.mn[k]) * rb / J;
    b.sigma[k] = static_cast<float>(sigma);
    b.tau[k] = static_cast<float>(tau);
    const double rs = sigma / m.sigma_max[k], rt = tau / m.tau_max[k];
    if (rs > 1.0 || rt > 1.0) {
      b.intact[k] = 0;
      b.force_j[k].setZero();
      b.torque_i[k].setZero();
      b.torque_j[k].setZero();
      BondBreakEvent e{step, time, k, pm.id[i], pm.id[j], 0.5 * (s.x[i] + s.x[j]),
                       rs >= rt ? BreakMode::tension : BreakMode::shear, sigma, tau};
#pragma omp critical(bond_events)
      events.push_back(e);
      continue;
    }
    const Vec3 F = b.fn[k] * n + b.ft[k];       // on j; -F on i
    const Vec3 M = b.mn[k] * n + b.mt[k];       // on j; -M on i
    const Vec3 arm = half * n.cross(F);
    b.force_j[k] = F;
    b.torque_j[k] = M - arm;   // (-half n) x F
    b.torque_i[k] = -M - arm;  // (half n) x (-F)
  }
  // Events from threads arrive in any order: sort so output is identical for any thread count.
  if (!events.empty())
    std::sort(events.begin(), events.end(), [](const BondBreakEvent& a, const BondBreakEvent& c) {
      return a.step != c.step ? a.step < c.step : a.bond < c.bond;
    });
}

void gather_bond_forces(const BondModel& m, const BondState& b, ParticleState& s) {
  const int np = static_cast<int>(s.x.size());
  if (m.csr_start.empty()) return;
#pragma omp parallel for schedule(static)
  for (int p = 0; p < np; ++p) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (int q = m.csr_start[p]; q < m.csr_start[p + 1]; ++q) {
      const int k = m.csr_bond[q];
      if (!b.intact[k]) continue;
      if (m.j[k] == p) {
        f += b.force_j[k];
        t += b.torque_j[k];
      } else {
        f -= b.force_j[k];
        t += b.torque_i[k];
      }
    }
    s.f[p] += f;
    s.t[p] += t;
  }
}

double bond_energy(const BondModel& m, const BondState& b) {
  double e = 0;
  for (int k = 0; k < m.size(); ++k) {
    if (!b.intact[k]) continue;
    e += b.fn[k] * b.fn[k] / (2 * m.kn[k] * m.area[k]) +
         b.ft[k].squaredNorm() / (2 * m.ks[k] * m.area[k]) +
         b.mn[k] * b.mn[k] / (2 * m.ks[k] * m.polar[k]) +
         b.mt[k].squaredNorm() / (2 * m.kn[k] * m.inertia[k]);
  }
  return e;
}

}  // namespace sim
