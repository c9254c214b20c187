// Section-quality metrics on synthetic faces with known answers (docs/section_quality.md).
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "stem/section_quality.hpp"

using sim::Vec3;

namespace {
// A square patch of spheres (radius r, pitch 2r) in columns across the plane x = 0, their tops
// (stubble side) at height `top(u, v)`.
stem::SectionInput patch(double r, int n, const std::function<double(double, double)>& top) {
  stem::SectionInput in;
  in.plane_point = Vec3::Zero();
  in.plane_normal = Vec3::UnitX();
  in.cell = 2 * r;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double y = (i + 0.5) * 2 * r, z = (j + 0.5) * 2 * r;
      // two spheres per column: the face is the upper one's top
      for (double below : {0.0, 2 * r}) {
        in.position.emplace_back(top(y, z) - r - below, y, z);
        in.radius.push_back(r);
        in.side.push_back(-1);
      }
    }
  return in;
}
}  // namespace

TEST_CASE("Section quality: a planar cut has zero roughness and nothing torn", "[section]") {
  const double r = 0.5e-3;
  auto in = patch(r, 6, [](double, double) { return -1.5e-3; });
  in.blade_half_thickness = 1.5e-3;
  const auto q = stem::face_quality(in, -1);
  CHECK(q.columns == 36);
  CHECK(q.rq == Approx(0).margin(1e-15));
  CHECK(q.peak_to_valley == Approx(0).margin(1e-15));
  CHECK(q.mean_height == Approx(-1.5e-3));
  CHECK(q.torn_fraction == 0.0);
  // no sphere on the free side: an empty face
  CHECK(stem::face_quality(in, +1).columns == 0);
}

TEST_CASE("Section quality: a step of height s gives peak-to-valley s and Rq s/2 on equal halves", "[section]") {
  const double r = 0.5e-3, s = 2.4e-3;
  auto in = patch(r, 6, [&](double y, double) { return y < 3e-3 ? -1.5e-3 : -1.5e-3 - s; });
  in.blade_half_thickness = 1.5e-3;
  const auto q = stem::face_quality(in, -1);
  CHECK(q.columns == 36);
  CHECK(q.peak_to_valley == Approx(s).epsilon(1e-12));
  CHECK(q.rq == Approx(s / 2).epsilon(1e-12));
  // the lower half lies 2.4 mm (more than a cell, 1 mm) below the blade's face: torn
  CHECK(q.torn_fraction == Approx(0.5));
}

TEST_CASE("Section quality: damage depth and count from the broken bonds of the face's side", "[section]") {
  auto in = patch(0.5e-3, 2, [](double, double) { return 0.0; });
  in.breaks = {Vec3(-1e-3, 0, 0), Vec3(-3e-3, 0, 0), Vec3(2e-3, 0, 0)};
  in.break_side = {-1, -1, +1};
  const auto q = stem::face_quality(in, -1);
  CHECK(q.broken_bonds == 2);
  CHECK(q.damage_mean == Approx(2e-3));
  CHECK(q.damage_max == Approx(3e-3));
  in.break_side.pop_back();
  CHECK_THROWS_WITH(stem::face_quality(in, -1), Catch::Contains("differ in size"));
}
