#pragma once
#include <string>
// The three-point bending test (docs/physics.md, "The five physical tests"): the stem on two
// cylindrical supports `span` apart, a cylindrical indenter driven down at mid-span.
#include "stem/lab_test.hpp"

namespace stem {

LabRig build_bending_rig(const LabSetup& setup);
std::string describe_bending_rig(const LabSetup& s);  // the rig in words (stem/lab_registry.hpp)

// y = F S^3 / (48 E J), J = pi D^4 / 64  ->  E = slope S^3 / (48 J)
double apparent_modulus(double slope, double span, double diameter);
// The slope that a beam of modulus E would show: 48 E J / S^3 (N/m).
double beam_slope(double modulus, double span, double diameter);

}  // namespace stem
