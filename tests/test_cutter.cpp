// The cutter mesh generator: a closed solid of the right volume, the bevel where the spec puts
// it (flat face straight to the tip, the land at the tip), teeth cut into the rim only.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "machine/cutter_mesh.hpp"
#include "machine/cutting_run.hpp"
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
  int rim = 0;  // vertices of the rim's corner on the flat face: one per segment
  for (const auto& p : m->vertices()) {
    const double r = std::hypot(p.x(), p.y());
    r_max = std::max(r_max, r);
    if (r > R - 1e-9) zmax_at_tip = std::max(zmax_at_tip, p.z());
    if (r > R - 1e-9 && std::abs(p.z() + 0.5 * t) < 1e-12) ++rim;
  }
  CHECK(r_max == Approx(R));
  CHECK(zmax_at_tip == Approx(-0.5 * t + land));  // single bevel: tip on the flat face side
  CHECK(2 * R * std::sin(kPi / rim) <= 0.5e-3);
  // near the rim, where the stem touches, the faces' triangles are compact: none longer than
  // 8 mm within 12 mm of the edge (a sliver to the bore would make every query there slow)
  double longest = 0;
  for (const auto& f : m->triangles()) {
    const auto &a = m->vertices()[f[0]], &b = m->vertices()[f[1]], &c = m->vertices()[f[2]];
    if (std::min({std::hypot(a.x(), a.y()), std::hypot(b.x(), b.y()), std::hypot(c.x(), c.y())}) < R - bw - 12e-3) continue;
    longest = std::max({longest, (a - b).norm(), (b - c).norm(), (c - a).norm()});
  }
  CHECK(longest <= 8e-3);  // the bevel's slant (6.98 mm) is the longest there
}

TEST_CASE("Cutter mesh: a double bevel is symmetric, teeth cut the rim and leave the body", "[machine][cutter]") {
  machine::CutterSpec s;
  s.double_bevel = true;
  s.teeth = 40;
  s.tooth_depth = 4e-3;
  const auto m = machine::make_cutter_mesh(s);
  CHECK(sim::open_edge_count(*m) == 0);
  double zlo = 1, zhi = -1, tip_min = 1, tip_max = 0;
  int tips = 0;
  for (const auto& p : m->vertices()) {
    const double r = std::hypot(p.x(), p.y());
    if (r > 0.2 - 1e-9) {
      zlo = std::min(zlo, p.z());
      zhi = std::max(zhi, p.z());
    }
    if (std::abs(p.z()) <= 0.025e-3 + 1e-12) {  // the tip's two rings (the land, centred)
      tip_min = std::min(tip_min, r);
      tip_max = std::max(tip_max, r);
      ++tips;
    }
  }
  CHECK(zlo == Approx(-0.025e-3));
  CHECK(zhi == Approx(0.025e-3));
  // the teeth: every tooth's tip at full radius, its gullet down by the depth (less one segment)
  const int per = tips / 2 / 40;
  CHECK(tip_max == Approx(0.2).epsilon(1e-12));
  CHECK(tip_min == Approx(0.2 - 4e-3 * (per - 1) / per).epsilon(1e-9));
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

TEST_CASE("Cutter placement: the radius at the radial angle passes through the stem's axis, the rim starts approach_gap from the stem, and tilt turns the axis", "[cutter][cutting]") {
  machine::CuttingSetup s;
  s.geometry.diameter = 6e-3;
  s.cut_position = -20e-3;
  s.approach_gap = 0.5e-3;
  const double R = 0.2;
  const sim::Vec3 axis_point(-20e-3, 0, 0);  // the stem's axis in the cut plane
  for (double deg : {0.0, 15.0, 30.0, 40.0, 60.0}) {
    for (double tilt : {0.0, 10.0}) {
      for (bool flat : {true, false}) {
        s.radial_angle = deg * sim::kPi / 180;
        s.tilt = tilt * sim::kPi / 180;
        s.flat_face_to_stubble = flat;
        const auto p = machine::place_cutter(s, R);
        INFO("radial " << deg << " deg, tilt " << tilt << " deg, " << (flat ? "flat" : "bevel"));
        // the contact point is on the rim, in the disc's plane
        CHECK((p.contact_point - p.centre).norm() == Approx(R).epsilon(1e-12));
        CHECK(std::abs((p.contact_point - p.centre).dot(p.axis)) < 1e-12);
        // on the radius through the stem's axis, approach_gap from the 3 mm surface
        CHECK((p.contact_point - axis_point).norm() == Approx(3.5e-3).epsilon(1e-12));
        CHECK((p.centre - axis_point).norm() == Approx(R + 3.5e-3).epsilon(1e-12));
        // the radius to it makes the radial angle with the line of feed
        const sim::Vec3 radius = (p.contact_point - p.centre).normalized();
        CHECK(std::acos(std::clamp(-radius.y(), -1.0, 1.0)) * 180 / sim::kPi == Approx(deg).margin(1e-9));
        // the axis: +-x turned by the tilt about the feed direction
        CHECK(std::abs(p.axis.y()) < 1e-15);
        CHECK(std::acos(std::abs(p.axis.x())) * 180 / sim::kPi == Approx(tilt).margin(1e-9));
        CHECK((p.axis.x() > 0) == flat);
        if (tilt == 0) {
          // the rim, sampled round the disc, never comes nearer the stem's surface than the gap
          // (until 2026-12-25 it reached 0.31 mm inside a 6 mm stem at 40 degrees)
          const sim::Vec3 e1 = (p.contact_point - p.centre).normalized(), e2 = p.axis.cross(e1).normalized();
          double nearest = 1e300;
          for (int k = -2000; k <= 2000; ++k) {
            const double a = k * 1e-4;  // +-0.2 rad round the disc from the contact point
            const sim::Vec3 q = p.centre + R * (std::cos(a) * e1 + std::sin(a) * e2);
            nearest = std::min(nearest, std::hypot(q.y(), q.z()) - 3e-3);
          }
          CHECK(nearest == Approx(0.5e-3).epsilon(1e-6));
        }
      }
    }
  }
}

TEST_CASE("Cutter placement with the blade's mesh: no vertex starts nearer the stem than approach_gap, tilted at a radial angle too, and head on nothing moves", "[cutter][cutting]") {
  machine::CuttingSetup s;
  s.geometry.diameter = 6e-3;
  s.geometry.length = 100e-3;
  s.cut_position = -20e-3;
  s.approach_gap = 0.5e-3;
  s.cutter_mesh = sim::load_mesh("meshes/cutter_d400_t3_bevel25.obj", 1e-3, true);
  double R = 0;
  for (const auto& v : s.cutter_mesh->vertices()) R = std::max(R, std::hypot(v.x(), v.y()));
  // the nearest approach of the posed mesh's vertices to the 3 mm surface, as the wall is posed
  auto nearest = [&](const machine::CutterPlacement& p) {
    const sim::Quat q = sim::Quat::FromTwoVectors(sim::Vec3::UnitZ(), p.axis);
    double c = 1e300;
    for (const auto& v : s.cutter_mesh->vertices()) {
      const sim::Vec3 w = p.centre + q * v;
      if (std::abs(w.x()) <= 50e-3) c = std::min(c, std::hypot(w.y(), w.z()) - 3e-3);
    }
    return c;
  };
  bool moved_some = false;
  for (double tilt : {0.0, 10.0, 30.0}) {
    for (double deg : {0.0, 20.0, 40.0}) {
      for (bool flat : {true, false}) {
        s.radial_angle = deg * sim::kPi / 180;
        s.tilt = tilt * sim::kPi / 180;
        s.flat_face_to_stubble = flat;
        machine::CuttingSetup bare = s;
        bare.cutter_mesh = nullptr;
        const auto analytic = machine::place_cutter(bare, R), p = machine::place_cutter(s, R);
        INFO("radial " << deg << " tilt " << tilt << " " << (flat ? "flat" : "bevel") << " analytic " << nearest(analytic) * 1e3
                       << " mm placed " << nearest(p) * 1e3 << " mm");
        CHECK(nearest(p) >= 0.5e-3 - 1e-9);
        if (nearest(analytic) >= 0.5e-3 - 1e-9) {
          CHECK(p.centre == analytic.centre);  // clear already (head on always: the rim's point is the nearest): bit for bit
        } else {
          CHECK(nearest(p) <= 0.5e-3 + 1e-6);  // moved back no further than it needs
          // on the same radius through the stem's axis, further out
          CHECK((p.centre - analytic.centre).cross(analytic.centre - analytic.contact_point).norm() < 1e-12);
          CHECK((p.centre - analytic.centre).dot(analytic.centre - analytic.contact_point) > 0);
        }
        if (tilt == 0) CHECK(p.centre == analytic.centre);
        if (nearest(analytic) < 0) moved_some = true;
      }
    }
  }
  // the case the correction is for: tilted 30 degrees at 40 degrees radial, bevel to the stubble,
  // the analytic placement's blade starts 0.23 mm inside the stem
  CHECK(moved_some);
}

