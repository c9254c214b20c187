// Mass properties of closed meshes against the solids' analytic values, and the bench's
// generated parts: closed, outward, clear of the stem.
#include <catch2/catch.hpp>
#include <cmath>

#include "machine/bench_parts.hpp"
#include "machine/cutter_mesh.hpp"
#include "sim/mass_properties.hpp"

using sim::Vec3;

TEST_CASE("Mass properties: a box and a cylinder match their formulas", "[mesh][mass]") {
  // box 2a x 2b x 2c, moved off the origin: the centroid moves, the inertia about it does not
  const double a = 0.03, b = 0.01, c = 0.02;
  const auto box = sim::make_box_mesh(Vec3(a, b, c));
  std::vector<Vec3> moved;
  for (const auto& v : box->vertices()) moved.push_back(v + Vec3(0.5, -0.2, 0.1));
  const sim::TriangleMesh shifted(moved, box->triangles(), "box");
  const auto m = sim::mass_properties(shifted);
  const double V = 8 * a * b * c;
  CHECK(m.volume == Approx(V).epsilon(1e-12));
  CHECK((m.centroid - Vec3(0.5, -0.2, 0.1)).norm() < 1e-12);
  CHECK(m.inertia(0, 0) == Approx(V * (4 * b * b + 4 * c * c) / 12).epsilon(1e-10));
  CHECK(m.inertia(1, 1) == Approx(V * (4 * a * a + 4 * c * c) / 12).epsilon(1e-10));
  CHECK(m.inertia(2, 2) == Approx(V * (4 * a * a + 4 * b * b) / 12).epsilon(1e-10));
  CHECK(std::abs(m.inertia(0, 1)) < 1e-9 * m.inertia(0, 0));
  // a cylinder of 256 facets about y: the polygon's area and its polar moment
  const int n = 256;
  const double R = 0.1, L = 0.024;
  const auto cyl = sim::make_cylinder_mesh(R, L, n);
  const auto mc = sim::mass_properties(*cyl);
  const double area = 0.5 * n * R * R * std::sin(2 * sim::kPi / n);
  CHECK(mc.volume == Approx(area * L).epsilon(1e-10));
  // the regular polygon's polar moment: (n R^4 / 12) sin(2 pi/n) (2 + cos(2 pi/n)) per unit length
  const double J = n * std::pow(R, 4) / 12 * std::sin(2 * sim::kPi / n) * (2 + std::cos(2 * sim::kPi / n)) * L;
  CHECK(mc.inertia(1, 1) == Approx(J).epsilon(1e-10));
  CHECK(mc.inertia(1, 1) == Approx(0.5 * sim::kPi * R * R * L * R * R).epsilon(1e-3));  // the round disc's
}

TEST_CASE("Mass properties: the cutter mesh weighs what a 400 mm x 3 mm steel disc does", "[mesh][mass][cutter]") {
  machine::CutterSpec spec;
  const auto mesh = machine::make_cutter_mesh(spec);
  const auto m = sim::mass_properties(*mesh);
  const double R = 0.5 * spec.diameter, rb = 0.5 * spec.bore_diameter;
  // the solid of revolution: thickness t inside the bevel, falling linearly to the land at the tip
  const double w = machine::bevel_width(spec), t = spec.thickness, land = spec.edge_land;
  double V = 0, Iz = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double r = rb + (R - rb) * (k + 0.5) / n, dr = (R - rb) / n;
    const double th = r < R - w ? t : land + (t - land) * (R - r) / w;
    V += 2 * sim::kPi * r * th * dr;
    Iz += 2 * sim::kPi * r * r * r * th * dr;
  }
  CHECK(m.volume == Approx(sim::enclosed_volume(*mesh)).epsilon(1e-9));
  CHECK(m.volume == Approx(V).epsilon(2e-4));   // the bore and rim are polygons of fine segments
  CHECK(m.inertia(2, 2) == Approx(Iz).epsilon(2e-4));
  CHECK(std::abs(m.centroid.x()) < 1e-6);
  CHECK(std::abs(m.centroid.y()) < 1e-6);
}

TEST_CASE("Bench parts: every part a closed outward solid, the clamp and carriage clear of the stem and the disc", "[mesh][bench]") {
  const machine::BenchLayout L;
  const auto parts = machine::make_bench_parts(L);
  REQUIRE(parts.size() == machine::bench_part_roles().size());
  for (const auto& p : parts) {
    INFO(p.name);
    CHECK(sim::open_edge_count(*p.mesh) == 0);
    CHECK(sim::enclosed_volume(*p.mesh) > 0);
    CHECK(p.mesh->closed_solid());
  }
  auto find = [&](const std::string& n) {
    for (const auto& p : parts)
      if (p.name == n) return p;
    FAIL("no part " << n);
    return parts[0];
  };
  const auto clamp = find("clamp"), carriage = find("carriage"), pulley = find("driven_pulley");
  CHECK(clamp.rides == machine::Rides::carriage);
  CHECK(pulley.rides == machine::Rides::cutter);
  // the stem's axis (y = z = 0) runs through the clamp's gap, not through a jaw
  for (double x = L.stem_end + 1e-3; x < L.stem_end + L.clamp_length; x += 2e-3)
    CHECK_FALSE(clamp.mesh->contains(Vec3(x, 0, 0)));
  // the jaws hold it from both sides
  CHECK(clamp.mesh->contains(Vec3(L.stem_end + 0.01, 0, -0.5 * L.stem_diameter - 1e-3)));
  CHECK(clamp.mesh->contains(Vec3(L.stem_end + 0.01, 0, 0.5 * L.stem_diameter + 1e-3)));
  // the carriage stays on the stubble side of the disc's plane (x = cutter centre - 1.5 mm)
  for (const auto& v : carriage.mesh->vertices()) CHECK(v.x() < L.cutter_centre.x() - 1.5e-3);
  // the driven pulley turns about the cutter's axis: its centroid on it
  const auto m = sim::mass_properties(*pulley.mesh);
  CHECK(std::hypot(m.centroid.y() - L.cutter_centre.y(), m.centroid.z() - L.cutter_centre.z()) < 1e-9);
}
