#pragma once
// The stem-as-wood bond set derived from the lab values, not tuned by trial (docs/parameters.md,
// "The wood set"). On the standard stem packing, with affine lattice moduli (stem/lattice_moduli):
//  - k_T / k_L (both springs) so that E_T / E_L is the chosen stiffness ratio (no transverse
//    modulus is published: the centre of the Wood Handbook's hardwood range), and k_L so that
//    the lattice as a Timoshenko beam has the measured bending slope (E_L a little above the
//    apparent modulus); k_s / k_n = 1 / (2 (1 + nu)) along the grain, as before. The
//    affine moduli are corrected by the relaxation a virtual test of the lattice measures;
//  - sigma_L: the outermost fibre bond breaks at the measured bending peak moment (as before);
//  - sigma_T: the most loaded across-grain bond breaks at the Brazilian splitting stress
//    2 F_c / (pi D L) in transverse tension;
//  - tau_L: under the shear test's stress F_s / (2 pi D^2 / 4) (two shear planes) the most
//    loaded fibre bond reaches its shear strength; tau_T: the most loaded across bond neither at
//    that LT shear nor at the in-plane shear of the Brazilian disc's centre (2 S_T), whichever
//    asks more. Each is a first-break criterion on the bond stresses per unit macroscopic stress
//    that the virtual test of the relaxed lattice measures (stem/virtual_lattice_test).
#include <string>

#include "stem/lattice_moduli.hpp"
#include "stem/packing.hpp"
#include "stem/specimen.hpp"
#include "stem/virtual_lattice_test.hpp"

namespace stem {

struct WoodTargets {
  double modulus = 6.46e9;          // Pa, E_L from the bending slope
  double poisson = 0.4;             // -, for k_s / k_n along the grain
  double stiffness_ratio = 0.1;     // E_T / E_L (Wood Handbook: E_L/E_R 6-8, E_L/E_T 12-15 for hardwoods)
  double bending_peak = 115.67;     // N
  double span = 80e-3;              // m
  double compression_peak = 1278.27;  // N, on a segment of
  double compression_length = 20e-3;  // m
  double shear_peak = 322.32;       // N, double shear
  double diameter = 6e-3;           // m
  double exponent = 2;              // Hankinson's n for every property
};

struct WoodDerivation {
  BondSpec bond;                    // the derived set (L values, ratios, exponents)
  LatticeModuli moduli;             // the relaxed lattice's, as the derivation predicts them
  LatticeModuli relaxation;         // relaxed / affine of each modulus (the virtual test)
  LatticeModuli measured;           // the virtual test of the derived set (scaled to the final k_L)
  VirtualLatticeResult virtual_test;  // the last virtual test, at the affine k_L
  double splitting_stress = 0;      // Pa, 2 F_c / (pi D L)
  double shear_stress = 0;          // Pa, F_s / (2 pi D^2 / 4)
  double bending_moment = 0;        // N m, F S / 4
  double z_fibre = 0, axial_length = 0;  // m, the outermost fibre bond
  double tau_T_from_LT = 0, tau_T_from_TT = 0;  // Pa, the two requirements on tau_T
  double shear_correction = 0;      // -, the shear deflection / the bending deflection at the span
  std::string report() const;       // the derivation, step by step, with units
};

// `base`: the packing and disk radius (its k and strength values are replaced).
WoodDerivation derive_wood(const CylinderSpec& packing, const BondSpec& base, const WoodTargets& t);

}  // namespace stem
