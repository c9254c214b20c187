#pragma once
// Carrying a scenario's bond values from the reference lattice (the standard stem O-grid with
// spheres of bond.reference_particle_radius) to a finer polar lattice: the dog-bone's, and the
// refined band across a cut stem (docs/parameters.md, "Finer packings" and "The refined band").
#include "stem/specimen.hpp"

namespace stem {

// The values carried to a finer lattice: k_n, k_s scaled so that its affine axial modulus over
// the slab x_lo..x_hi equals the reference lattice's, then sigma_max, tau_max by
// (k_n h)_fine / (k_n L)_reference, so that it fails at the same uniform axial strain
// (h: the fine lattice's layer pitch, L: the reference's).
struct LatticeTransfer {
  BondSpec bond;                                   // scaled to the fine spheres (reference_radius 0)
  double modulus_reference = 0, modulus_fine = 0;  // Pa, affine, before the correction
  double stiffness_factor = 1, strength_factor = 1;  // on the given k_n, k_s and on its strengths
  double reference_kL = 0;                         // (k_n L) of the reference's axial bonds, N/m^2
  // carry_to_lattice_moduli only: the reference's moduli and the fine lattice's after the match (Pa)
  double E_L = 0, E_T = 0, G_LT = 0, fine_E_L = 0, fine_E_T = 0, fine_G_LT = 0;
  double shear_stiffness_factor = 1, across_ratio_factor = 1;  // on the given k_s and across ratios
  // on the given tau_max and the across-grain sigma_max (strength_factor: on sigma_max along it)
  double shear_strength_factor = 1, across_strength_factor = 1;
};

// The materials with the xylem alone (no phloem, no pith factors): the reference lattice's.
MaterialSpec xylem_only(const MaterialSpec& m);

// `reference_materials`: the material the reference lattice is built of (the xylem's alone for
// a machined dog-bone). Throws sim::UserError if the slab holds no bond.
LatticeTransfer carry_to_lattice(const BondSpec& given, const MaterialSpec& reference_materials,
                                 const Packing& fine, double x_lo, double x_hi, double section_area);

// As carry_to_lattice, but matching the reference's three affine moduli E_L, E_T and G_LT
// (stem/lattice_moduli.hpp), not E_L alone: a cut loads its band across the grain and in shear,
// and the band's polar lattice, with its diagonal bonds, is 1.5 times stiffer there than the
// O-grid at equal E_L. Newton's method on three factors: on k_n and k_s along the grain and on
// both across-grain stiffness ratios. Strengths then so that the most loaded bond breaks at the
// reference's macroscopic stress (affine levers): sigma_max along the grain under an axial
// strain (the rule above, to round-off), tau_max under an LT shear, sigma_max across the grain
// under a transverse strain. Throws sim::UserError if it does not converge.
LatticeTransfer carry_to_lattice_moduli(const BondSpec& given, const MaterialSpec& reference_materials,
                                        const Packing& fine, double x_lo, double x_hi, double section_area);

// The bond values of a stem with a refined band (CylinderSpec::band): the band's bonds carried
// by carry_to_lattice_moduli from the xylem's reference lattice; the bonds that join the band to
// the coarse stem take the band's values x `interface_factor` on k_n and k_s, fixed so that the
// joined stem stores the uniform stem's affine strain energy under an axial strain (the sums
// over all bonds of the energy density of lattice_moduli.hpp). The joins and the bonds of the
// band's first and last layer never break (the join zone: build_specimen).
struct BandBonds {
  LatticeTransfer band;
  double interface_factor = 1;  // on both k_n and k_s: a second factor to balance the LT shear too comes out negative
  // On the softening ratio lambda of the band's own bonds (1: as given). A brittle lattice's
  // toughness grows with its spheres, K_IC ~ sigma sqrt(R) (Potyondy & Cundall 2004, sec. 3.3),
  // so G = K_IC^2 / E ~ sigma^2 R / E: at the levers' equal strength the band's spheres of radius
  // r would make a crack r / R as cheap as in the coarse stem. A bond that softens linearly to zero
  // at lambda x its strength absorbs lambda x a brittle one's energy, so lambda x R / r gives the
  // band the coarse stem's fracture energy (Bazant & Oh's crack band rule, 1983: the softening
  // scaled with the element size). BandSpec::match_fracture_energy = false leaves it at 1.
  double toughness_factor = 1;
  double shear_energy_ratio = 1;  // the joined stem's affine LT shear energy / the uniform stem's
  double band_layer_pitch = 0;  // h, m
  int interface_bonds = 0;
};
BandBonds band_bonds(const CylinderSpec& geo, const MaterialSpec& mat, const BondSpec& given);
std::string describe_band(const Packing& p, const BandBonds& b);

// A warning, or "" when there is none: the crack band rule (toughness_factor > 1) on a stem whose
// splits already soften (lambda_T = given.softening x its across-grain ratio > 1) makes the
// band's across-grain bonds soften over lambda_T x toughness_factor, and a band that ductile was
// measured to crush at a plateau and densify instead of splitting (the crushing stem, lambda_T 8,
// 17.7 in a 6-ring band: its radial compression 18 % above the coarse stem's peak and no split;
// with stem.band_fracture_energy = "brittle" it split within 8 %; docs/machine.md, "What that
// check confounds, and the band's own response"). The tough-fibre stem's lambda_T 1 (2.2 in the
// band) split within 11 %.
std::string band_toughness_warning(const BondSpec& given, double toughness_factor);

}  // namespace stem
