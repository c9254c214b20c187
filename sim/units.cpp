#include "sim/units.hpp"

#include <cstdlib>
#include <map>
#include <stdexcept>
#include <vector>

namespace sim {

namespace {
struct UnitDef { const char* name; double factor; };
const std::map<Dim, std::vector<UnitDef>>& table() {
  static const std::map<Dim, std::vector<UnitDef>> t = {
      {Dim::dimensionless, {{"", 1}, {"-", 1}, {"%", 0.01}}},
      {Dim::length, {{"m", 1}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}}},
      {Dim::time, {{"s", 1}, {"ms", 1e-3}, {"us", 1e-6}, {"ns", 1e-9}, {"min", 60}}},
      {Dim::mass, {{"kg", 1}, {"g", 1e-3}}},
      {Dim::force, {{"N", 1}, {"kN", 1e3}, {"mN", 1e-3}}},
      {Dim::pressure, {{"Pa", 1}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}, {"N/m^2", 1}, {"N/mm^2", 1e6}}},
      {Dim::stiffness_per_area, {{"N/m^3", 1}, {"N/mm^3", 1e9}, {"Pa/m", 1}, {"GPa/m", 1e9}}},
      {Dim::velocity, {{"m/s", 1}, {"mm/s", 1e-3}, {"mm/min", 1e-3 / 60}, {"m/min", 1.0 / 60}}},
      {Dim::acceleration, {{"m/s^2", 1}}},
      {Dim::density, {{"kg/m^3", 1}, {"g/cm^3", 1e3}}},
      {Dim::torque, {{"N m", 1}, {"N*m", 1}, {"Nm", 1}}},
      {Dim::angle, {{"rad", 1}, {"deg", 3.14159265358979323846 / 180}}},
      {Dim::frequency, {{"Hz", 1}, {"rpm", 1.0 / 60}, {"rad/s", 1.0 / (2 * 3.14159265358979323846)}}},
  };
  return t;
}
std::string allowed(Dim d) {
  std::string s;
  for (const auto& u : table().at(d))
    if (*u.name) s += (s.empty() ? "" : ", ") + std::string(u.name);
  return s.empty() ? "none (a plain number)" : s;
}
}  // namespace

const char* si_unit(Dim d) { return table().at(d).front().name; }

double unit_factor(const std::string& unit, Dim d) {
  for (const auto& u : table().at(d))
    if (unit == u.name) return u.factor;
  throw std::invalid_argument("unit '" + unit + "' is not a unit of this quantity (allowed: " + allowed(d) + ")");
}

double parse_quantity(const std::string& text, Dim d) {
  const char* s = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s) throw std::invalid_argument("'" + text + "' does not start with a number");
  std::string unit(end);
  const auto a = unit.find_first_not_of(' ');
  unit = a == std::string::npos ? "" : unit.substr(a, unit.find_last_not_of(' ') - a + 1);
  return v * unit_factor(unit, d);
}

}  // namespace sim
