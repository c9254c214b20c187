// Density scaling (sim::SolverSettings::mass_scaling, docs/engine.md "Density scaling"): the step
// grows by sqrt(s), the dampers keep their ratios, and gravity still acts on the true mass, so a
// load cell under a hanging chain reads its true weight.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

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

// Selective mass scaling (sim::Simulation::selective_mass_scaling, docs/engine.md): a chain with
// one bond 16 x stiffer than the rest, whose two spheres would set the stable step.
namespace {
struct StiffLinkChain {
  sim::Simulation s;
  int clamp = -1;
  double true_weight = 0;  // N, of the free spheres
  explicit StiffLinkChain(std::vector<int> listed) {
    testing::two_materials(s, 0.5, 0.3, 0.0);
    s.settings.threads = 1;
    const double r = 0.5e-3;
    for (int k = 0; k < 6; ++k) testing::add_sphere(s, r, sim::Vec3(0, 0, -2 * r * k));
    for (int k = 0; k + 1 < 6; ++k) s.bond_model.add(k, k + 1, {k == 3 ? 16e13 : 1e13, 4e12, 1e12, 1e12, r});
    s.bond_model.set_damping(0.1, s.model);
    for (int k = 1; k < 6; ++k) true_weight += s.model.mass[k] * 9.81;
    sim::Clamp c;
    c.name = "hook";
    c.particles = {0};
    clamp = s.add_clamp(c);
    s.selective_mass_scaling = std::move(listed);
  }
};
double damping_ratio(const sim::Simulation& s, int b) {
  const double mi = s.model.mass[s.bond_model.i[b]], mj = s.model.mass[s.bond_model.j[b]];
  return s.bond_model.c_n[b] / (2 * std::sqrt(s.bond_model.knA[b] * mi * mj / (mi + mj)));
}
}  // namespace

TEST_CASE("Selective mass scaling: the stiff link's spheres no longer set the step: the other masses, the damping "
          "ratios and the true weight are kept", "[mass_scaling]") {
  StiffLinkChain plain({}), scaled({0, 3, 4});  // 0 is held by the hook: left as it is
  const std::vector<double> m0 = plain.s.model.mass;
  const double zeta0 = damping_ratio(plain.s, 3);
  const auto r_plain = plain.s.prepare();
  const auto limits_before = plain.s.particle_step_limits();
  const auto r_scaled = scaled.s.prepare();
  const auto limits = scaled.s.particle_step_limits();
  // the target: the smallest limit of the spheres not listed (1, 2 and 5)
  const double target = std::min({limits_before.of(1), limits_before.of(2), limits_before.of(5)});
  CHECK(limits_before.of(3) < 0.5 * target);  // the stiff link did set the step
  CHECK(limits.of(3) == Approx(target).epsilon(1e-12));
  CHECK(limits.of(4) == Approx(target).epsilon(1e-12));
  CHECK(r_scaled.chosen / r_plain.chosen == Approx(target / limits_before.of(3)).epsilon(1e-12));
  for (int p : {0, 1, 2, 5}) CHECK(scaled.s.model.mass[p] == m0[p]);  // bit for bit
  CHECK(scaled.s.true_mass(3) == Approx(m0[3]).epsilon(1e-15));
  // the dampers and stiffnesses are stored in single precision (sim/bonds.hpp): a ratio of
  // them is kept to a few of its ulps, 1e-7
  CHECK(damping_ratio(scaled.s, 3) == Approx(zeta0).epsilon(1e-6));
  CHECK(damping_ratio(scaled.s, 2) == Approx(damping_ratio(plain.s, 2)).epsilon(1e-6));
  const sim::SelectiveScalingReport& rep = scaled.s.selective_scaling_report();
  CHECK(rep.listed == 3);
  CHECK(rep.scaled == 2);
  CHECK(rep.added_mass == Approx(scaled.s.model.mass[3] + scaled.s.model.mass[4] - m0[3] - m0[4]).epsilon(1e-12));
  CHECK_THAT(rep.describe(), Catch::Contains("2 of 3 listed particles"));
  // settled, the hook carries the chain's true weight, and the static stretch is the plain chain's
  for (auto* c : {&plain, &scaled}) c->s.settings.local_damping = 0.7;
  for (int k = 0; k < 60000; ++k) scaled.s.step();
  CHECK(scaled.s.clamps[scaled.clamp].state.force.z() == Approx(-scaled.true_weight).epsilon(1e-4));
  for (int k = 0; k < static_cast<int>(60000 * r_scaled.chosen / r_plain.chosen); ++k) plain.s.step();
  CHECK(scaled.s.state.x[5].z() == Approx(plain.s.state.x[5].z()).epsilon(1e-9));
}

TEST_CASE("Selective mass scaling: an index outside the model is a clear error", "[mass_scaling][input]") {
  StiffLinkChain c({7});
  CHECK_THROWS_WITH(c.s.prepare(), Catch::Contains("selective mass scaling: particle index 7 out of range"));
}
