// A bonded chain as a cantilever: tip deflection against Euler-Bernoulli for the bond's
// bending stiffness, EI = k_n I_b L (a bond turns by M / (k_n I_b) over its length L).
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"

TEST_CASE("Bonded chain cantilever deflects as Euler-Bernoulli predicts (3 %)", "[bond][beam]") {
  sim::Simulation s;
  testing::two_materials(s, 0.5, 0.3, 0.0);
  const int n_bonds = 20;
  const double r = 0.5e-3, L = 1.02e-3;
  for (int k = 0; k <= n_bonds; ++k) testing::add_sphere(s, r, {k * L, 0, 0});
  const sim::BondParams bp{1e12, 1e12, 1e12, 1e12, 0.5e-3};  // unbreakable here
  for (int k = 0; k < n_bonds; ++k) s.bond_model.add(k, k + 1, bp);
  s.bond_model.build_csr(s.model.size());
  s.bonds.init(s.bond_model, s.state);
  s.model.fix(0);  // the clamp
  s.settings.gravity.setZero();
  s.settings.local_damping = 0.5;  // quasi-static helper: we want the static deflection
  const double P = 1e-3;           // N at the tip, along -z
  s.external_force.assign(s.model.size(), sim::Vec3::Zero());
  s.external_force.back() = {0, 0, -P};
  s.prepare();
  const double I = sim::kPi * std::pow(bp.radius, 4) / 4, A = sim::kPi * bp.radius * bp.radius;
  const double EI = bp.kn * I * L;
  const double len = n_bonds * L;
  // Euler-Bernoulli tip deflection, plus the (small) shear-spring part N P / (k_s A)
  const double bending = P * len * len * len / (3 * EI);
  const double shear = n_bonds * P / (bp.ks * A);
  double prev = 0;
  for (int it = 0; it < 400; ++it) {
    for (int k = 0; k < 1000; ++k) s.step();
    const double d = -s.state.x.back().z();
    if (it > 20 && std::abs(d - prev) < 1e-7 * d) break;
    prev = d;
  }
  const double tip = -s.state.x.back().z();
  INFO("tip " << tip << " m, Euler-Bernoulli " << bending << " m (+ shear " << shear << " m)");
  CHECK(shear < 0.01 * bending);
  CHECK(tip == Approx(bending + shear).epsilon(0.03));
  CHECK(tip / (0.01 * len) < 1.0);  // small deflection: the linear theory applies
}
