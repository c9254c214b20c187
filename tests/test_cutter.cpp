// The cutter mesh generator: a closed solid of the right volume, the bevel where the spec puts
// it (flat face straight to the tip, the land at the tip), teeth cut into the rim only.
#include <catch2/catch.hpp>
#include <cmath>

#include "machine/cutter_mesh.hpp"
#include "sim/mesh_io.hpp"

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("Cutter mesh: closed, outward, and its volume is the disc's less the bevel (Pappus)", "[machine][cutter]") {
  machine::CutterSpec s;  // 400 mm, 3 mm, bore 30 mm, 25 degree single bevel, land 0.05 mm
  const auto m = machine::make_cutter_mesh(s);
  CHECK(sim::open_edge_count(*m) == 0);
  const double R = 0.2, rb = 0.015, t = 3e-3, land = 0.05e-3;
  const double bw = (t - land) / std::tan(25.0 * kPi / 180.0);
  CHECK(machine::bevel_width(s) == Approx(bw));
  // the bevel removes a triangle of the profile: area bw (t - land) / 2, centroid at R - bw / 3
  const double V = kPi * (R * R - rb * rb) * t - 2 * kPi * (R - bw / 3) * 0.5 * bw * (t - land);
  CHECK(sim::enclosed_volume(*m) == Approx(V).epsilon(1e-5));  // the polygon's chord error is ~1e-6
  // the rim is resolved at the particle scale: segments of at most 0.5 mm
  double zmax_at_tip = -1, r_max = 0;
  for (const auto& p : m->vertices()) {
    const double r = std::hypot(p.x(), p.y());
    r_max = std::max(r_max, r);
    if (r > R - 1e-9) zmax_at_tip = std::max(zmax_at_tip, p.z());
  }
  CHECK(r_max == Approx(R));
  CHECK(zmax_at_tip == Approx(-0.5 * t + land));  // single bevel: tip on the flat face side
  const double segment = 2 * R * std::sin(kPi / (m->vertices().size() / 5));
  CHECK(segment <= 0.5e-3);
}

TEST_CASE("Cutter mesh: a double bevel is symmetric; teeth cut the rim and leave the body", "[machine][cutter]") {
  machine::CutterSpec s;
  s.double_bevel = true;
  s.teeth = 40;
  s.tooth_depth = 4e-3;
  const auto m = machine::make_cutter_mesh(s);
  CHECK(sim::open_edge_count(*m) == 0);
  double zlo = 1, zhi = -1, rmin_face = 1;
  for (const auto& p : m->vertices()) {
    const double r = std::hypot(p.x(), p.y());
    if (r > 0.2 - 1e-9) {
      zlo = std::min(zlo, p.z());
      zhi = std::max(zhi, p.z());
    }
    if (std::abs(std::abs(p.z()) - 1.5e-3) < 1e-12 && r > 0.1) rmin_face = std::min(rmin_face, r);
  }
  CHECK(zlo == Approx(-0.025e-3));  // the land, centred
  CHECK(zhi == Approx(0.025e-3));
  // the faces' outer ring drops by at most the tooth depth below where the bevel starts
  CHECK(rmin_face >= 0.2 - machine::bevel_width(s) - 4e-3 - 1e-9);
  CHECK(rmin_face < 0.2 - machine::bevel_width(s) - 3.5e-3);
  // bad specs are one clear error naming the parameter
  machine::CutterSpec b;
  b.bevel_angle = 95;
  CHECK_THROWS_WITH(machine::make_cutter_mesh(b), Catch::Contains("bevel_angle"));
  b = {};
  b.bore_diameter = 0.39;
  CHECK_THROWS_WITH(machine::make_cutter_mesh(b), Catch::Contains("bore_diameter"));
  b = {};
  b.teeth = 10;
  CHECK_THROWS_WITH(machine::make_cutter_mesh(b), Catch::Contains("tooth_depth"));
}

TEST_CASE("The committed cutter mesh loads through assimp as a closed solid of the generator's volume", "[machine][cutter]") {
  const auto m = sim::load_mesh("meshes/cutter_d400_t3_bevel25.obj", 1e-3, true);
  const auto g = machine::make_cutter_mesh(machine::CutterSpec{});
  CHECK(m->triangles().size() == g->triangles().size());
  CHECK(sim::enclosed_volume(*m) == Approx(sim::enclosed_volume(*g)).epsilon(1e-6));  // assimp reads floats
}
