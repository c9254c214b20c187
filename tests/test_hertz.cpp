// Two-sphere Hertz impact: restitution delivered vs asked for; contact duration vs theory.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"

namespace {
struct Impact { double e_out, duration, t_theory; };

Impact collide(double e, double v0) {
  sim::Simulation s;
  testing::two_materials(s, e, 0.0, 0.0);
  const double r = 0.5e-3;
  testing::add_sphere(s, r, {-r - 1e-6, 0, 0});
  testing::add_sphere(s, r, {r + 1e-6, 0, 0});
  s.state.v[0] = {0.5 * v0, 0, 0};
  s.state.v[1] = {-0.5 * v0, 0, 0};
  s.settings.gravity.setZero();
  // Hertz duration of an elastic impact: 2.868 (m*^2 / (R* E*^2 v0))^(1/5)
  const sim::Material& m = s.materials[0];
  const double e_star = 1.0 / (2 * (1 - m.poisson * m.poisson) / m.youngs);
  const double m_star = 0.5 * s.model.mass[0], r_star = 0.5 * r;
  const double tc = 2.868 * std::pow(m_star * m_star / (r_star * e_star * e_star * v0), 0.2);
  s.settings.dt = tc / 4000;
  s.prepare();
  double t_in = -1, t_out = -1;
  for (int k = 0; k < 200000 && t_out < 0; ++k) {
    s.step();
    const bool touch = s.contact_count() > 0;
    if (touch && t_in < 0) t_in = s.time - 0.5 * s.dt;
    if (!touch && t_in >= 0) t_out = s.time - 0.5 * s.dt;
  }
  const double v_after = s.state.v[1].x() - s.state.v[0].x();
  return {v_after / v0, t_out - t_in, tc};
}
}  // namespace

TEST_CASE("Hertz impact: restitution out equals restitution in within 1 %", "[contact][hertz]") {
  for (double e : {0.2, 0.5, 0.9}) {
    const Impact im = collide(e, 0.5);
    INFO("e in " << e << ", e out " << im.e_out);
    CHECK(std::abs(im.e_out - e) / e < 0.01);
  }
}

TEST_CASE("Hertz impact: contact duration within 3 % of Hertz theory", "[contact][hertz]") {
  for (double e : {0.9, 0.999}) {
    const Impact im = collide(e, 0.5);
    INFO("e " << e << ": duration " << im.duration << " s, Hertz " << im.t_theory << " s");
    CHECK(std::abs(im.duration - im.t_theory) / im.t_theory < 0.03);
  }
  // and the elastic duration scales as v0^(-1/5)
  const Impact a = collide(0.999, 0.2), b = collide(0.999, 2.0);
  CHECK(a.duration / b.duration == Approx(std::pow(10.0, 0.2)).epsilon(0.01));
}
