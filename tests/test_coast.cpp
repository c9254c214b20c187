// Coasting (sim/simulation_coast.cpp): a bonded block carried rigidly on a clamp, nothing within
// reach, coasts to where stepping takes it; gravity, a spin, a net force, a wall in reach, a
// clamp still ramping or the setting off each refuse it.
#include <catch2/catch.hpp>

#include "helpers.hpp"

namespace {

// A 3 x 3 x 3 bonded block of 0.5 mm spheres, its bottom layer in a rigid clamp fed at 0.6 m/s
// along +y (as the bench feeds the stem), every sphere at that speed, no gravity unless given; a
// plane wall across the feed, `gap` ahead of the block's leading face.
struct FedBlock {
  sim::Simulation s;
  explicit FedBlock(double gap, double gravity = 0) {
    testing::two_materials(s, 0.5, 0.3, 0.1);
    const double r = 0.5e-3, pitch = 1.0e-3;
    testing::add_bonded_block(s, 3, r, pitch, sim::Vec3::Zero());
    s.bonds.init(s.bond_model, s.state);
    s.settings.gravity = sim::Vec3(0, 0, -gravity);
    const sim::Vec3 v(0, 0.6, 0);
    for (auto& vp : s.state.v) vp = v;
    sim::Clamp c;
    c.name = "carriage";
    for (int p = 0; p < s.model.size(); ++p)
      if (s.state.x[p].z() < 0.5 * pitch) c.particles.push_back(p);
    c.external_motion = true;
    c.state.velocity = v;
    s.add_clamp(c);
    const double face = 2 * pitch + r;  // the block's leading face, y
    s.add_wall(testing::plane_wall({0, face + gap, 0}, {0, -1, 0}));
    s.prepare();
    for (int k = 0; k < 20; ++k) s.step();  // forces of a rigid drift: round-off
  }
};

double largest_distance(const std::vector<sim::Vec3>& a, const std::vector<sim::Vec3>& b) {
  double d = 0;
  for (size_t p = 0; p < a.size(); ++p) d = std::max(d, (a[p] - b[p]).norm());
  return d;
}

}  // namespace

TEST_CASE("Coasting: a block fed rigidly on its clamp, the wall out of reach, coasts to where stepping takes it", "[coast]") {
  FedBlock stepped(50e-6), coasted(50e-6);
  const int n = 1000;  // 0.6 m/s over n steps (of some 36 ns): well short of the 50 um gap
  const double span = n * coasted.s.dt;
  REQUIRE(0.6 * span < 30e-6);
  REQUIRE(coasted.s.can_coast(n));
  REQUIRE(coasted.s.coast(n));
  for (int k = 0; k < n; ++k) stepped.s.step();
  CHECK(coasted.s.coasted_steps == n);
  CHECK(coasted.s.step_count == stepped.s.step_count);
  CHECK(coasted.s.time == stepped.s.time);  // the same clock, step by step
  CHECK(coasted.s.clamps[0].state.displacement == stepped.s.clamps[0].state.displacement);
  // stepping adds round-off (some 1e-16 N of force from the rounded positions); the positions
  // agree to a few ulps of the drift
  const double d = largest_distance(coasted.s.state.x, stepped.s.state.x);
  INFO("largest distance between coasted and stepped positions " << d << " m");
  CHECK(d < 1e-15);
  CHECK(largest_distance(coasted.s.state.v, stepped.s.state.v) < 1e-12);
  CHECK(coasted.s.bonds.count_intact() == stepped.s.bonds.count_intact());
  // and it steps on from there as the stepped one does, into the wall
  for (int k = 0; k < 3000; ++k) {
    coasted.s.step();
    stepped.s.step();
  }
  REQUIRE(stepped.s.walls[0].state.force.norm() > 0);  // the block has reached the wall
  CHECK(coasted.s.walls[0].state.force.norm() == Approx(stepped.s.walls[0].state.force.norm()).epsilon(1e-6));
}

TEST_CASE("Coasting: refused with the wall within reach, gravity, a spin, a net force, a ramping clamp or the setting off", "[coast]") {
  const int n = 1000;
  SECTION("the wall within the span's travel") {
    FedBlock b(10e-6);  // 0.6 m/s x n steps is more than 10 um
    REQUIRE(0.6 * n * b.s.dt > 10e-6);
    CHECK_FALSE(b.s.can_coast(n));
    CHECK(b.s.can_coast(n / 10));  // a shorter span still fits
  }
  SECTION("gravity on the free spheres") {
    FedBlock b(2e-3, 9.81);  // the forces hold the free spheres' weight
    CHECK_FALSE(b.s.can_coast(n));
    CHECK_FALSE(b.s.can_coast(1));  // after 20 steps of it the free spheres are out of step with the clamp
  }
  SECTION("a sphere that spins") {
    FedBlock b(2e-3);
    b.s.state.w.back() = sim::Vec3(0, 0, 1.0);
    CHECK_FALSE(b.s.can_coast(n));
  }
  SECTION("a sphere out of step with the clamp") {
    FedBlock b(2e-3);
    b.s.state.v.back().x() += 1e-6;
    CHECK_FALSE(b.s.can_coast(n));
  }
  SECTION("a net force") {
    FedBlock b(2e-3);
    b.s.state.f.back() = sim::Vec3(1e-6, 0, 0);
    CHECK_FALSE(b.s.can_coast(n));
  }
  SECTION("a clamp on a prescribed path still ramping") {
    FedBlock b(2e-3);
    b.s.clamps[0].external_motion = false;
    b.s.clamps[0].motion.velocity = sim::Vec3(0, 0.6, 0);
    b.s.clamps[0].motion.ramp_time = 1.0;
    CHECK_FALSE(b.s.can_coast(n));
  }
  SECTION("the setting off") {
    FedBlock b(2e-3);
    b.s.settings.coast = false;
    CHECK_FALSE(b.s.coast(n));
    CHECK(b.s.coasted_steps == 0);
  }
}

TEST_CASE("Coasting: a wall's travel bound counts a spin about its symmetry axis at most its tolerance", "[coast]") {
  sim::Wall w;
  w.kind = sim::WallKind::cylinder;
  w.radius = 0.2;
  w.half_length = 0.01;
  w.axis_local = sim::Vec3::UnitZ();
  w.external_motion = true;
  w.state.angular_velocity = sim::Vec3(0, 0, 60);  // a spinning rod: its surface does not move
  CHECK(w.travel_bound(1e-4) == 0.0);
  w.state.velocity = sim::Vec3(0.5, 0, 0);
  CHECK(w.travel_bound(1e-4) == Approx(0.5e-4));
  w.state.angular_velocity = sim::Vec3(2, 0, 60);  // and a swing across its axis: reach x angle
  CHECK(w.travel_bound(1e-4) == Approx(0.5e-4 + 2 * 1e-4 * 0.21));
}
