// The compression, tension and shear rigs: the dog-bone's geometry, Newton's third law at every
// fixture, and reduced runs that fracture.
#include <catch2/catch.hpp>
#include <cmath>

#include "scenario/lab_scenario.hpp"
#include "stem/dogbone.hpp"
#include "stem/lab_test.hpp"
#include "stem/shear_test.hpp"

namespace {

stem::LabSetup tiny(const std::string& name) {
  scenario::ScenarioReader r("scenarios/tests/reduced/" + name + ".toml");
  auto s = scenario::read_lab_setup(r);
  r.check_all_used();
  s.solver.threads = 1;
  return s;
}

sim::Vec3 total_particle_force(const sim::Simulation& s) {
  sim::Vec3 f = sim::Vec3::Zero();
  for (const auto& fi : s.state.f) f += fi;
  return f;
}

}  // namespace

TEST_CASE("Dog-bone generator: the neck diameter and fillet geometry asked for", "[lab][dogbone]") {
  stem::DogboneSpec d;  // neck 1.10 mm x 6 mm, fillet radius 1 mm, shoulders 2.2 mm x 2 mm
  const double rn = 0.55e-3, rs = 1.1e-3, rho = 1e-3;
  // the fillet: a circular arc of radius rho tangent to the neck, meeting the shoulder radius
  const double uf = std::sqrt(rho * rho - (rho - (rs - rn)) * (rho - (rs - rn)));
  CHECK(d.fillet_length() == Approx(uf).epsilon(1e-12));
  CHECK(d.total_length() == Approx(6e-3 + 2 * (uf + 2e-3)).epsilon(1e-12));
  CHECK(d.profile_radius(0) == Approx(rn));
  CHECK(d.profile_radius(2.99e-3) == Approx(rn));
  for (double u : {0.1e-3, 0.4e-3, 0.8e-3}) {
    const double x = 3e-3 + u;
    // on the circle centred (3 mm, rn + rho)
    CHECK(std::hypot(u, d.profile_radius(x) - (rn + rho)) == Approx(rho).epsilon(1e-12));
    CHECK(d.profile_radius(-x) == Approx(d.profile_radius(x)));
  }
  // tangent to the neck: the slope vanishes where the fillet starts
  const double e = 1e-7;
  CHECK((d.profile_radius(3e-3 + e) - rn) / e < 1e-3);
  CHECK(d.profile_radius(3e-3 + uf + 1e-9) == Approx(rs));
  // the volume of the solid of revolution, against the closed form of its parts
  const double neck = sim::kPi * rn * rn * 6e-3, shoulders = 2 * sim::kPi * rs * rs * 2e-3;
  // fillet: int_0^uf pi (c - sqrt(rho^2 - u^2))^2 du with c = rn + rho
  const double c = rn + rho;
  auto F = [&](double u) {
    const double s = std::sqrt(rho * rho - u * u);
    return c * c * u - c * (u * s + rho * rho * std::asin(u / rho)) + rho * rho * u - u * u * u / 3;
  };
  CHECK(d.volume() == Approx(neck + shoulders + 2 * sim::kPi * (F(uf) - F(0))).epsilon(1e-5));

  for (int rings : {1, 2, 3}) {
    d.neck_rings = rings;
    const auto p = stem::pack_dogbone(d);
    const double h = d.pitch();
    double neck_outer = 0, max_outer = 0;
    std::vector<int> per_layer(p.layers, 0);
    for (const auto& s : p.sites) {
      ++per_layer[s.layer];
      const double r = std::hypot(s.x.y(), s.x.z()) + 0.5 * h;  // outer edge of the sphere's cell
      max_outer = std::max(max_outer, r);
      if (std::abs(s.x.x()) < 3e-3 - h) neck_outer = std::max(neck_outer, r);
      // every cell lies inside the profile, and within one pitch of it
      CHECK(r <= d.profile_radius(s.x.x()) + 1e-12);
      CHECK(s.radius == Approx(0.49 * h));
    }
    // the neck's cells reach exactly the neck radius: its diameter is the one asked for
    CHECK(2 * neck_outer == Approx(1.10e-3).epsilon(1e-12));
    CHECK(max_outer > rs - h);
    for (int L = 0; L < p.layers; ++L) {
      const double x = -0.5 * p.layers * h + (L + 0.5) * h;
      if (std::abs(x) < 3e-3 - h) CHECK(per_layer[L] == 1 + 3 * rings * (rings + 1));
    }
  }
  d.shoulder_diameter = 1.0e-3;
  CHECK_THROWS_AS(stem::pack_dogbone(d), sim::UserError);
}

TEST_CASE("Action equals reaction at every wall fixture (bending rods, compression plates, shear blade and blocks)",
          "[lab][balance]") {
  for (const char* name : {"bending", "compression", "shear"}) {
    auto rig = stem::build_rig(tiny(name));
    sim::Simulation& s = *rig.sim;
    int k = 0;
    while (rig.force() < 50 && k++ < 200000) s.step();
    for (int j = 0; j < 300; ++j) s.step();  // loaded, contacts on every fixture
    // Remove one fixture at a time from a copy: the force on the stem changes by exactly what
    // the fixture's load cell says the stem does to it (reversed).
    sim::Simulation all = s;
    all.prepare();
    const sim::Vec3 f_all = total_particle_force(all);
    double worst = 0, scale = 0;
    for (size_t w = 0; w < all.walls.size(); ++w) {
      sim::Simulation without = s;
      without.walls.erase(without.walls.begin() + static_cast<long>(w));
      without.prepare();
      const sim::Vec3 on_stem = f_all - total_particle_force(without);
      const sim::Vec3 load_cell = all.walls[w].state.force;
      INFO(name << " fixture " << all.walls[w].name << ": on the stem " << on_stem.transpose() << " N, load cell "
                << load_cell.transpose() << " N");
      CHECK((on_stem + load_cell).norm() <= 1e-3 * std::max(1e-9, load_cell.norm()));
      worst = std::max(worst, (on_stem + load_cell).norm());
      scale = std::max(scale, load_cell.norm());
    }
    INFO(name << ": largest fixture force " << scale << " N, worst gap " << worst << " N");
    CHECK(scale > 50);
  }
}

TEST_CASE("Action equals reaction at the tension grips: each reads the bonds that cross into it", "[lab][balance]") {
  auto rig = stem::build_rig(tiny("tension"));
  sim::Simulation& s = *rig.sim;
  int k = 0;
  while (rig.force() < 10 && k++ < 200000) s.step();
  std::vector<int> in_clamp(s.model.size(), -1);
  for (size_t c = 0; c < s.clamps.size(); ++c)
    for (int p : s.clamps[c].particles) in_clamp[p] = static_cast<int>(c);
  for (size_t c = 0; c < s.clamps.size(); ++c) {
    // the force the free part of the specimen exerts on the grip, from the bond table alone
    sim::Vec3 crossing = sim::Vec3::Zero();
    int n = 0;
    for (int b = 0; b < s.bond_model.size(); ++b) {
      if (!s.bonds.intact[b]) continue;
      const int i = s.bond_model.i[b], j = s.bond_model.j[b];
      const bool ci = in_clamp[i] == static_cast<int>(c), cj = in_clamp[j] == static_cast<int>(c);
      if (ci == cj) continue;
      crossing += cj ? s.bonds.force_j[b] : sim::Vec3(-s.bonds.force_j[b]);
      ++n;
    }
    INFO(s.clamps[c].name << ": " << n << " crossing bonds carry " << crossing.transpose() << " N, load cell "
                          << s.clamps[c].state.force.transpose() << " N");
    CHECK(n > 10);
    CHECK(crossing.norm() > 5);
    CHECK((crossing - s.clamps[c].state.force).norm() <= 1e-3 * crossing.norm());
  }
  // and the two grips are pulled equally and oppositely, up to the specimen's inertia in this
  // fast reduced run (1 m/s)
  CHECK(s.clamps[0].state.force.x() > 5);
  CHECK(s.clamps[0].state.force.x() == Approx(-s.clamps[1].state.force.x()).epsilon(0.05));
}

TEST_CASE("Single shear: the stem held on one side only, one plane shears at the block's face, below the double shear's peak", "[lab][shear]") {
  auto two = tiny("shear");
  auto one = tiny("shear");
  one.shear.planes = 1;
  const auto rig1 = stem::build_rig(one);
  const auto rig2 = stem::build_rig(two);
  // the blade and one support and hold-down (against two of each)
  CHECK(rig1.sim->walls.size() == 3);
  CHECK(rig2.sim->walls.size() == 5);
  for (const auto& w : rig1.sim->walls) CHECK(w.name.find("_right") == std::string::npos);
  CHECK(stem::describe_shear_rig(one).find("single shear") != std::string::npos);
  stem::RunOptions opt;
  const auto r1 = stem::run_lab(one, opt);
  const auto r2 = stem::run_lab(two, opt);
  INFO("single shear " << r1.curve.peak_force << " N (" << r1.breaks << " breaks), double " << r2.curve.peak_force << " N ("
                       << r2.breaks << ")");
  CHECK(r1.fractured);
  // one plane holds less than two, and more than half of them (the free side is pushed, not
  // sheared clean: bending adds to the plane's load)
  CHECK(r1.curve.peak_force < 0.9 * r2.curve.peak_force);
  CHECK(r1.curve.peak_force > 0.5 * r2.curve.peak_force);
  one.shear.planes = 3;
  CHECK_THROWS_WITH(stem::build_rig(one), Catch::Contains("allowed: 1 or 2"));
}

TEST_CASE("Reduced radial compression, axial tension and shear runs fracture", "[lab]") {
  for (const char* name : {"compression", "tension", "shear"}) {
    const auto setup = tiny(name);
    stem::RunOptions opt;
    const auto r = stem::run_lab(setup, opt);
    INFO(name << ": peak " << r.curve.peak_force << " N at " << r.curve.disp_at_peak * 1e3 << " mm, " << r.breaks
              << " breaks, bonds " << r.specimen.bonds << " -> " << r.bonds_intact_end);
    CHECK(r.fractured);
    CHECK(r.breaks > 20);
    CHECK(r.curve.peak_force > 50);
    CHECK(r.curve.slope > 0);
    CHECK(r.bonds_intact_end == r.specimen.bonds - r.breaks);
  }
}

TEST_CASE("The bonds a tension grip holds are passed by, and the run is the same bit for bit", "[lab][clamp]") {
  auto passed = stem::build_rig(tiny("tension"));
  auto setup = tiny("tension");
  setup.solver.pass_by_held_bonds = false;
  auto updated = stem::build_rig(setup);
  sim::Simulation& a = *passed.sim;
  sim::Simulation& b = *updated.sim;
  // the held bonds are those with both spheres in one grip
  std::vector<int> in_clamp(a.model.size(), -1);
  for (size_t c = 0; c < a.clamps.size(); ++c)
    for (int p : a.clamps[c].particles) in_clamp[p] = static_cast<int>(c);
  int inside = 0;
  for (int k = 0; k < a.bond_model.size(); ++k)
    inside += in_clamp[a.bond_model.i[k]] >= 0 && in_clamp[a.bond_model.i[k]] == in_clamp[a.bond_model.j[k]];
  CHECK(inside > 0);
  CHECK(a.held_bond_count() == inside);
  CHECK(b.held_bond_count() == 0);
  int k = 0;
  while (passed.force() < 10 && k++ < 200000) {
    a.step();
    b.step();
  }
  REQUIRE(passed.force() >= 10);
  bool same = updated.force() == passed.force();
  for (int p = 0; p < a.model.size(); ++p) same = same && a.state.x[p] == b.state.x[p] && a.state.w[p] == b.state.w[p];
  CHECK(same);
  // what makes it exact: the two spheres of a held bond move alike and do not turn
  double worst = 0;
  for (int q = 0; q < b.bond_model.size(); ++q)
    if (in_clamp[b.bond_model.i[q]] >= 0 && in_clamp[b.bond_model.i[q]] == in_clamp[b.bond_model.j[q]])
      worst = std::max({worst, std::abs(b.bonds.fn[q]), b.bonds.ft[q].norm(), b.bonds.force_j[q].norm()});
  CHECK(worst == 0.0);
}
