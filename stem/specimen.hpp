#pragma once
// A bonded-particle specimen: the packing turned into particles, materials and bonds of a
// sim::Simulation (docs/stem.md).
#include <string>

#include "sim/simulation.hpp"
#include "stem/cks.hpp"
#include "stem/grain.hpp"
#include "stem/packing.hpp"
#include "stem/tissue.hpp"

namespace stem {

// The two readings of the study's "bonded disk scale" (docs/physics.md, "two cautions").
enum class DiskReading { absolute_radius, scale_of_smaller_radius };

// The xylem's bond values along the grain (L); across it they are grain.*.ratio x these, and a
// bond at an angle to the axis takes Hankinson's formula (stem/grain.hpp). Other tissues take
// factors on them (MaterialSpec::tissues).
struct BondSpec {
  double kn = 0, ks = 0;            // N/m^3
  double sigma_max = 0, tau_max = 0;  // Pa
  DiskReading reading = DiskReading::absolute_radius;
  double disk = 0;                  // m (absolute) or - (scale)
  double contact_radius_factor = 1.6;  // bond if distance < factor (r_i + r_j)
  double damping_ratio = 0;         // viscous bond damping zeta (sim::BondModel::set_damping)
  // softening ratio lambda = delta_u / delta_0 of every bond (sim::BondParams::softening): 1 =
  // brittle. Kept on a finer packing: its bonds then soften over the same fraction of their
  // break stretch (so the fracture energy per bond area scales with the sphere radius, as the
  // snap energy already does: docs/parameters.md, "Finer packings").
  double softening = 1;
  // Every bond's compressive strength as a multiple of its own tensile strength (after Hankinson
  // and the scatter; sim::BondParams::sigma_c_max): 0 = no compressive failure.
  double compressive_strength_ratio = 0;
  // How a bond fails at that strength: false = it breaks (brittle), true = it crushes at a plateau
  // (sim::BondModel::crush_plateau). `bond.crushing` = "brittle" | "plateau".
  bool crush_plateau = false;
  // The bonds' friction angle phi_b, rad (sim::BondModel::tan_friction): a compressed bond's
  // shear strength rises by tan phi_b x its mean normal stress. 0 = none.
  double friction_angle = 0;
  // The particle radius these values belong to (m; 0 = the packing's own). A packing of
  // spheres of radius r gets k_n, k_s x (reference_radius / r) and an absolute disk radius
  // x (r / reference_radius), strengths unchanged: a geometrically similar bonded lattice
  // then has the same elastic moduli and strengths (docs/parameters.md, "Finer packings").
  double reference_radius = 0;
  GrainSpec grain;                  // across-grain ratios and Hankinson exponents (1 = isotropic)
  std::uint64_t scatter_seed = 1;   // of the Weibull strength scatter (TissueSpec::weibull_shape)
  BondSpec scaled_to(double particle_radius) const;
  double disk_radius(double ri, double rj) const {
    return reading == DiskReading::absolute_radius ? disk : disk * std::min(ri, rj);
  }
};

struct MaterialSpec {
  sim::Material stem{"cks", cks::density, cks::youngs, cks::poisson};
  sim::Material steel{"steel", cks::steel_density, cks::steel_youngs, cks::steel_poisson};
  sim::PairCoefficients stem_stem{cks::e_cks_cks, cks::mu_cks_cks, cks::mur_cks_cks};
  sim::PairCoefficients stem_steel{cks::e_cks_steel, cks::mu_cks_steel, cks::mur_cks_steel};
  // "bulk": sphere density scaled so the spheres carry the stem's real mass;
  // "particle": spheres have the bulk density (the packing then weighs less than the stem).
  bool mass_from_bulk = true;
  // The tissues: xylem is `stem` with the [bond] values; phloem and pith take their own
  // material (or the xylem's) and factors on the xylem's bond values.
  TissueSet tissues;
};

struct SpecimenInfo {
  int particles = 0, bonds = 0, layers = 0, per_layer = 0;
  double particle_density = 0;  // kg/m^3 actually given to the spheres
  double stem_mass = 0;         // kg
  double z_min = 0, z_max = 0;  // m, lowest / highest sphere surface
  // Axial Young's modulus of the bonded lattice under a uniform (affine) axial strain, Pa:
  // sum over bonds of A L^2 (k_n n_x^4 + k_s n_x^2 (1 - n_x^2)) / V (docs/parameters.md).
  // An upper bound: the real lattice relaxes below it (non-affine motion).
  double affine_axial_modulus = 0;
  // the bond parameters as built (after BondSpec::scaled_to)
  double particle_radius = 0, bond_kn = 0, bond_ks = 0, bond_disk_radius = 0;  // m, N/m^3, N/m^3, m
  double bond_sigma_max = 0, bond_tau_max = 0;  // Pa
  // The stem's volume a band sphere stands for, per unit of its own volume, over a coarse
  // sphere's (the band's lattice fills space more densely; 1 without a band): a sphere of radius
  // r stands for (r / particle_radius)^3 x band_fill of a coarse sphere's share of the stem.
  double band_fill = 1;
  std::string band;  // the refined band and its bond values, for the run log ("" = none)
  std::string band_warning;  // stem::band_toughness_warning's, for the run log ("" = none)
};

// How many bonds of each family join each pair of tissues (for the run log and the tests).
struct BondCensus {
  int by_family[3] = {0, 0, 0};                // GrainFamily
  int by_tissues[3][3] = {{0}};                // [lower tag][higher tag] (Tissue)
  // per family: N/m^3, Pa, Pa; the strengths over the bonds that can break (a refined band's join
  // zone never does: its strengths are x kJoinZoneStrengthFactor, docs/parameters.md)
  double mean_kn[3] = {0}, mean_sigma[3] = {0}, mean_tau[3] = {0};
  int never_break = 0;                         // the join zone's bonds, in by_family but not in the strengths' means
};
// The factor on the band's strengths of the bonds of its join zone (the joins, and the band's first
// and last layer): never reached, and finite in run.h5.
constexpr double kJoinZoneStrengthFactor = 1e12;
BondCensus bond_census(const sim::Simulation& s);
std::string describe_census(const BondCensus& c);

// The affine estimate above for any bond set (V: the volume the bonds span, m^3).
double affine_axial_modulus(const sim::BondModel& bonds, const sim::ParticleState& s, double volume);
// The same over the bonds with both ends in the slab x_lo <= x <= x_hi of a prism of the given
// cross-section (m^2).
double affine_axial_modulus_in(const sim::BondModel& bonds, const sim::ParticleState& s, double x_lo, double x_hi,
                               double section_area);

// Adds a packed specimen (material 0 = stem, 1 = steel) to an empty simulation. `bulk_volume`
// (m^3) is the solid's volume, for the sphere density; `section_area` (m^2), if positive, gives
// the affine axial modulus estimate over the bonds' axial span.
// A packing with a refined band needs the band's values (stem/lattice_transfer.hpp: band_bonds).
struct BandBonds;
SpecimenInfo build_specimen(sim::Simulation& s, const Packing& p, double bulk_volume, double section_area,
                            const MaterialSpec& mat, const BondSpec& bond, const BandBonds* band = nullptr);

// The spheres of the bonds that join a refined band to the coarse stem (both sides), as indices
// of s (built from p by build_specimen).
std::vector<int> join_spheres(const sim::Simulation& s, const Packing& p);
// The stem cylinder (pack_cylinder) as above, with its refined band if geo has one.
SpecimenInfo build_cylinder_specimen(sim::Simulation& s, const CylinderSpec& geo,
                                     const MaterialSpec& mat, const BondSpec& bond);

}  // namespace stem
