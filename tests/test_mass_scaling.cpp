// Density scaling (sim::SolverSettings::mass_scaling, docs/engine.md "Density scaling"): the step
// grows by sqrt(s), the dampers keep their ratios, and gravity still acts on the true mass, so a
// load cell under a hanging chain reads its true weight.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"

namespace {

// A vertical chain of n bonded spheres hanging from a rigid clamp on the top one.
struct Chain {
  sim::Simulation s;
  int clamp = -1;
  double true_weight = 0;  // N, of the free spheres
  Chain(int n, double mass_scaling, double bond_damping) {
    testing::two_materials(s, 0.5, 0.3, 0.0);
    const double r = 0.5e-3;
    for (int k = 0; k < n; ++k) testing::add_sphere(s, r, sim::Vec3(0, 0, -2 * r * k));
    for (int k = 0; k + 1 < n; ++k) s.bond_model.add(k, k + 1, {1e13, 4e12, 1e12, 1e12, r});
    s.bond_model.set_damping(bond_damping, s.model);
    for (int k = 1; k < n; ++k) true_weight += s.model.mass[k] * 9.81;
    sim::Clamp c;
    c.name = "hook";
    c.particles = {0};
    clamp = s.add_clamp(c);
    s.settings.local_damping = 0.7;
    s.settings.mass_scaling = mass_scaling;
    s.settings.threads = 1;
  }
};

}  // namespace

TEST_CASE("Density scaling: the step grows by sqrt(s), the true weight is what the load cell reads", "[mass_scaling]") {
  Chain plain(6, 1, 0.1), scaled(6, 16, 0.1);
  const double m0 = plain.s.model.mass[3];
  const double c0 = plain.s.bond_model.c_n[2];
  const auto r1 = plain.s.prepare();
  const auto r16 = scaled.s.prepare();
  CHECK(r16.chosen / r1.chosen == Approx(4.0).epsilon(1e-12));
  CHECK(scaled.s.model.mass[3] == Approx(16 * m0).epsilon(1e-15));
  CHECK(scaled.s.true_mass(3) == Approx(m0).epsilon(1e-15));
  // c = 2 zeta sqrt(k m*): the damping ratio is kept, so c grows by sqrt(16)
  CHECK(scaled.s.bond_model.c_n[2] == Approx(4 * c0).epsilon(1e-12));
  // settle (local damping 0.7), then the hook carries the chain's true weight
  for (int k = 0; k < 40000; ++k) scaled.s.step();
  CHECK(scaled.s.clamps[scaled.clamp].state.force.z() == Approx(-scaled.true_weight).epsilon(1e-4));
  // and the static stretch is the true weight's: the same as the unscaled chain's
  for (int k = 0; k < 160000; ++k) plain.s.step();
  const double drop_plain = plain.s.state.x[5].z(), drop_scaled = scaled.s.state.x[5].z();
  CHECK(drop_scaled == Approx(drop_plain).epsilon(1e-9));
}

TEST_CASE("Density scaling: a factor below 1 is a clear error", "[mass_scaling][input]") {
  Chain c(2, 0.5, 0);
  CHECK_THROWS_WITH(c.s.prepare(), Catch::Contains("solver.mass_scaling must be a finite number >= 1"));
}
