// The neighbour lists are rebuilt by each sphere's own allowance (sim/stages.hpp,
// allowed_displacement): a sphere flying free far from everything may travel its larger clearance
// before a rebuild, and still no contact is missed, with another sphere or with a wall.
#include <catch2/catch.hpp>

#include <random>

#include "helpers.hpp"

namespace {

// Pairs overlapping now, by brute force.
int overlapping_pairs(const sim::Simulation& s) {
  int c = 0;
  for (int a = 0; a < s.model.size(); ++a)
    for (int b = a + 1; b < s.model.size(); ++b) {
      const double reach = s.model.radius[a] + s.model.radius[b];
      c += (s.state.x[a] - s.state.x[b]).squaredNorm() < reach * reach;
    }
  return c;
}

}  // namespace

TEST_CASE("Spheres flying free rebuild the lists less often and miss no contact", "[grid][rebuild]") {
  sim::Simulation s;
  testing::two_materials(s, 0.5, 0.3, 0.0);
  s.settings.gravity.setZero();
  s.settings.threads = 1;
  const double r = 0.5e-3, pitch = 1.02e-3;
  // a bonded 4 x 4 x 4 block at rest, 2 mm above a plane wall at z = 0
  testing::add_bonded_block(s, 4, r, pitch, sim::Vec3(0, 0, 2e-3));
  // debris of two sizes, 3 to 12 mm from the block, flying at up to 20 m/s, some of them aimed:
  // at the block, at the wall, and head-on pairs
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const sim::Vec3 centre(1.5 * pitch, 1.5 * pitch, 2e-3 + 1.5 * pitch);
  for (int k = 0; k < 40; ++k) {
    sim::Vec3 dir(u(rng), u(rng), std::abs(u(rng)));
    dir.normalize();
    sim::Vec3 x = centre + (3e-3 + 9e-3 * std::abs(u(rng))) * dir;
    const double rk = k % 2 ? 0.22e-3 : r;
    sim::Vec3 v = 20.0 * sim::Vec3(u(rng), u(rng), u(rng));
    if (k % 5 == 0) v = -20.0 * dir;                 // at the block
    if (k % 5 == 1) {  // at the wall, from 1 to 3 mm above it
      x.z() = 1.5e-3 + 2e-3 * std::abs(u(rng));
      v = sim::Vec3(0, 0, -15.0);
    }
    s.state.v[testing::add_sphere(s, rk, x)] = v;
  }
  for (int k = 0; k < 3; ++k) {  // head-on pairs, 2 mm apart, closing at 30 m/s
    const sim::Vec3 x(-10e-3 - 5e-3 * k, 8e-3, 6e-3 + 3e-3 * k);
    s.state.v[testing::add_sphere(s, r, x)] = sim::Vec3(15, 0, 0);
    s.state.v[testing::add_sphere(s, 0.22e-3, x + sim::Vec3(2e-3, 0.1e-3, 0))] = sim::Vec3(-15, 0, 0);
  }
  s.add_wall(testing::plane_wall(sim::Vec3::Zero(), sim::Vec3::UnitZ()));
  s.prepare();
  const int steps = 6000;
  int contacts_seen = 0, wall_touches_seen = 0, missed = 0, missed_wall = 0;
  double vmax = 0;
  for (const auto& v : s.state.v) vmax = std::max(vmax, v.norm());
  for (int k = 0; k < steps; ++k) {
    s.step();
    const int brute = overlapping_pairs(s);
    contacts_seen += brute;
    missed += brute - s.contact_count();
    // every sphere overlapping the wall is one of its candidates
    for (int p = 0; p < s.model.size(); ++p) {
      if (s.state.x[p].z() >= s.model.radius[p]) continue;
      ++wall_touches_seen;
      bool listed = false;
      for (const auto& slot : s.walls[0].state.slots) listed |= slot.particle == p;
      missed_wall += !listed;
    }
  }
  // the old rule (every sphere may move half a skin) would have rebuilt every skin / (2 vmax dt) steps
  const double old_rule = steps * 2 * vmax * s.dt / s.neighbour_skin();
  INFO("contacts over the run " << contacts_seen << ", missed " << missed << "; wall touches " << wall_touches_seen
                                 << ", missed " << missed_wall << "; rebuilds " << s.rebuild_count << " (the half-skin rule: ~"
                                 << old_rule << ")");
  CHECK(contacts_seen > 0);
  CHECK(wall_touches_seen > 0);
  CHECK(missed == 0);
  CHECK(missed_wall == 0);
  CHECK(s.rebuild_count < 0.75 * old_rule);  // 86 against ~128 when written
}
