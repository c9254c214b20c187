// Newton's third law over the whole specimen: the momentum of the spheres changes exactly by
// the impulse of the external forces (walls and gravity), also after bonds have broken and
// broken pieces touch. Internal forces (bonds, contacts) must cancel in every gather.
#include <catch2/catch.hpp>

#include "scenario/lab_scenario.hpp"
#include <random>

#include "helpers.hpp"
#include "stem/bending_test.hpp"

TEST_CASE("Momentum balance: internal forces cancel, before and after bonds break", "[balance]") {
  scenario::ScenarioReader r("scenarios/tests/reduced/bending.toml");
  auto setup = scenario::read_lab_setup(r);
  setup.test.speed = 2.0;  // fast: we want breaks and contacts, not a quasi-static curve
  setup.test.ramp_time = 0.2e-3;
  setup.solver.local_damping = 0;  // local damping is an external force by design: off here
  auto rig = stem::build_rig(setup);
  auto& s = *rig.sim;
  double mass = 0;
  for (double m : s.model.mass) mass += m;
  auto momentum = [&] {
    sim::Vec3 p = sim::Vec3::Zero();
    for (int i = 0; i < s.model.size(); ++i) p += s.model.mass[i] * s.state.v[i];
    return p;
  };
  const sim::Vec3 p0 = momentum();
  // Velocity Verlet kicks each step with the mean of the last step's force and this one's, so
  // the impulse that moves the momentum is the trapezoid sum of the external force.
  sim::Vec3 impulse = sim::Vec3::Zero(), external_before = sim::Vec3::Zero();
  for (const auto& f : s.state.f) external_before += f;  // the forces the first half kick uses
  double worst_force_gap = 0, peak = 0;
  int max_contacts = 0;
  for (int k = 0; k < 60000 && s.total_breaks < 60; ++k) {
    s.step();
    sim::Vec3 external = mass * s.settings.gravity, total = sim::Vec3::Zero();
    for (const auto& w : s.walls) external -= w.state.force;
    for (const auto& f : s.state.f) total += f;
    impulse += 0.5 * s.dt * (external_before + external);
    external_before = external;
    peak = std::max(peak, s.walls[rig.load_wall].state.force.z());
    worst_force_gap = std::max(worst_force_gap, (total - external).norm());
    max_contacts = std::max(max_contacts, s.contact_count());
  }
  const sim::Vec3 dp = momentum() - p0;
  INFO("breaks " << s.total_breaks << ", contacts up to " << max_contacts << ", peak " << peak
                 << " N, worst |sum F - external| " << worst_force_gap << " N, dp " << dp.transpose()
                 << ", impulse " << impulse.transpose());
  REQUIRE(s.total_breaks >= 40);
  CHECK(worst_force_gap < 1e-9 * peak);
  CHECK((dp - impulse).norm() < 1e-6 * impulse.norm());
}

TEST_CASE("Momentum balance: a cloud of colliding spheres keeps its momentum", "[balance][contact]") {
  sim::Simulation s;
  testing::two_materials(s, 0.5, 0.3, 0.1);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 900; ++k)  // 10 x 10 x 9 lattice, jittered: many overlaps
    testing::add_sphere(s, 0.5e-3, sim::Vec3(k % 10, (k / 10) % 10, k / 100) * 0.98e-3 +
                                       0.02e-3 * sim::Vec3(u(rng), u(rng), u(rng)));
  for (auto& v : s.state.v) v = 0.05 * sim::Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
  s.settings.gravity.setZero();
  s.prepare();
  auto momentum = [&] {
    sim::Vec3 p = sim::Vec3::Zero();
    for (int i = 0; i < s.model.size(); ++i) p += s.model.mass[i] * s.state.v[i];
    return p;
  };
  const sim::Vec3 p0 = momentum();
  double scale = 0;
  for (int i = 0; i < s.model.size(); ++i) scale += s.model.mass[i] * s.state.v[i].norm();
  int contacts = 0;
  for (int k = 0; k < 300; ++k) {
    s.step();
    contacts = std::max(contacts, s.contact_count());
  }
  INFO("contacts up to " << contacts);
  CHECK(contacts > 100);
  CHECK((momentum() - p0).norm() < 1e-12 * scale);
}
