#include "stem/grain.hpp"

#include <algorithm>
#include <cmath>

namespace stem {

// Hankinson's formula, USDA Wood Handbook FPL-GTR-190 (2010), eq. 5-4:
//   N = P Q / (P sin^n theta + Q cos^n theta), P along the grain, Q across it.
double hankinson(double p_along, double p_across, double theta, double n) {
  if (p_along == p_across) return p_along;  // isotropic, exactly (the old lattice bit for bit)
  const double s = std::abs(std::sin(theta)), c = std::abs(std::cos(theta));
  return p_along * p_across / (p_along * std::pow(s, n) + p_across * std::pow(c, n));
}

double grain_angle(const sim::Vec3& d, const sim::Vec3& axis) {
  const double c = std::min(1.0, std::abs(d.normalized().dot(axis)));
  return std::acos(c);
}

GrainFamily grain_family(double theta) {
  const double deg = theta * 180 / sim::kPi;
  return deg < 15 ? GrainFamily::along : deg > 75 ? GrainFamily::across : GrainFamily::oblique;
}

const char* grain_family_name(GrainFamily f) {
  switch (f) {
    case GrainFamily::along: return "along";
    case GrainFamily::oblique: return "oblique";
    case GrainFamily::across: return "across";
  }
  return "?";
}

}  // namespace stem
