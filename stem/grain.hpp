#pragma once
// The stem as wood: bond properties that depend on the bond's angle to the grain (the stem's
// axis). Each property has an along-grain value P_L (the [bond] table) and an across-grain
// value P_T = ratio x P_L, and a bond at angle theta to the axis takes Hankinson's formula
// (docs/stem.md, "The stem as wood"; USDA Wood Handbook FPL-GTR-190, eq. 5-4):
//   P(theta) = P_L P_T / (P_L sin^n theta + P_T cos^n theta).
// An equal pair (ratio 1) is the isotropic lattice: P(theta) = P_L exactly, whatever n.
#include <cstdint>
#include <string>

#include "sim/types.hpp"

namespace stem {

double hankinson(double p_along, double p_across, double theta, double exponent);

// The angle in [0, pi/2] between the bond line d and the grain axis (unit vector).
double grain_angle(const sim::Vec3& d, const sim::Vec3& axis);

// The bond families of the O-grid packings, by angle: along the grain (theta < 15 deg, the
// fibre bonds), across it (theta > 75 deg, in the cross-section), and oblique between.
enum class GrainFamily : std::uint8_t { along = 0, oblique = 1, across = 2 };
GrainFamily grain_family(double theta);
const char* grain_family_name(GrainFamily f);

struct GrainProperty {
  double ratio = 1;     // P_T / P_L, in (0, 1]
  double exponent = 2;  // Hankinson's n, > 0
  double at(double p_along, double theta) const { return hankinson(p_along, ratio * p_along, theta, exponent); }
};

// The across-grain ratios and exponents of the five bond properties, and of the softening ratio
// lambda (sim::BondParams::softening): the fibres' toughness need not be the split's.
struct GrainSpec {
  GrainProperty kn, ks, sigma, tau, disk;
  GrainProperty softening;  // ratio lambda_T / lambda_L (1: every bond softens alike)
};

}  // namespace stem
