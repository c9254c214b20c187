#include "stem/lattice_moduli.hpp"

namespace stem {

Eigen::Matrix3d unit_strain(int a, int c) {
  Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
  e(a, c) = e(c, a) = a == c ? 1.0 : 0.5;  // for a != c: gamma = 2 eps_ac = 1
  return e;
}

double affine_bond_energy(const sim::BondModel& b, const sim::ParticleState& s, int k, const Eigen::Matrix3d& eps) {
  const sim::Vec3 d = s.x[b.j[k]] - s.x[b.i[k]];
  const double L = d.norm();
  const sim::Vec3 n = d / L;
  const sim::Vec3 en = eps * n;
  const double normal = n.dot(en);
  const sim::Vec3 tangential = en - normal * n;
  return b.area(k) * L * L * (b.kn[k] * normal * normal + b.ks[k] * tangential.squaredNorm());
}

double affine_energy_density(const sim::BondModel& b, const sim::ParticleState& s, const Eigen::Matrix3d& eps,
                             double x_lo, double x_hi, double section_area) {
  double w = 0;
  for (int k = 0; k < b.size(); ++k) {
    const sim::Vec3 &xi = s.x[b.i[k]], &xj = s.x[b.j[k]];
    if (xi.x() < x_lo || xi.x() > x_hi || xj.x() < x_lo || xj.x() > x_hi) continue;
    w += affine_bond_energy(b, s, k, eps);
  }
  return w / (2 * section_area * (x_hi - x_lo));
}

LatticeModuli affine_moduli(const sim::BondModel& b, const sim::ParticleState& s, double x_lo, double x_hi,
                            double area) {
  const auto unit = unit_strain;
  LatticeModuli m;
  m.E_L = 2 * affine_energy_density(b, s, unit(0, 0), x_lo, x_hi, area);
  m.E_T = 0.5 * (2 * affine_energy_density(b, s, unit(1, 1), x_lo, x_hi, area) +
                 2 * affine_energy_density(b, s, unit(2, 2), x_lo, x_hi, area));
  m.G_LT = 0.5 * (2 * affine_energy_density(b, s, unit(0, 1), x_lo, x_hi, area) +
                  2 * affine_energy_density(b, s, unit(0, 2), x_lo, x_hi, area));
  return m;
}

}  // namespace stem
