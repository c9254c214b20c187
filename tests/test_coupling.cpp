// The cutter's contact and the DEM-Bullet coupling: a sphere pressed on the face of the
// spinning cutter mesh feels friction along the face's surface velocity, and the force on the
// mesh is minus the force on the sphere; in a coupled run the load Bullet receives over its
// step is exactly the impulse the DEM exchanged over its sub-steps.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"
#include "machine/bench.hpp"
#include "machine/coupling.hpp"
#include "machine/cutter_mesh.hpp"

namespace {
using sim::Vec3;

sim::Wall cutter_wall() {
  sim::Wall w;
  w.name = "cutter";
  w.kind = sim::WallKind::mesh;
  w.material = 1;
  w.mesh = machine::make_cutter_mesh(machine::CutterSpec{});  // flat face at z = -1.5 mm
  return w;
}
}  // namespace

TEST_CASE("A sphere pressed on the spinning cutter's face: friction along the surface velocity, action = reaction", "[machine][coupling]") {
  sim::Simulation s;
  const double mu = 0.31, r = 0.5e-3, omega = 62.83;  // 600 rpm
  testing::two_materials(s, 0.5, mu, 0.0);
  // held in a clamp at rest, 10 um into the flat face, 150 mm from the axis on +x
  testing::add_sphere(s, r, Vec3(0.15, 0, -1.5e-3 - r + 10e-6));
  sim::Clamp hold;
  hold.name = "hold";
  hold.particles = {0};
  s.add_clamp(hold);
  sim::Wall w = cutter_wall();
  w.motion.angular = Vec3(0, 0, omega);  // prescribed spin, no ramp
  s.add_wall(std::move(w));
  s.settings.gravity.setZero();
  s.settings.dt = 2e-8;
  s.prepare();
  for (int k = 0; k < 3000; ++k) s.step();  // long enough for the tangential spring to reach sliding
  // the clamp reads what the cutter does to the held sphere; the wall, what the sphere does to it
  const Vec3 f = s.clamps[0].state.force, on_wall = s.walls[0].state.force;
  CHECK((f + on_wall).norm() < 1e-9 * on_wall.norm());
  const double N = -f.z();  // the face pushes the sphere down (-z, out of the disc)
  REQUIRE(N > 0);
  // the face at (0.15, 0) moves at omega x r = +y: friction drags the sphere along +y, at mu N (sliding)
  CHECK(f.y() == Approx(mu * N).epsilon(0.01));
  CHECK(std::abs(f.x()) < 0.02 * mu * N);
}

TEST_CASE("Coupled step: Bullet's load over its step is the impulse the DEM exchanged over its sub-steps", "[machine][coupling]") {
  sim::Simulation s;
  testing::two_materials(s, 0.5, 0.31, 0.0);
  const double m_r = 0.5e-3;
  testing::add_sphere(s, m_r, Vec3(0.15, 0, -1.5e-3 - m_r + 5e-6));
  s.add_wall(cutter_wall());
  s.external_force = {Vec3(0, 0, 0.5)};  // N, pressing the sphere up on the face
  s.settings.gravity.setZero();
  s.settings.dt = 2e-8;
  s.prepare();
  machine::BenchSpec spec;
  spec.step = 2e-6;  // a short Bullet step for the test: 100 sub-steps
  machine::Bench bench(spec);
  bench.set_cutter_speed(62.83);
  machine::BenchCoupling coupling(bench, s, 0, -1);
  CHECK(coupling.substeps() == 100);
  CHECK(s.dt * coupling.substeps() == Approx(spec.step).epsilon(1e-12));
  const double mass = 1014.0 * 4.0 / 3.0 * 3.14159265358979323846 * m_r * m_r * m_r;
  for (int k = 0; k < 5; ++k) {
    const Vec3 p0 = mass * s.state.v[0];
    coupling.advance();
    const Vec3 p1 = mass * s.state.v[0];
    // the sphere's momentum change = external impulse + the cutter's impulse on it; the cutter's
    // load in Bullet is minus the latter, averaged over the step
    const Vec3 from_cutter = (p1 - p0) - Vec3(0, 0, 0.5) * spec.step;
    const Vec3 to_bullet = coupling.cutter_load().force * spec.step;
    CHECK((from_cutter + to_bullet).norm() < 1e-6 * to_bullet.norm() + 1e-18);
    CHECK(to_bullet.norm() > 0);
  }
  // the cutter has slowed by what the friction torque took from it (and what the belt gave back)
  CHECK(std::abs(coupling.cutter_load().torque.z()) > 0);
}
