// Strengths that rise with the loading rate (docs/physics.md, "Rate of loading";
// sim::BondModel::rate_*) against their closed form: a bond pulled at a constant speed reaches
// the stress ratio r = k_n v t / sigma_max; past r = 1/2 at t_h its strength is
// g(t - t_h) sigma_max with g(t_L) = 1 + beta log10(t_ref / t_L) within [1, g_max], so it breaks
// at the t_b where r(t_b) = g(t_b - t_h). Ten times faster, a stronger bond by about beta; the cap;
// an unloading below r = 1/4 ends a load; beta = 0 is the brittle bond, step for step.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"

namespace {
using sim::Vec3;

constexpr double kn = 1e13, sigma0 = 2e8, L0 = 1.02e-3, dt = 1e-7;

// A brittle bond of the test's values with the rate law (tests/helpers.hpp).
struct Pulled : testing::PulledBond {
  Pulled(double beta, double t_ref, double g_max)
      : PulledBond(sim::BondParams{kn, 4e12, sigma0, 1.5e8, 0.5e-3}, L0, dt, [&](sim::BondModel& m) {
          m.rate_sensitivity = beta;
          m.rate_reference_time = t_ref;
          m.rate_max_factor = g_max;
        }) {}
  // Pulls at v until it breaks; the stress at break (Pa).
  double pull_to_break(double v) {
    while (!step(v))
      if (k > 10000000) return NAN;
    return ev.front().sigma;
  }
};

// The closed form's break stress for a pull at v: bisection on r(t) - g(t - t_h).
double expected_break(double v, double beta, double t_ref, double g_max) {
  const double rate = kn * v / sigma0;  // dr/dt
  const double th = 0.5 / rate;
  auto excess = [&](double t) {
    const double g = std::min(g_max, std::max(1.0, 1 + beta * std::log10(t_ref / (t - th))));
    return rate * t - g;
  };
  double lo = th * (1 + 1e-12), hi = g_max / rate;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0 ? lo : hi) = mid;
  }
  return sigma0 * rate * hi;
}
}  // namespace

TEST_CASE("Rate of loading: a bond pulled at a constant speed breaks where its closed form does", "[bond][rate]") {
  const double beta = 0.1, t_ref = 1.0, g_max = 2.0;
  for (double v : {1e-3, 1e-2}) {
    Pulled b(beta, t_ref, g_max);
    const double s = b.pull_to_break(v);
    const double e = expected_break(v, beta, t_ref, g_max);
    INFO("speed " << v << " m/s: " << s / 1e6 << " MPa against " << e / 1e6);
    // a step moves r by k_n v dt / sigma_0 (5e-6 and 5e-5 here): the break within that of the closed form
    CHECK(s == Approx(e).epsilon(1e-4));
    CHECK(s > 1.15 * sigma0);  // stronger than calibrated: the load took ~1e-2 s against t_ref = 1 s
  }
  // ten times faster: stronger by about beta (a tenth of the load time), as the law says
  Pulled slow(beta, t_ref, g_max), fast(beta, t_ref, g_max);
  const double ratio = fast.pull_to_break(1e-2) / slow.pull_to_break(1e-3);
  CHECK(ratio == Approx(expected_break(1e-2, beta, t_ref, g_max) / expected_break(1e-3, beta, t_ref, g_max)).epsilon(1e-4));
  CHECK(ratio > 1.05);
  CHECK(ratio < 1 + beta);
}

TEST_CASE("Rate of loading: the cap, and a load slower than the reference is not weaker", "[bond][rate]") {
  Pulled capped(1.0, 1.0, 1.25);  // beta 1 per decade would give 3 x: held at g_max
  CHECK(capped.pull_to_break(1e-3) == Approx(1.25 * sigma0).epsilon(1e-4));
  Pulled slow(0.1, 1e-6, 2.0);  // a reference far shorter than the load: g = 1
  CHECK(slow.pull_to_break(1e-3) == Approx(sigma0).epsilon(1e-4));
}

TEST_CASE("Rate of loading: a load that falls below a quarter of the strength is over, and beta = 0 is the brittle bond", "[bond][rate]") {
  Pulled b(0.1, 1.0, 2.0);
  const double v = 1e-3, rate = kn * v / sigma0;
  const long half = static_cast<long>(0.6 / rate / dt);  // up to r = 0.6: past 1/2, the load timed
  for (long i = 0; i < half; ++i) b.step(v);
  REQUIRE(b.bs.load_start[0] > 0);
  for (long i = 0; i < half; ++i) b.step(-v);  // back to r ~ 0: unloaded
  CHECK(b.bs.load_start[0] == -1.0);
  // beta = 0: no timer, and every step as the brittle bond's
  Pulled off(0.0, 1.0, 2.0);
  CHECK(off.bs.load_start.empty());
  const double s = off.pull_to_break(v);
  CHECK(s == Approx(sigma0).epsilon(1e-4));
}
