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
  grain_angle.push_back(p.grain_angle);
  softening.push_back(p.softening);
  if (p.softening > 1) softens = true;
  inv_sigma_c_max.push_back(p.sigma_c_max > 0 ? 1.0 / p.sigma_c_max : 0.0);
  if (p.sigma_c_max > 0) crushes = true;
  const int k = size() - 1;
  const double A = area(k), I = inertia(k), J = polar(k);  // from radius[k]
  knA.push_back(static_cast<float>(p.kn * A));
  ksA.push_back(static_cast<float>(p.ks * A));
  knI.push_back(static_cast<float>(p.kn * I));
  ksJ.push_back(static_cast<float>(p.ks * J));
  inv_area.push_back(1.0 / A);
  rb_over_I.push_back(p.radius / I);
  rb_over_J.push_back(p.radius / J);
  inv_sigma_max.push_back(1.0 / p.sigma_max);
  inv_tau_max.push_back(1.0 / p.tau_max);
  return k;
}

void BondModel::reserve(int n) {
  for (auto* v : {&i, &j}) v->reserve(n);
  for (auto* v : {&kn, &ks, &sigma_max, &tau_max, &radius, &grain_angle, &softening, &inv_sigma_c_max, &inv_area,
                  &rb_over_I, &rb_over_J, &inv_sigma_max, &inv_tau_max})
    v->reserve(n);
  for (auto* v : {&knA, &ksA, &knI, &ksJ}) v->reserve(n);
}

void BondModel::set_damping(double zeta, const ParticleModel& pm) {
  const int nb = size();
  c_n.assign(nb, 0.0f); c_t.assign(nb, 0.0f); c_tw.assign(nb, 0.0f); c_b.assign(nb, 0.0f);
  if (zeta <= 0) { c_n.clear(); c_t.clear(); c_tw.clear(); c_b.clear(); return; }
  for (int k = 0; k < nb; ++k) {
    const double mi = pm.mass[i[k]], mj = pm.mass[j[k]];
    const double Ii = pm.inertia[i[k]], Ij = pm.inertia[j[k]];
    const double m_star = mi * mj / (mi + mj), I_star = Ii * Ij / (Ii + Ij);
    c_n[k] = static_cast<float>(2 * zeta * std::sqrt(knA[k] * m_star));
    c_t[k] = static_cast<float>(2 * zeta * std::sqrt(ksA[k] * m_star));
    c_tw[k] = static_cast<float>(2 * zeta * std::sqrt(ksJ[k] * I_star));
    c_b[k] = static_cast<float>(2 * zeta * std::sqrt(knI[k] * I_star));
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
    csr_bond[fill[j[b]]++] = ~b;  // j's side: negative (the gather needs no load of j[b])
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
  auto bonded = [&](int a, int b) {
    const double cut = factor * (pm.radius[a] + pm.radius[b]);
    return (ps.x[b] - ps.x[a]).squaredNorm() < cut * cut;
  };
  int made = 0;
  for (auto [a, b] : pairs) made += bonded(a, b);
  bonds.reserve(bonds.size() + made);
  for (auto [a, b] : pairs)
    if (bonded(a, b)) bonds.add(a, b, params_for(a, b));
  bonds.build_csr(pm.size());
  return made;
}

void BondState::init(const BondModel& m, const ParticleState& s) {
  const int nb = m.size();
  fn.assign(nb, 0.0);
  ft.assign(nb, Vec3::Zero());
  mn.assign(nb, 0.0);
  mt.assign(nb, Vec3::Zero());
  n.assign(nb, Vec3::Zero());
  for (int b = 0; b < nb; ++b) n.set(b, (s.x[m.j[b]] - s.x[m.i[b]]).normalized());
  intact.assign(nb, 1);
  force_j.assign(nb, Vec3::Zero());
  torque_i.assign(nb, Vec3::Zero());
  torque_j.assign(nb, Vec3::Zero());
  if (m.softens) damage.assign(nb, 0.0); else damage.clear();
  if (m.rate_dependent()) load_start.assign(nb, -1.0); else load_start.clear();
}

int BondState::count_intact() const {
  int c = 0;
  for (auto v : intact) c += v;
  return c;
}

BondStress bond_stress(const BondModel& m, const BondState& b, int k) {
  const Vec3 ft = b.ft[k], mt = b.mt[k];
  const double mt_norm = std::sqrt(mt.x() * mt.x() + mt.y() * mt.y() + mt.z() * mt.z());
  const double ft_norm = std::sqrt(ft.x() * ft.x() + ft.y() * ft.y() + ft.z() * ft.z());
  const double sigma = -b.fn[k] * m.inv_area[k] + mt_norm * m.rb_over_I[k];
  const double tau = ft_norm * m.inv_area[k] + std::abs(b.mn[k]) * m.rb_over_J[k];
  const double keep = b.damage.empty() ? 1.0 : 1.0 - b.damage[k];
  return {keep * sigma, keep * tau};
}

double bond_energy(const BondModel& m, const BondState& b) {
  double e = 0;
  for (int k = 0; k < m.size(); ++k) {
    if (!b.intact[k]) continue;
    const double keep = b.damage.empty() ? 1.0 : 1.0 - b.damage[k];
    const double normal = b.fn[k] * b.fn[k] / (2 * m.kn[k] * m.area(k));
    e += (b.fn[k] > 0 ? normal : keep * normal) + keep * (b.ft[k].squaredNorm() / (2 * m.ks[k] * m.area(k)) +
         b.mn[k] * b.mn[k] / (2 * m.ks[k] * m.polar(k)) +
         b.mt[k].squaredNorm() / (2 * m.kn[k] * m.inertia(k)));
  }
  return e;
}

}  // namespace sim
