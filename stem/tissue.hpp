#pragma once
// The stem's tissues (docs/stem.md, "Tissues"): the packing tags each sphere xylem (the wood),
// phloem (the outer ring: the bark) or pith (the central cell). Each tissue has its own contact
// material (density, E, nu) and bond values as factors on the xylem's, and optional Weibull
// scatter of its bonds' strengths.
#include <cstdint>
#include <optional>
#include <string>

#include "sim/material.hpp"
#include "stem/packing.hpp"

namespace stem {

// Factors on the xylem's bond values ([bond] and its across-grain ratios), in (0, 1]: a tissue
// is no stiffer or stronger than the wood.
struct TissueBondFactors {
  double kn = 1, ks = 1, sigma = 1, tau = 1;
};

struct TissueSpec {
  std::optional<sim::Material> material;  // empty: the xylem's material ([material.stem])
  TissueBondFactors bond;
  double weibull_shape = 0;                // m of the bond strengths; 0 = no scatter
};

struct TissueSet {
  TissueSpec xylem, phloem, pith;  // xylem: only weibull_shape is read (its values are [bond])
  const TissueSpec& of(Tissue t) const { return t == Tissue::phloem ? phloem : t == Tissue::pith ? pith : xylem; }
};

const char* tissue_name(Tissue t);

// A bond between two tissues (one rule, docs/stem.md): stiffness factors combine as two
// half-bonds in series (harmonic mean), strength factors take the weaker side (minimum).
// Equal tissues give their own factors exactly.
TissueBondFactors bond_factors_between(const TissueBondFactors& a, const TissueBondFactors& b);

// Weibull strength factor of one bond: X = lambda (-ln(1 - U))^(1/m), lambda = 1 / Gamma(1 + 1/m),
// so the mean is 1 and the coefficient of variation sqrt(Gamma(1 + 2/m) / Gamma(1 + 1/m)^2 - 1).
// U comes from a hash of (seed, id_i, id_j): the same bond gets the same factor for the same
// seed, whatever the order the bonds are made in and whatever the thread count.
double weibull_strength_factor(double shape, std::uint64_t seed, std::int64_t id_i, std::int64_t id_j);
double weibull_cv(double shape);  // the distribution's coefficient of variation

}  // namespace stem
