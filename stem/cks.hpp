#pragma once
// Caragana korshinskii stem (CKS) defaults from the source study (docs/physics.md; Cao et al. 2024,
// Front. Plant Sci. 15:1457243, Table 1 medium levels and the measured bulk properties).
// The scenario files repeat these values so a user sees and edits them there.
namespace stem::cks {
constexpr double density = 1014.0;        // kg/m^3
constexpr double poisson = 0.4;           // -
constexpr double youngs = 6.46e9;         // Pa, from the bending tests
constexpr double steel_density = 7850.0;  // kg/m^3
constexpr double steel_poisson = 0.3;
constexpr double steel_shear = 7.9e10;    // Pa
constexpr double steel_youngs = 2 * (1 + steel_poisson) * steel_shear;  // 2.054e11 Pa
// contact coefficients (table1 level 0)
constexpr double e_cks_steel = 0.46, mu_cks_steel = 0.31, mur_cks_steel = 0.25;
constexpr double e_cks_cks = 0.40, mu_cks_cks = 0.23, mur_cks_cks = 0.34;
}  // namespace stem::cks
