#pragma once
// The affine (Voigt) elastic constants of a bonded lattice: every bond follows a uniform strain
// eps, stretching by L (n . eps . n) and shearing by L |eps n - (n . eps . n) n|, and the strain
// energy density is (docs/stem.md, "Lattice moduli")
//   W = sum_bonds A L^2 [k_n (n.eps.n)^2 + k_s |eps n - (n.eps.n) n|^2] / (2 V).
// E_L = 2 W(eps = x x^T), E_T the mean of the y and z values, G_LT = 2 W / gamma^2 for the
// engineering shear gamma = 2 eps_xy. These are upper bounds: the real lattice relaxes below them
// (non-affine motion; about 3 % for E_L, docs/parameters.md).
#include <Eigen/Dense>

#include "sim/bonds.hpp"
#include "sim/particles.hpp"

namespace stem {

struct LatticeModuli {
  double E_L = 0, E_T = 0, G_LT = 0;  // Pa
};

// A unit strain: eps_aa = 1 (a == c), or an engineering shear gamma_ac = 2 eps_ac = 1.
Eigen::Matrix3d unit_strain(int a, int c);
// One bond's share of 2 W V: A L^2 [k_n (n.eps.n)^2 + k_s |eps n - (n.eps.n) n|^2] (N m per eps^2).
double affine_bond_energy(const sim::BondModel& b, const sim::ParticleState& s, int k, const Eigen::Matrix3d& eps);
// W for the given strain over the bonds with both ends in x_lo <= x <= x_hi; V = section x span.
double affine_energy_density(const sim::BondModel& b, const sim::ParticleState& s, const Eigen::Matrix3d& eps,
                             double x_lo, double x_hi, double section_area);
LatticeModuli affine_moduli(const sim::BondModel& b, const sim::ParticleState& s, double x_lo, double x_hi,
                            double section_area);

}  // namespace stem
