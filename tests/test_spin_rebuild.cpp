// A spinning body of revolution moves no surface: the cutter spinning with no feed causes no
// neighbour rebuild (sim/revolution.hpp, Wall::moved_since_build), while a toothed cutter, whose
// spin does move its rim, and a fed cutter still do.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"
#include "machine/cutter_mesh.hpp"
#include "sim/mesh_io.hpp"
#include "sim/revolution.hpp"

namespace {

// A small stem of loose spheres just clear of a 400 mm cutter's rim, the cutter spun at
// 600 rpm about its axis (and optionally fed toward the stem); returns the rebuilds after
// prepare's own.
std::int64_t rebuilds_while_spinning(const machine::CutterSpec& spec, double feed, int steps) {
  sim::Simulation s;
  testing::two_materials(s, 0.5, 0.3, 0.0);
  s.settings.gravity.setZero();
  s.settings.threads = 1;
  const double r = 0.5e-3, R = 0.5 * spec.diameter;
  for (int k = 0; k < 5; ++k) testing::add_sphere(s, r, sim::Vec3(R + 2 * r, 0, 2.2 * r * (k - 2)));
  auto mesh = machine::make_cutter_mesh(spec);
  sim::Wall w;
  w.name = "cutter";
  w.kind = sim::WallKind::mesh;
  w.material = 1;
  w.mesh = mesh;
  const sim::Revolution rev = sim::revolution_about(*mesh, sim::Vec3::UnitZ());
  if (rev.is_revolution) {
    w.spin_axis_local = sim::Vec3::UnitZ();
    w.spin_tolerance = rev.tolerance;
  }
  w.motion.angular = sim::Vec3(0, 0, 600 * 2 * sim::kPi / 60);  // rad/s
  w.motion.velocity = sim::Vec3(feed, 0, 0);
  s.add_wall(w);
  s.settings.dt = 1e-7;
  s.prepare();
  const std::int64_t after_prepare = s.rebuild_count;
  for (int k = 0; k < steps; ++k) s.step();
  return s.rebuild_count - after_prepare;
}

}  // namespace

TEST_CASE("Revolution: a cutter without teeth is one, to a fraction of a micrometre, and a toothed one is not", "[machine][spin]") {
  machine::CutterSpec plain;
  const sim::Revolution rev = sim::revolution_about(*machine::make_cutter_mesh(plain), sim::Vec3::UnitZ());
  REQUIRE(rev.is_revolution);
  // 2 R (1 - cos(pi / n)) with n = ceil(2 pi R / 0.5 mm) = 2514 segments, plus twice the
  // rounding allowed per vertex, 1e-6 of the bounding radius (sqrt(R^2 + (t/2)^2))
  const int n = static_cast<int>(std::ceil(2 * sim::kPi * 0.2 / 0.5e-3));
  CHECK(rev.segments == n);
  const double rounding = 2e-6 * std::hypot(0.2, 1.5e-3);
  CHECK(rev.tolerance == Approx(2 * 0.2 * (1 - std::cos(sim::kPi / n)) + rounding).epsilon(1e-9));
  CHECK(rev.tolerance < 1e-6);  // a hundredth of a skin
  machine::CutterSpec toothed;
  toothed.teeth = 40;
  toothed.tooth_depth = 2e-3;
  CHECK_FALSE(sim::revolution_about(*machine::make_cutter_mesh(toothed), sim::Vec3::UnitZ()).is_revolution);
  // the shipped cutter files, their coordinates rounded to 1e-9 mm, are bodies of revolution too
  const auto file = sim::load_mesh("meshes/cutter_d400_t3_bevel25.obj", 1e-3, true);
  const sim::Revolution from_file = sim::revolution_about(*file, sim::Vec3::UnitZ());
  CHECK(from_file.is_revolution);
  CHECK(from_file.segments == n);
  CHECK(from_file.tolerance < 1e-6);
  // about another axis the plain cutter is no body of revolution
  CHECK_FALSE(sim::revolution_about(*machine::make_cutter_mesh(plain), sim::Vec3::UnitX()).is_revolution);
}

TEST_CASE("A spinning cutter with no feed causes no rebuild, but teeth or a feed do", "[machine][spin]") {
  machine::CutterSpec plain;
  // 2000 steps of 0.1 us at 600 rpm: 0.0126 rad, the rim moves 2.5 mm, 25 skins of 0.1 mm
  CHECK(rebuilds_while_spinning(plain, 0.0, 2000) == 0);
  machine::CutterSpec toothed;
  toothed.teeth = 40;
  toothed.tooth_depth = 2e-3;
  CHECK(rebuilds_while_spinning(toothed, 0.0, 2000) >= 20);
  // fed at 0.6 m/s: 0.12 mm of travel, at least one skin of 0.1 mm
  CHECK(rebuilds_while_spinning(plain, 0.6, 2000) >= 1);
}
