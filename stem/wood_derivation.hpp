#pragma once
// The stem-as-wood bond set derived from the lab values, not tuned by trial (docs/parameters.md,
// "The wood set"). On the standard stem packing, with affine lattice moduli (stem/lattice_moduli):
//  - k_T / k_L (both springs) so that E_T / E_L is the chosen stiffness ratio (no transverse
//    modulus is published: the centre of the Wood Handbook's hardwood range), and k_L so that
//    E_L is the bending modulus; k_s / k_n = 1 / (2 (1 + nu)) along the grain, as before;
//  - sigma_L: the outermost fibre bond breaks at the measured bending peak moment (as before);
//  - sigma_T: the most loaded across-grain bond breaks at the Brazilian splitting stress
//    2 F_c / (pi D L) in uniform transverse tension;
//  - tau_L and tau_T: under the cross-grain shear stress of the shear test, F_s / (2 pi D^2 / 4)
//    (two shear planes), the most loaded along-grain and across-grain bonds reach their shear
//    strengths. Each strength is a first-break criterion under the uniform (affine) strain.
#include <string>

#include "stem/lattice_moduli.hpp"
#include "stem/packing.hpp"
#include "stem/specimen.hpp"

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
  LatticeModuli moduli;             // affine, with the derived set
  double splitting_stress = 0;      // Pa, 2 F_c / (pi D L)
  double shear_stress = 0;          // Pa, F_s / (2 pi D^2 / 4)
  double bending_moment = 0;        // N m, F S / 4
  double z_fibre = 0, axial_length = 0, across_lever = 0, along_shear_lever = 0, across_shear_lever = 0;  // m
  std::string report() const;       // the derivation, step by step, with units
};

// `base`: the packing and disk radius (its k and strength values are replaced).
WoodDerivation derive_wood(const CylinderSpec& packing, const BondSpec& base, const WoodTargets& t);

}  // namespace stem
