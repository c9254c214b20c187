// Tangential and rolling laws: a sphere sliding on a plane reaches the Coulomb limit; rolling
// friction (constant directional torque) decelerates a rolling sphere at 5/7 mu_r g.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"

namespace {
// A sphere resting on the plane z = 0 at its static Hertz overlap.
void sphere_on_plane(sim::Simulation& s, double mu, double mur, double r) {
  testing::two_materials(s, 0.5, mu, mur);
  testing::add_sphere(s, r, {0, 0, r});
  s.add_wall(testing::plane_wall({0, 0, 0}, {0, 0, 1}));
  s.materials.finalize();
  const auto& p = s.materials.pair(0, 1);
  const double w = s.model.mass[0] * 9.81;
  const double delta = std::pow(w / (4.0 / 3.0 * p.e_star * std::sqrt(r)), 2.0 / 3.0);
  s.state.x[0].z() = r - delta;
}
}  // namespace

TEST_CASE("Sliding sphere: friction force at the Coulomb limit, then rolling at 5/7 v0", "[contact][tangential]") {
  sim::Simulation s;
  const double mu = 0.3, r = 1e-3, v0 = 0.2;
  sphere_on_plane(s, mu, 0.0, r);
  s.state.v[0] = {v0, 0, 0};
  s.prepare();
  const double g = 9.81;
  // slip phase: |F_t| / F_n = mu and dv/dt = -mu g
  for (int k = 0; k < 2000; ++k) s.step();
  const sim::Vec3 f = -s.walls[0].state.force;  // what the wall does to the sphere
  INFO("Ft/Fn = " << std::abs(f.x()) / f.z());
  CHECK(std::abs(f.x()) / f.z() == Approx(mu).epsilon(0.005));
  const double t_slip = 2.0 * v0 / (7.0 * mu * g);  // v = v0 - mu g t meets w R = 5/2 mu g t
  while (s.time < 2 * t_slip) s.step();
  CHECK(s.state.v[0].x() == Approx(5.0 / 7.0 * v0).epsilon(0.01));
  CHECK(s.state.w[0].y() * r == Approx(s.state.v[0].x()).epsilon(0.01));
}

TEST_CASE("Rolling friction: a rolling sphere decelerates at 5/7 mu_r g", "[contact][rolling]") {
  sim::Simulation s;
  const double mu = 0.5, mur = 0.05, r = 1e-3, v0 = 0.1;
  sphere_on_plane(s, mu, mur, r);
  s.state.v[0] = {v0, 0, 0};
  s.state.w[0] = {0, v0 / r, 0};
  s.prepare();
  for (int k = 0; k < 1000; ++k) s.step();  // settle the tangential spring
  const double t0 = s.time, v_a = s.state.v[0].x();
  const double span = 0.5 * v_a / (5.0 / 7.0 * mur * 9.81);  // half way to rest
  while (s.time < t0 + span) s.step();
  const double a = (s.state.v[0].x() - v_a) / (s.time - t0);
  INFO("deceleration " << -a << " m/s^2, CDT prediction " << 5.0 / 7.0 * mur * 9.81);
  CHECK(-a == Approx(5.0 / 7.0 * mur * 9.81).epsilon(0.02));
}
