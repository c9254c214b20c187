// Bond softening against its closed form (docs/physics.md, "Bond softening"): a bond pulled at
// an imposed speed follows F = k_n A delta up to F_0 = sigma_max A at delta_0 = sigma_max / k_n,
// then F = F_0 (lambda delta_0 - delta) / ((lambda - 1) delta_0) down to zero at lambda delta_0,
// and the work to break it is F_0 lambda delta_0 / 2. Unloading goes along the secant; a
// compression passes in full.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"

namespace {
using sim::Vec3;

constexpr double kn = 1e13, sigma0 = 2e8, L0 = 1.02e-3, dt = 1e-7, speed = 1e-3;

// A bond of the test's values with softening ratio lambda (tests/helpers.hpp).
struct Pulled : testing::PulledBond {
  explicit Pulled(double lambda)
      : PulledBond([&] {
          sim::BondParams p{kn, 4e12, sigma0, 1.5e8, 0.5e-3};
          p.softening = lambda;
          return p;
        }(), L0, dt) {}
};
}  // namespace

TEST_CASE("Bond softening: the force follows the bilinear law, the work to break is F0 lambda delta0 / 2", "[bond][softening]") {
  const double lambda = 3.0;
  Pulled b(lambda);
  const double A = b.bm.area(0), F0 = sigma0 * A, d0 = sigma0 / kn;
  double work = 0, peak = 0, last_f = 0;
  double worst = 0;  // the largest departure from the closed form, as a fraction of F0
  bool broke = false;
  while (!broke && b.k < 10000000) {
    const double before = b.opening();
    broke = b.step(speed);
    const double d = b.opening();
    const double f = broke ? 0.0 : b.force();
    work += 0.5 * (last_f + f) * (d - before);
    last_f = f;
    peak = std::max(peak, f);
    if (!broke) {
      const double expected = d <= d0 ? kn * A * d : F0 * (lambda * d0 - d) / ((lambda - 1) * d0);
      worst = std::max(worst, std::abs(f - expected) / F0);
    }
  }
  REQUIRE(broke);
  CHECK(peak == Approx(F0).epsilon(0.002));
  CHECK(worst < 0.002);
  CHECK(b.opening() == Approx(lambda * d0).epsilon(0.002));
  CHECK(work == Approx(0.5 * F0 * lambda * d0).epsilon(0.005));
  CHECK(b.ev[0].sigma == Approx(lambda * sigma0).epsilon(0.002));  // the elastic stress at break
}

TEST_CASE("Bond softening: unloading goes along the secant, compression passes in full, the damage stays", "[bond][softening]") {
  const double lambda = 3.0;
  Pulled b(lambda);
  const double A = b.bm.area(0), F0 = sigma0 * A, d0 = sigma0 / kn;
  while (b.opening() < 2 * d0) REQUIRE_FALSE(b.step(speed));
  // at 2 delta_0 the force is F0 / 2 and D = 1 - (3 - 2) / (2 x 2) = 0.75
  CHECK(b.force() == Approx(0.5 * F0).epsilon(0.003));
  CHECK(b.bs.damage[0] == Approx(0.75).epsilon(0.003));
  while (b.opening() > d0) REQUIRE_FALSE(b.step(-speed));
  // back at delta_0 along the secant: a quarter of F0, not F0
  CHECK(b.force() == Approx(0.25 * F0).epsilon(0.005));
  CHECK(b.bs.damage[0] == Approx(0.75).epsilon(0.003));
  // closed past its length, the crack passes compression on in full: -k_n A delta_0 at -delta_0
  while (b.opening() > -d0) REQUIRE_FALSE(b.step(-speed));
  CHECK(b.force() == Approx(-F0).epsilon(0.005));
  CHECK(b.bs.damage[0] == Approx(0.75).epsilon(0.003));
  // reloading retraces the secant to 2 delta_0, then softens on
  while (b.opening() < 2 * d0) REQUIRE_FALSE(b.step(speed));
  CHECK(b.force() == Approx(0.5 * F0).epsilon(0.005));
  bool broke = false;
  while (!broke) broke = b.step(speed);
  CHECK(b.opening() == Approx(lambda * d0).epsilon(0.002));
}

TEST_CASE("Bond softening: lambda = 1 is the brittle bond, step for step", "[bond][softening]") {
  Pulled brittle(1.0), soft(1.0 + 1e-12);
  // a ratio of 1 is the brittle path (no damage array); a ratio a hair above 1 softens over a
  // vanishing opening and must break in the same step with the same forces up to it
  CHECK(brittle.bs.damage.empty());
  CHECK_FALSE(soft.bs.damage.empty());
  bool a = false, c = false;
  while (!a && !c) {
    a = brittle.step(speed);
    c = soft.step(speed);
    if (!a && !c) REQUIRE(brittle.force() == Approx(soft.force()).epsilon(1e-9));
  }
  CHECK(a == c);
  CHECK(brittle.k == soft.k);
}
