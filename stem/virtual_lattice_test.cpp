#include "stem/virtual_lattice_test.hpp"

#include <cmath>

namespace stem {

namespace {

struct Piece {
  sim::Simulation s;
  std::vector<sim::Vec3> x0;
  std::vector<char> boundary;
  double x_lo = 0, x_hi = 0, area = 0;
};

// The piece: the packing's spheres, its boundary (the two end layers and the outer ring) fixed.
void build_piece(Piece& P, const Packing& packing, double section_area, double length, const MaterialSpec& mat,
                 const BondSpec& bond_in) {
  BondSpec bond = bond_in;
  bond.sigma_max = bond.tau_max = 1e300;  // elastic only
  P.s = sim::Simulation{};
  P.s.settings.gravity.setZero();
  P.s.settings.local_damping = 0.7;
  P.s.settings.threads = 1;  // 340 spheres: one thread is fastest, and never oversubscribed
  build_specimen(P.s, packing, section_area * length, section_area, mat, bond);
  const int n = P.s.model.size();
  P.x0 = P.s.state.x;
  double xmin = 1e300, xmax = -1e300, rmax = 0;
  for (const auto& x : P.x0) {
    xmin = std::min(xmin, x.x());
    xmax = std::max(xmax, x.x());
    rmax = std::max(rmax, std::hypot(x.y(), x.z()));
  }
  P.boundary.assign(n, 0);
  const double tol = 1e-3 * packing.layer_thickness;
  for (int p = 0; p < n; ++p) {
    const auto& x = P.x0[p];
    if (x.x() < xmin + tol || x.x() > xmax - tol || std::hypot(x.y(), x.z()) > rmax - tol) {
      P.boundary[p] = 1;
      P.s.model.fix(p);
    }
  }
  P.x_lo = xmin - tol;
  P.x_hi = xmax + tol;
  P.area = section_area;
  P.s.prepare();
}

// Ramps the boundary to the strain eps over `ramp` steps, holds it for `hold` steps; returns
// 2 W / (V |eps|^2 scale) with W the stored bond energy.
double relaxed_modulus(Piece& P, const Eigen::Matrix3d& eps, double scale, int ramp, int hold, double& residual,
                       BondLoad& load) {
  const int n = P.s.model.size();
  const double T = ramp * P.s.dt;
  for (int k = 0; k < ramp + hold; ++k) {
    for (int p = 0; p < n; ++p)
      if (P.boundary[p]) {
        P.s.state.v[p] = k < ramp ? sim::Vec3(eps * P.x0[p] / T) : sim::Vec3::Zero();
        P.s.state.w[p].setZero();
      }
    P.s.step();
  }
  residual = 0;
  for (int p = 0; p < n; ++p)
    if (!P.boundary[p]) residual = std::max(residual, P.s.state.v[p].norm());
  const double W = sim::bond_energy(P.s.bond_model, P.s.bonds) / (P.area * (P.x_hi - P.x_lo));
  const double modulus = 2 * W / scale;
  // the macroscopic stress: modulus x the strain component (e, or gamma for shear)
  const double stress = modulus * std::sqrt(scale);
  const auto& b = P.s.bond_model;
  for (int k = 0; k < b.size(); ++k) {
    if (P.boundary[b.i[k]] && P.boundary[b.j[k]]) continue;
    const int f = static_cast<int>(grain_family(b.grain_angle[k]));
    // the stresses as the kernel wrote them before (in float), so the derived set keeps its bits
    const sim::BondStress st = sim::bond_stress(b, P.s.bonds, k);
    load.sigma[f] = std::max(load.sigma[f], static_cast<double>(static_cast<float>(st.sigma)) / stress);
    load.tau[f] = std::max(load.tau[f], static_cast<double>(static_cast<float>(st.tau)) / stress);
  }
  return modulus;
}

}  // namespace

VirtualLatticeResult virtual_lattice_test(const Packing& packing, double section_area, const MaterialSpec& mat,
                                          const BondSpec& bond) {
  VirtualLatticeResult r;
  const double e = 1e-5;
  const int ramp = 3000, hold = 6000;
  r.steps = ramp + hold;
  auto strain = [&](int a, int c) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    m(a, c) = m(c, a) = a == c ? e : 0.5 * e;  // gamma = e for a != c
    return m;
  };
  double res = 0;
  const double length = packing.layers * packing.layer_thickness;
  auto run = [&](int a, int c, BondLoad& load) {
    Piece P;
    build_piece(P, packing, section_area, length, mat, bond);
    if (a == 0 && c == 0) r.affine = affine_moduli(P.s.bond_model, P.s.state, P.x_lo, P.x_hi, P.area);
    double here = 0;
    const double m = relaxed_modulus(P, strain(a, c), e * e, ramp, hold, here, load);
    res = std::max(res, here);
    return m;
  };
  r.relaxed.E_L = run(0, 0, r.along);
  r.relaxed.E_T = 0.5 * (run(1, 1, r.across) + run(2, 2, r.across));
  r.relaxed.G_LT = 0.5 * (run(0, 1, r.shear_LT) + run(0, 2, r.shear_LT));
  r.G_TT = run(1, 2, r.shear_TT);
  r.residual_speed = res;
  return r;
}

VirtualLatticeResult virtual_lattice_test(const CylinderSpec& geo_in, const MaterialSpec& mat, const BondSpec& bond) {
  CylinderSpec geo = geo_in;
  geo.length = 20 * geo.layer_pitch;
  return virtual_lattice_test(pack_cylinder(geo), sim::kPi * 0.25 * geo.diameter * geo.diameter, mat, bond);
}

}  // namespace stem
