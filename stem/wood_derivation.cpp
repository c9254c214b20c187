#include "stem/wood_derivation.hpp"

#include <cmath>
#include <sstream>

namespace stem {

namespace {

struct Lattice {
  sim::Simulation s;
  double x_lo = 0, x_hi = 0, area = 0;
};

// A 20-layer piece of the stem with k_L = 1 N/m^3 (k_s along = k_s_over_kn) and the given
// across-grain stiffness ratio; the moduli are then linear in k_L.
void build(Lattice& L, const CylinderSpec& geo_in, const BondSpec& base, double ks_over_kn, double ratio, double n) {
  CylinderSpec geo = geo_in;
  geo.length = 20 * geo.layer_pitch;
  BondSpec b = base;
  b.kn = 1;
  b.ks = ks_over_kn;
  b.sigma_max = b.tau_max = 1;
  b.grain = GrainSpec{};
  b.grain.kn = b.grain.ks = {ratio, n};
  b.grain.sigma.exponent = b.grain.tau.exponent = b.grain.disk.exponent = n;
  MaterialSpec m;  // one tissue: the xylem's lattice
  L.s = sim::Simulation{};
  build_cylinder_specimen(L.s, geo, m, b);
  // the interior: one pitch clear of the end layers
  L.x_lo = -0.5 * geo.length + geo.layer_pitch;
  L.x_hi = 0.5 * geo.length - geo.layer_pitch;
  L.area = sim::kPi * 0.25 * geo.diameter * geo.diameter;
}

}  // namespace

WoodDerivation derive_wood(const CylinderSpec& geo, const BondSpec& base, const WoodTargets& t) {
  if (!(t.stiffness_ratio > 0 && t.stiffness_ratio < 1)) throw sim::UserError("E_T / E_L must be in (0, 1)");
  const double ks_over_kn = 1.0 / (2 * (1 + t.poisson));
  // 1. k_T / k_L by bisection (in log) on the affine E_T / E_L
  double lo = 1e-4, hi = 1.0;
  Lattice L;
  for (int it = 0; it < 60; ++it) {
    const double mid = std::sqrt(lo * hi);
    build(L, geo, base, ks_over_kn, mid, t.exponent);
    const LatticeModuli m = affine_moduli(L.s.bond_model, L.s.state, L.x_lo, L.x_hi, L.area);
    (m.E_T / m.E_L < t.stiffness_ratio ? lo : hi) = mid;
  }
  const double ratio = std::sqrt(lo * hi);
  build(L, geo, base, ks_over_kn, ratio, t.exponent);
  const LatticeModuli unit = affine_moduli(L.s.bond_model, L.s.state, L.x_lo, L.x_hi, L.area);
  WoodDerivation d;
  d.bond = base;
  d.bond.kn = t.modulus / unit.E_L;  // 2. E_L = the bending modulus
  d.bond.ks = ks_over_kn * d.bond.kn;
  d.moduli = {t.modulus, unit.E_T * d.bond.kn, unit.G_LT * d.bond.kn};
  // the levers of the most loaded bond of each family under each uniform strain
  const auto& b = L.s.bond_model;
  const auto& x = L.s.state.x;
  for (int k = 0; k < b.size(); ++k) {
    const sim::Vec3 dv = x[b.j[k]] - x[b.i[k]];
    const double len = dv.norm();
    const sim::Vec3 nv = dv / len;
    const sim::Vec3 mid = 0.5 * (x[b.i[k]] + x[b.j[k]]);
    const GrainFamily f = grain_family(b.grain_angle[k]);
    if (f == GrainFamily::along) {
      d.z_fibre = std::max(d.z_fibre, std::abs(mid.z()));
      d.axial_length = std::max(d.axial_length, len);
      // under gamma_xy = 1 the tangential stretch is len / 2 along y (and so for xz)
      d.along_shear_lever = std::max(d.along_shear_lever, 0.5 * len);
    } else if (f == GrainFamily::across) {
      // stretch under a unit transverse strain (y or z): len n_y^2; k_n relative to k_L
      const double ny2 = std::max(nv.y() * nv.y(), nv.z() * nv.z());
      d.across_lever = std::max(d.across_lever, b.kn[k] * len * ny2);
      // shear under gamma_xy = 1 (or xz): |eps n - (n.eps.n) n| len, with the bond's own k_s
      for (int c : {1, 2}) {
        Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
        e(0, c) = e(c, 0) = 0.5;
        const sim::Vec3 en = e * nv;
        const double tang = (en - nv.dot(en) * nv).norm();
        d.across_shear_lever = std::max(d.across_shear_lever, b.ks[k] / ks_over_kn * len * tang);
      }
    }
  }
  // 3. sigma_L: sigma = k_n kappa L (z + R_B) at M = F S / 4, kappa = M / (E J) (docs/parameters.md)
  const double J = sim::kPi * std::pow(t.diameter, 4) / 64;
  d.bending_moment = t.bending_peak * t.span / 4;
  const double rb = base.disk_radius(geo.particle_radius, geo.particle_radius);
  d.bond.sigma_max = d.bond.kn * d.axial_length * d.bending_moment * (d.z_fibre + rb) / (t.modulus * J);
  // 4. sigma_T: the across bond's stress k_T L n_y^2 eps_T at eps_T = S_T / E_T
  d.splitting_stress = 2 * t.compression_peak / (sim::kPi * t.diameter * t.compression_length);
  const double sigma_T = d.bond.kn * d.across_lever * d.splitting_stress / d.moduli.E_T;
  // 5. tau_L, tau_T: k_s x the tangential stretch at gamma = tau_S / G_LT
  d.shear_stress = t.shear_peak / (2 * sim::kPi * t.diameter * t.diameter / 4);
  const double gamma = d.shear_stress / d.moduli.G_LT;
  d.bond.tau_max = d.bond.ks * d.along_shear_lever * gamma;
  const double tau_T = d.bond.ks * d.across_shear_lever * gamma;
  d.bond.grain = GrainSpec{};
  d.bond.grain.kn = d.bond.grain.ks = {ratio, t.exponent};
  d.bond.grain.sigma = {sigma_T / d.bond.sigma_max, t.exponent};
  d.bond.grain.tau = {tau_T / d.bond.tau_max, t.exponent};
  d.bond.grain.disk = {1.0, t.exponent};
  return d;
}

std::string WoodDerivation::report() const {
  std::ostringstream o;
  o.precision(4);
  const auto& g = bond.grain;
  o << "stiffness: k_T / k_L = " << g.kn.ratio << " (both springs) gives E_T / E_L = " << moduli.E_T / moduli.E_L
    << "; k_n,L = " << bond.kn << " N/m^3, k_s,L = " << bond.ks << " N/m^3\n"
    << "affine moduli: E_L " << moduli.E_L / 1e9 << " GPa, E_T " << moduli.E_T / 1e9 << " GPa, G_LT "
    << moduli.G_LT / 1e9 << " GPa\n"
    << "sigma_L = " << bond.sigma_max / 1e6 << " MPa: the fibre bond at z = " << z_fibre * 1e3
    << " mm (length " << axial_length * 1e3 << " mm) at M = " << bending_moment << " N m\n"
    << "sigma_T = " << g.sigma.ratio * bond.sigma_max / 1e6 << " MPa (ratio " << g.sigma.ratio
    << "): the splitting stress " << splitting_stress / 1e6 << " MPa on the most stretched across bond\n"
    << "tau_L = " << bond.tau_max / 1e6 << " MPa, tau_T = " << g.tau.ratio * bond.tau_max / 1e6 << " MPa (ratio "
    << g.tau.ratio << "): the shear stress " << shear_stress / 1e6 << " MPa (two planes) at gamma = "
    << shear_stress / moduli.G_LT << "\n"
    << "Hankinson exponent n = " << g.kn.exponent << " for every property; disk radius ratio 1";
  return o.str();
}

}  // namespace stem
