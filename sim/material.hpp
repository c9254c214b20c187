#pragma once
// Materials and the mixing of a material pair into contact coefficients: the one place where
// pair properties are formed (docs/physics.md, "Contact laws").
#include <string>
#include <vector>

#include "sim/rolling_resistance.hpp"
#include "sim/types.hpp"

namespace sim {

struct Material {
  std::string name;
  double density = 0;   // kg/m^3
  double youngs = 0;    // Pa
  double poisson = 0;   // -
  double shear_modulus() const { return youngs / (2.0 * (1.0 + poisson)); }
};

// Coefficients that belong to a pair of materials (EDEM "interaction" table).
struct PairCoefficients {
  double restitution = 0.5;      // e, -
  double static_friction = 0.5;  // mu_s, -
  double rolling_friction = 0.0; // mu_r, -
  RollingModel rolling_model = RollingModel::constant_torque;  // sim/rolling_resistance.hpp
};

// Everything the Hertz-Mindlin law needs for one material pair, precomputed.
struct PairProps {
  double e_star = 0;   // E*, Pa
  double g_star = 0;   // G*, Pa
  double beta = 0;     // damping ratio from e, negative for e < 1
  double mu_s = 0;
  double mu_r = 0;
  RollingModel rolling = RollingModel::constant_torque;
};

// 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2 ; 1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2
// beta = ln(e) / sqrt(ln(e)^2 + pi^2)
PairProps mix(const Material& a, const Material& b, const PairCoefficients& c);

class MaterialTable {
 public:
  int add(const Material& m);                       // returns the material id
  int find(const std::string& name) const;          // -1 if absent
  void set_pair(int a, int b, const PairCoefficients& c);
  const Material& operator[](int id) const { return materials_[id]; }
  int size() const { return static_cast<int>(materials_.size()); }
  // Mixed properties of the pair (a, b), as finalize() formed them (no check here: it is on
  // the contact hot path; Simulation::prepare refuses a run in which an unset pair can touch).
  const PairProps& pair(int a, int b) const { return props_[a * size() + b]; }
  bool has_pair(int a, int b) const { return coeff_set_[a * size() + b] != 0; }
  // Throws a UserError naming both materials if the pair (a, b) has no coefficients: an unset
  // pair would otherwise get E* = 0, that is no contact force at all.
  void require_pair(int a, int b) const;
  void finalize();  // forms every PairProps; call after all materials and pairs are set
  // Some pair resists rolling with a spring (RollingModel::elastic_plastic): the contacts then
  // keep a rolling torque as history.
  bool any_rolling_spring() const;

 private:
  std::vector<Material> materials_;
  std::vector<PairCoefficients> coeffs_;
  std::vector<char> coeff_set_;
  std::vector<PairProps> props_;
};

}  // namespace sim
