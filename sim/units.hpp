#pragma once
// Quantities with units, as scenario files write them: a bare number is SI; a string is
// "<number> <unit>", e.g. "80 mm", "15 mm/min", "6.46 GPa". Units are checked against the
// dimension the key expects.
#include <string>

namespace sim {

enum class Dim { dimensionless, length, time, mass, force, pressure, stiffness_per_area,
                 velocity, acceleration, density, torque, angle, frequency };

const char* si_unit(Dim d);
// Throws std::invalid_argument with a message that lists the allowed units.
double parse_quantity(const std::string& text, Dim d);
double unit_factor(const std::string& unit, Dim d);  // throws as above

}  // namespace sim
