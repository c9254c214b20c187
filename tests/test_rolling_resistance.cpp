// The two rolling-resistance laws (sim/rolling_resistance.hpp, docs/physics.md "Contact laws"):
// both decelerate a rolling sphere at the same 5/7 mu_r g (the same limit torque); pushed
// below that limit, the elastic-plastic spring holds a sphere still whatever the step, while
// EDEM's constant torque lets it creep at a speed proportional to the step (its cap I |w| / dt);
// and the spring, on the relative rotation, leaves a pair that turns as one body alone.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"

namespace {
using sim::RollingModel;
using sim::Vec3;

constexpr double kR = 1e-3, kMuR = 0.05, kG = 9.81;

// A sphere resting on the plane z = 0 at its static Hertz overlap, both pairs with `model`.
void sphere_on_plane(sim::Simulation& s, RollingModel model, double mu) {
  testing::two_materials(s, 0.5, mu, kMuR);
  s.materials.set_pair(0, 0, {0.5, mu, kMuR, model});
  s.materials.set_pair(0, 1, {0.5, mu, kMuR, model});
  testing::add_sphere(s, kR, {0, 0, kR});
  s.add_wall(testing::plane_wall({0, 0, 0}, {0, 0, 1}));
  s.materials.finalize();
  const auto& p = s.materials.pair(0, 1);
  const double w = s.model.mass[0] * kG;
  const double delta = std::pow(w / (4.0 / 3.0 * p.e_star * std::sqrt(kR)), 2.0 / 3.0);
  s.state.x[0].z() = kR - delta;
}

// The sphere on the plane pushed sideways at its centre by half the force at which it would
// roll (F_x R = mu_r F_n R / 2), for 5 ms at the step dt: its mean displacement over the last
// 2.5 ms and how far it moved in them, m.
struct Pushed { double mean, drift; };
Pushed pushed_sphere(RollingModel model, double dt) {
  sim::Simulation s;
  sphere_on_plane(s, model, 0.5);
  s.settings.dt = dt;
  s.external_force = {Vec3(0.5 * kMuR * s.model.mass[0] * kG, 0, 0)};
  s.prepare();
  double sum = 0, x0 = 0;
  long n = 0;
  while (s.time < 5e-3) {
    s.step();
    if (s.time > 2.5e-3) {
      if (n == 0) x0 = s.state.x[0].x();
      sum += s.state.x[0].x();
      ++n;
    }
  }
  return {sum / n, s.state.x[0].x() - x0};
}
}  // namespace

TEST_CASE("Rolling resistance, elastic-plastic: a rolling sphere decelerates at 5/7 mu_r g as with EDEM's torque", "[contact][rolling]") {
  sim::Simulation s;
  const double v0 = 0.1;
  sphere_on_plane(s, RollingModel::elastic_plastic, 0.5);
  s.state.v[0] = {v0, 0, 0};
  s.state.w[0] = {0, v0 / kR, 0};
  s.prepare();
  for (int k = 0; k < 1000; ++k) s.step();  // settle the tangential and rolling springs
  const double t0 = s.time, v_a = s.state.v[0].x();
  const double span = 0.5 * v_a / (5.0 / 7.0 * kMuR * kG);  // half way to rest
  while (s.time < t0 + span) s.step();
  const double a = (s.state.v[0].x() - v_a) / (s.time - t0);
  INFO("deceleration " << -a << " m/s^2, prediction " << 5.0 / 7.0 * kMuR * kG);
  CHECK(-a == Approx(5.0 / 7.0 * kMuR * kG).epsilon(0.02));
}

TEST_CASE("Rolling resistance below its limit: the spring holds the sphere at any step, EDEM's torque creeps by the step", "[contact][rolling]") {
  const double dt = 4e-7;  // a tenth of the contact's stable step
  const double spring_a = pushed_sphere(RollingModel::elastic_plastic, dt).mean;
  const double spring_b = pushed_sphere(RollingModel::elastic_plastic, dt / 2).mean;
  const double torque_a = pushed_sphere(RollingModel::constant_torque, dt).drift;
  const double torque_b = pushed_sphere(RollingModel::constant_torque, dt / 2).drift;
  // the spring: the static rotation F_x R / k_r (k_r = 2.25 mu_r^2 R^2 k_n) and the tangential
  // spring's F_x / S_t, the same at both steps
  INFO("elastic-plastic: " << spring_a << " m at dt, " << spring_b << " m at dt / 2");
  INFO("constant torque, rolled over 2.5 ms: " << torque_a << " m at dt, " << torque_b << " m at dt / 2");
  CHECK(spring_b == Approx(spring_a).epsilon(0.01));
  CHECK(spring_a > 0);
  CHECK(spring_a < 1e-7);  // held: a tenth of a micrometre, not rolling away
  // EDEM's torque: the sphere rolls on at F_x dt / (0.4 m) (the spin left each step is
  // F_x R dt / I), twice as fast at twice the step
  CHECK(torque_a / torque_b == Approx(2.0).epsilon(0.05));
  CHECK(torque_a > 0.5 * 0.5 * kMuR * kG / 0.4 * dt * 2.5e-3);
}

TEST_CASE("Rolling resistance, elastic-plastic: two touching spheres that turn as one body feel no rolling torque", "[contact][rolling]") {
  // Two spheres pressed together along x by loads equal to their contact force, both spinning
  // about x, the line through their centres, at the same rate: the pair turns as one body. Over
  // a short span EDEM's torque takes the spin out of each sphere; the spring takes none.
  auto spin_left = [](RollingModel model) {
    sim::Simulation s;
    testing::two_materials(s, 0.5, 0.5, kMuR);
    s.materials.set_pair(0, 0, {0.5, 0.5, kMuR, model});
    s.materials.set_pair(0, 1, {0.5, 0.5, kMuR, model});
    const double overlap = 1e-6, omega = 20;
    testing::add_sphere(s, kR, {-(kR - overlap / 2), 0, 0});
    testing::add_sphere(s, kR, {kR - overlap / 2, 0, 0});
    s.settings.gravity = Vec3::Zero();
    s.materials.finalize();
    const double push = 4.0 / 3.0 * s.materials.pair(0, 0).e_star * std::sqrt(kR / 2) * std::pow(overlap, 1.5);
    s.external_force = {Vec3(push, 0, 0), Vec3(-push, 0, 0)};  // the contact's own force: pressed, at rest
    for (int i = 0; i < 2; ++i) s.state.w[i] = {omega, 0, 0};
    s.prepare();
    for (int k = 0; k < 200; ++k) s.step();
    return s.state.w[0].x() / omega;
  };
  const double spring = spin_left(RollingModel::elastic_plastic);
  const double torque = spin_left(RollingModel::constant_torque);
  INFO("spin kept: elastic-plastic " << spring << ", constant torque " << torque);
  CHECK(spring == Approx(1.0).epsilon(1e-12));
  CHECK(torque < 0.999);
}
