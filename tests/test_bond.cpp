// The parallel bond law against its closed forms: break stresses, and the stored tangential
// vectors turning with the bond.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"

namespace {
using sim::Vec3;

struct Pair {
  sim::ParticleModel pm;
  sim::ParticleState ps;
  sim::BondModel bm;
  sim::BondState bs;
  std::vector<sim::BondBreakEvent> ev;
  double dt = 1e-7;
  Pair(const sim::BondParams& p) {
    pm.add(0, 0.5e-3, 1000, 0, 0);
    pm.add(1, 0.5e-3, 1000, 0, 0);
    ps.resize(2);
    ps.x[0] = {0, 0, 0};
    ps.x[1] = {1.02e-3, 0, 0};
    bm.add(0, 1, p);
    bm.build_csr(2);
    bs.init(bm, ps);
  }
  // Advance the kinematics by hand (velocities are imposed) and update the bond.
  bool step(long k) {
    for (int i = 0; i < 2; ++i) ps.x[i] += ps.v[i] * dt;
    ev.clear();
    sim::update_bonds(bm, bs, ps, dt, k, k * dt, pm, ev);
    return !ev.empty();
  }
};

sim::BondParams params() { return {1e13, 4e12, 2e8, 1.5e8, 0.5e-3}; }

// Runs until the bond breaks; returns the last stresses before the break and the event.
sim::BondBreakEvent run_to_break(Pair& b, double& last_sigma, double& last_tau) {
  for (long k = 1; k < 10000000; ++k) {
    const sim::BondStress st = sim::bond_stress(b.bm, b.bs, 0);
    const double s = st.sigma, t = st.tau;
    if (b.step(k)) {
      last_sigma = s;
      last_tau = t;
      return b.ev[0];
    }
  }
  FAIL("bond never broke");
  return {};
}
}  // namespace

TEST_CASE("Bond: an axial pull breaks when F/A reaches sigma_max", "[bond]") {
  Pair b(params());
  b.ps.v[1] = {1e-3, 0, 0};
  double s, t;
  const auto e = run_to_break(b, s, t);
  const double A = b.bm.area(0);
  const double force_at_break = -b.bs.fn[0];  // the last force, tension positive
  CHECK(e.mode == sim::BreakMode::tension);
  CHECK(force_at_break / A == Approx(2e8).epsilon(0.005));
  CHECK(e.sigma == Approx(2e8).epsilon(0.005));
  CHECK(b.bs.intact[0] == 0);
  // the stresses output takes from the stored state (sim::bond_stress) are the kernel's own, bit
  // for bit: the breaking bond's state is the one its break test used, and a brittle bond has no
  // damage to scale them by
  const sim::BondStress st = sim::bond_stress(b.bm, b.bs, 0);
  CHECK(st.sigma == e.sigma);
  CHECK(st.tau == e.tau);
  // F = k_n A dx: the stretch at break is sigma_max / k_n
  CHECK((b.ps.x[1] - b.ps.x[0]).norm() - 1.02e-3 == Approx(2e8 / 1e13).epsilon(0.005));
  // a broken bond stays broken, whatever happens next
  b.ps.v[1] = {-1e-3, 0, 0};
  for (int k = 0; k < 100; ++k) b.step(k);
  CHECK(b.bs.intact[0] == 0);
  CHECK(b.bs.force_j[0].norm() == 0.0);
}

TEST_CASE("Bond: with a compressive strength, an axial push breaks at F/A = sigma_c,max, and without one it never does", "[bond][crushing]") {
  {
    sim::BondParams p = params();
    p.sigma_c_max = 3e8;
    Pair b(p);
    b.ps.v[1] = {-1e-3, 0, 0};  // push
    double s, t;
    const auto e = run_to_break(b, s, t);
    CHECK(e.mode == sim::BreakMode::compression);
    CHECK(e.dominant == sim::BreakTerm::push);
    // the last force before the break, compression positive: sigma_c,max, within one step's increment
    const double A = b.bm.area(0);
    CHECK(b.bs.fn[0] / A == Approx(3e8).epsilon(0.005));
    CHECK(e.sigma == Approx(-3e8).epsilon(0.005));  // the tensile stress at break, negative
    // the shortening at break is sigma_c,max / k_n
    CHECK(1.02e-3 - (b.ps.x[1] - b.ps.x[0]).norm() == Approx(3e8 / 1e13).epsilon(0.005));
  }
  {
    Pair b(params());  // no compressive strength: the same push, four times as far, breaks nothing
    b.ps.v[1] = {-1e-3, 0, 0};
    bool broke = false;
    for (long k = 1; k <= static_cast<long>(4 * 3e8 / 1e13 / (1e-3 * b.dt)); ++k) broke = broke || b.step(k);
    CHECK_FALSE(broke);
    CHECK(b.bs.intact[0] == 1);
  }
}

TEST_CASE("Bond: crushing at a plateau caps the axial push at sigma_c,max A, keeps the bond, and keeps the set on unloading", "[bond][crushing]") {
  sim::BondParams p = params();
  p.sigma_c_max = 1e8;  // the cap is reached at a shortening of 1e8 / k_n = 1e-5 m
  Pair b(p);
  b.bm.crush_plateau = true;
  const double A = b.bm.area(0), L0 = 1.02e-3;
  b.ps.v[1] = {-0.1, 0, 0};  // 1e-8 m per step
  for (long k = 1; k <= 2000; ++k) REQUIRE_FALSE(b.step(k));  // twice the elastic limit's shortening
  CHECK(b.bs.intact[0] == 1);
  CHECK(b.bs.fn[0] / A == Approx(1e8).epsilon(1e-9));  // on the plateau
  CHECK(L0 - (b.ps.x[1] - b.ps.x[0]).norm() == Approx(2e-5).epsilon(1e-6));
  // unloading is elastic from the cap: half the elastic shortening back, half the cap
  b.ps.v[1] = {0.1, 0, 0};
  for (long k = 2001; k <= 2500; ++k) REQUIRE_FALSE(b.step(k));
  CHECK(b.bs.fn[0] / A == Approx(0.5e8).epsilon(1e-6));
  // unloaded at a shortening of 2e-5 - 1e-5 m: the crushed 1e-5 m stay
  for (long k = 2501; k <= 3000; ++k) REQUIRE_FALSE(b.step(k));
  CHECK(std::abs(b.bs.fn[0] / A) < 1e-6 * 1e8);
  CHECK(L0 - (b.ps.x[1] - b.ps.x[0]).norm() == Approx(1e-5).epsilon(1e-6));
  // and it still breaks in tension at sigma_max, from its new length
  for (long k = 3001; k <= 100000 && b.bs.intact[0]; ++k) b.step(k);
  CHECK(b.bs.intact[0] == 0);
  CHECK((b.ps.x[1] - b.ps.x[0]).norm() - (L0 - 1e-5) == Approx(2e8 / 1e13).epsilon(0.01));
}

TEST_CASE("Bond: a pure bending moment breaks at |M| R_B / I = sigma_max", "[bond]") {
  Pair b(params());
  b.ps.w[1] = {0, 0, 1.0};  // relative rotation about z: bending of a bond along x
  b.ps.w[0] = {0, 0, -1.0};
  double s, t;
  const auto e = run_to_break(b, s, t);
  CHECK(e.mode == sim::BreakMode::tension);
  const double I = b.bm.inertia(0), R = b.bm.radius[0];
  CHECK(I == Approx(sim::kPi * std::pow(R, 4) / 4));
  CHECK(e.sigma == Approx(2e8).epsilon(0.005));
  CHECK(s == Approx(2e8).epsilon(0.005));
}

TEST_CASE("Bond: twist breaks at |M_n| R_B / J = tau_max, shear at |F_t| / A = tau_max", "[bond]") {
  {
    Pair b(params());
    b.ps.w[1] = {2.0, 0, 0};  // twist about the bond axis
    double s, t;
    const auto e = run_to_break(b, s, t);
    CHECK(e.mode == sim::BreakMode::shear);
    CHECK(b.bm.polar(0) == Approx(sim::kPi * std::pow(b.bm.radius[0], 4) / 2));
    CHECK(e.tau == Approx(1.5e8).epsilon(0.005));
    CHECK(std::abs(b.bs.mn[0]) * b.bm.radius[0] / b.bm.polar(0) == Approx(1.5e8).epsilon(0.005));
  }
  {
    Pair b(params());
    b.ps.v[1] = {0, 1e-3, 0};  // sideways, no spin: shear at the midpoint, no bending moment
    double s, t;
    const auto e = run_to_break(b, s, t);
    CHECK(e.mode == sim::BreakMode::shear);
    CHECK(e.tau == Approx(1.5e8).epsilon(0.005));
    CHECK(t == Approx(1.5e8).epsilon(0.005));
  }
}

TEST_CASE("Bond: with a friction angle, a compressed bond breaks in shear at tau_max + tan phi F_n / A, a pulled one at tau_max", "[bond][friction]") {
  const double tan_phi = 0.5;
  // Pushed to F_n / A = 1e8 Pa (a shortening of 1e8 / k_n in 1,000 steps), then sheared sideways.
  {
    Pair b(params());
    b.bm.tan_friction = tan_phi;
    b.ps.v[1] = {-0.1, 0, 0};
    for (long k = 1; k <= 1000; ++k) REQUIRE_FALSE(b.step(k));
    const double A = b.bm.area(0);
    CHECK(b.bs.fn[0] / A == Approx(1e8).epsilon(0.01));
    b.ps.v[1] = {0, 1e-3, 0};
    double s, t;
    const auto e = run_to_break(b, s, t);
    CHECK(e.mode == sim::BreakMode::shear);
    // the shear turns the bond and eases its push a little: the strength is that of the push at break
    const double push = b.bs.fn[0] / A;
    CHECK(push > 0.8e8);
    CHECK(e.tau == Approx(1.5e8 + tan_phi * push).epsilon(0.005));
    CHECK(e.tau > 1.25 * 1.5e8);  // well above tau_max: the friction term is what held it
  }
  // Pulled to -F_n / A = 0.5e8 Pa (a quarter of sigma_max), then sheared: tension takes nothing off.
  {
    Pair b(params());
    b.bm.tan_friction = tan_phi;
    b.ps.v[1] = {0.1, 0, 0};
    for (long k = 1; k <= 500; ++k) REQUIRE_FALSE(b.step(k));
    b.ps.v[1] = {0, 1e-3, 0};
    double s, t;
    const auto e = run_to_break(b, s, t);
    CHECK(e.mode == sim::BreakMode::shear);
    CHECK(e.tau == Approx(1.5e8).epsilon(0.005));
  }
  // Without it (tan phi = 0, the default) the same push changes nothing: the break at tau_max.
  {
    Pair b(params());
    b.ps.v[1] = {-0.1, 0, 0};
    for (long k = 1; k <= 1000; ++k) REQUIRE_FALSE(b.step(k));
    b.ps.v[1] = {0, 1e-3, 0};
    double s, t;
    const auto e = run_to_break(b, s, t);
    CHECK(e.tau == Approx(1.5e8).epsilon(0.005));
  }
}

TEST_CASE("Bond: a rigidly rotating pair carries its tangential force round, without work", "[bond][rotation]") {
  Pair b(params());
  // preload a shear force, then spin the pair rigidly about z through its midpoint
  b.bs.ft.set(0, {0, 1.0, 0});
  const double w = 200.0;  // rad/s
  const Vec3 c = 0.5 * (b.ps.x[0] + b.ps.x[1]);
  for (long k = 1; k <= 20000; ++k) {
    // exact rigid rotation of the positions (the test is of the bond, not of an integrator),
    // with the mid-step velocities the integrator hands the bond law
    const Eigen::AngleAxisd rot(w * b.dt, Vec3::UnitZ()), half(0.5 * w * b.dt, Vec3::UnitZ());
    for (int i = 0; i < 2; ++i) {
      b.ps.w[i] = {0, 0, w};
      b.ps.v[i] = Vec3(0, 0, w).cross(half * (b.ps.x[i] - c));
    }
    for (int i = 0; i < 2; ++i) b.ps.x[i] = c + rot * (b.ps.x[i] - c);
    b.ev.clear();
    sim::update_bonds(b.bm, b.bs, b.ps, b.dt, k, k * b.dt, b.pm, b.ev);
  }
  const Vec3 n = (b.ps.x[1] - b.ps.x[0]).normalized();
  // still tangential, same size, and turned by the same angle as the bond (0.4 rad)
  CHECK(std::abs(b.bs.ft[0].dot(n)) < 1e-6);
  CHECK(b.bs.ft[0].norm() == Approx(1.0).epsilon(1e-3));
  const Vec3 expected = Eigen::AngleAxisd(w * 20000 * b.dt, Vec3::UnitZ()) * Vec3(0, 1, 0);
  CHECK((b.bs.ft[0] - expected).norm() < 2e-3);
  CHECK(std::abs(b.bs.fn[0]) < 1e-9);  // no spurious stretch
}

TEST_CASE("Bond: A, I and J are the disk's, by a numerical integration over it (not the code's formula)", "[bond]") {
  Pair b(params());
  const double R = b.bm.radius[0];
  // midpoint rule on a polar grid: A = int dA, I = int y^2 dA (about a diameter), J = int r^2 dA
  const int nr = 400, nt = 400;
  double A = 0, I = 0, J = 0;
  for (int a = 0; a < nr; ++a)
    for (int c = 0; c < nt; ++c) {
      const double r = (a + 0.5) * R / nr, th = (c + 0.5) * 2 * sim::kPi / nt;
      const double dA = r * (R / nr) * (2 * sim::kPi / nt);
      const double y = r * std::sin(th);
      A += dA;
      I += y * y * dA;
      J += r * r * dA;
    }
  CHECK(b.bm.area(0) == Approx(A).epsilon(1e-5));
  CHECK(b.bm.inertia(0) == Approx(I).epsilon(1e-5));
  CHECK(b.bm.polar(0) == Approx(J).epsilon(1e-5));
  // and a pure bending moment breaks the bond at M = sigma_max I / R with that I
  b.ps.w[1] = {0, 0, 1.0};
  b.ps.w[0] = {0, 0, -1.0};
  double s, t;
  run_to_break(b, s, t);
  CHECK(b.bs.mt[0].norm() == Approx(2e8 * I / R).epsilon(0.005));
}
