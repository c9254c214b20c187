// A compliant clamp (sim/clamp.hpp): its springs hold a loaded sphere where F = k x says, the
// load cell reads the load, and a moving clamp drags its spheres along.
#include <catch2/catch.hpp>

#include "helpers.hpp"

TEST_CASE("Compliant clamp: a sphere under a constant load settles at F / k, and the load cell reads F", "[clamp]") {
  sim::Simulation s;
  testing::two_materials(s, 0.5, 0.3, 0.0);
  s.settings.gravity.setZero();
  const int p = testing::add_sphere(s, 0.5e-3, sim::Vec3::Zero());
  const double k = 1e5, F = 2.0;  // N/m, N
  s.external_force.assign(1, sim::Vec3(F, 0, 0));
  sim::Clamp c;
  c.name = "jaw";
  c.particles = {p};
  c.stiffness = k;
  c.damping_ratio = 1.0;
  const int ci = s.add_clamp(c);
  s.prepare();
  // critically damped: settled within a few periods 2 pi sqrt(m / k)
  const double period = 2 * sim::kPi * std::sqrt(s.model.mass[p] / k);
  while (s.time < 20 * period) s.step();
  CHECK(s.state.x[p].x() == Approx(F / k).epsilon(1e-4));
  CHECK(s.clamps[ci].state.force.x() == Approx(F).epsilon(1e-4));
  // the clamp moves at 0.1 m/s: the sphere follows and, its damper tied to the anchor, ends
  // where the anchor is
  s.clamps[ci].external_motion = true;
  s.clamps[ci].state.velocity = sim::Vec3(0, 0.1, 0);
  const double t0 = s.time;
  while (s.time < t0 + 20 * period) s.step();
  CHECK(s.state.x[p].y() == Approx(0.1 * (s.time - t0)).epsilon(1e-4));
  CHECK(s.state.v[p].y() == Approx(0.1).epsilon(1e-6));
}

TEST_CASE("Compliant clamp: bad stiffness is a clear error", "[clamp][input]") {
  sim::Simulation s;
  testing::two_materials(s, 0.5, 0.3, 0.0);
  testing::add_sphere(s, 0.5e-3, sim::Vec3::Zero());
  sim::Clamp c;
  c.name = "jaw";
  c.particles = {0};
  c.stiffness = -1;
  CHECK_THROWS_WITH(s.add_clamp(c), Catch::Contains("clamp 'jaw': stiffness and damping ratio must be >= 0"));
  c.stiffness = 1e5;
  c.spring_share = {1.0, 1.0};
  CHECK_THROWS_WITH(s.add_clamp(c), Catch::Contains("clamp 'jaw': 2 spring shares for 1 particles"));
  c.spring_share = {0.0};
  CHECK_THROWS_WITH(s.add_clamp(c), Catch::Contains("clamp 'jaw': a spring share must be > 0 and finite"));
}

TEST_CASE("Compliant clamp: a sphere's spring share scales its spring, F / (k s)", "[clamp]") {
  sim::Simulation s;
  testing::two_materials(s, 0.5, 0.3, 0.0);
  s.settings.gravity.setZero();
  const int p = testing::add_sphere(s, 0.5e-3, sim::Vec3::Zero());
  const int q = testing::add_sphere(s, 0.5e-3, sim::Vec3(0, 5e-3, 0));  // apart: no contact
  const double k = 1e5, F = 2.0, share = 0.25;                         // N/m, N, -
  s.external_force.assign(2, sim::Vec3(F, 0, 0));
  sim::Clamp c;
  c.name = "jaw";
  c.particles = {p, q};
  c.stiffness = k;
  c.spring_share = {1.0, share};
  const int ci = s.add_clamp(c);
  s.prepare();
  const double period = 2 * sim::kPi * std::sqrt(s.model.mass[p] / (share * k));
  while (s.time < 20 * period) s.step();
  CHECK(s.state.x[p].x() == Approx(F / k).epsilon(1e-4));
  CHECK(s.state.x[q].x() == Approx(F / (share * k)).epsilon(1e-4));
  CHECK(s.clamps[ci].state.force.x() == Approx(2 * F).epsilon(1e-4));
}

TEST_CASE("Rigid clamp with free rotation: the sphere follows the clamp and turns under a torque", "[clamp]") {
  sim::Simulation s;
  testing::two_materials(s, 0.5, 0.3, 0.0);
  s.settings.gravity.setZero();
  const int p = testing::add_sphere(s, 0.5e-3, sim::Vec3::Zero());
  sim::Clamp c;
  c.name = "grip";
  c.particles = {p};
  c.lock_rotation = false;
  c.motion.velocity = sim::Vec3(0.2, 0, 0);
  s.add_clamp(c);
  // a constant torque about z, through a second rigid body would be overkill: apply it by hand
  s.settings.dt = 1e-7;
  s.prepare();
  const double T = 1e-6, I = s.model.inertia[p];
  for (int k = 0; k < 1000; ++k) {
    s.state.t[p] = sim::Vec3(0, 0, T);  // the step's first half kick uses it
    s.step();
  }
  CHECK(s.state.x[p].x() == Approx(0.2 * s.time).epsilon(1e-9));
  CHECK(s.state.v[p].x() == Approx(0.2));
  CHECK(s.state.w[p].z() > 0);  // it turns (locked, it would stay at 0)
  CHECK(s.state.w[p].z() < T / I * s.time * 1.01);
}
