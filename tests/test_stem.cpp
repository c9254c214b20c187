// The stem generator (counts, bounds, tissues, bonds) and a reduced bending run that fractures.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario/lab_scenario.hpp"
#include "stem/bending_test.hpp"
#include "stem/packing.hpp"
#include "sim/triangle_mesh.hpp"

TEST_CASE("Stem packing: counts, bounds and tissues", "[stem]") {
  stem::CylinderSpec spec;  // 6 mm x 100 mm, pitch 1.02 mm, rings 6 + 10, r = 0.5 mm
  const auto p = stem::pack_cylinder(spec);
  CHECK(p.layers == 98);
  CHECK(p.per_layer == 17);
  CHECK(p.sites.size() == 1666);
  spec.length = 20e-3;
  const auto seg = stem::pack_cylinder(spec);
  CHECK(seg.sites.size() == 340);
  int phloem = 0;
  for (const auto& s : p.sites) {
    const double rho = std::hypot(s.x.y(), s.x.z());
    CHECK(rho + s.radius <= 3e-3 + 1e-9);  // inside the stem (less than 2 % proud at the ring)
    CHECK(std::abs(s.x.x()) + s.radius <= 50e-3 + 1e-9);
    phloem += s.tissue == stem::phloem;
  }
  CHECK(phloem == 98 * 10);
  // equal-area cells: every ring holds its share of the cross-section
  CHECK(p.ring_outer.back() == Approx(3e-3));
  CHECK(p.cell_area * 17 == Approx(sim::kPi * 9e-6));
  // a radius that makes spheres overlap is refused
  stem::CylinderSpec bad;
  bad.particle_radius = 0.6e-3;
  CHECK_THROWS_AS(stem::pack_cylinder(bad), sim::UserError);
}

TEST_CASE("Stem bonds: count equals an independent brute-force count, every sphere bonded", "[stem]") {
  stem::LabSetup setup;
  setup.bond = stem::BondSpec{};
  setup.bond.kn = 1e13;
  setup.bond.ks = 4e12;
  setup.bond.sigma_max = 2e8;
  setup.bond.tau_max = 1.5e8;
  setup.bond.disk = 0.5e-3;
  setup.bond.contact_radius_factor = 1.6;
  sim::Simulation s;
  const auto info = stem::build_cylinder_specimen(s, setup.geometry, setup.materials, setup.bond);
  int brute = 0;
  for (int i = 0; i < s.model.size(); ++i)
    for (int j = i + 1; j < s.model.size(); ++j)
      brute += (s.state.x[j] - s.state.x[i]).norm() < 1.6 * 1e-3;
  CHECK(info.bonds == brute);
  std::vector<int> deg(s.model.size(), 0);
  for (int b = 0; b < s.bond_model.size(); ++b) { ++deg[s.bond_model.i[b]]; ++deg[s.bond_model.j[b]]; }
  CHECK(*std::min_element(deg.begin(), deg.end()) >= 3);
  CHECK(info.bonds > 17 * 97);  // at least the axial bonds between the 98 layers
  // the scale reading gives R_B = scale x the smaller radius
  stem::BondSpec sc = setup.bond;
  sc.reading = stem::DiskReading::scale_of_smaller_radius;
  sc.disk = 0.93;
  CHECK(sc.disk_radius(0.5e-3, 0.6e-3) == Approx(0.465e-3));
}

TEST_CASE("A reduced bending run fractures", "[stem][bending]") {
  scenario::ScenarioReader r("scenarios/tests/reduced/bending.toml");
  auto setup = scenario::read_lab_setup(r);
  r.check_all_used();
  stem::RunOptions opt;
  const auto res = stem::run_lab(setup, opt);
  INFO("peak " << res.curve.peak_force << " N at " << res.curve.disp_at_peak * 1e3 << " mm, breaks " << res.breaks);
  CHECK(res.fractured);
  CHECK(res.breaks > 10);
  CHECK(res.curve.peak_force > 100);
  CHECK(res.bonds_intact_end < res.specimen.bonds);
  CHECK(res.curve.slope > 0);
}

TEST_CASE("Bending with a mesh indenter (FCL) gives the analytic rod's curve", "[stem][bending][mesh]") {
  // On the isotropic lattice: this checks the mesh contact path against the analytic one. (On
  // the wood set, whose cross-section is ten times softer, the indenter's local shape matters:
  // the 71-facet rod gave a 17 % lower peak and a 21 % higher slope; docs/stem.md.)
  scenario::ScenarioReader r("scenarios/tests/reduced/bending.toml");
  r.overlay_parameters("scenarios/parameters/isotropic.toml");
  auto setup = scenario::read_lab_setup(r);
  stem::RunOptions opt;
  const auto rod = stem::run_lab(setup, opt);
  // 71 facets: no vertex row at the bottom, so the stem meets flat facets, not the one edge
  // that lies exactly on the analytic cylinder
  setup.bending.indenter_mesh = sim::make_cylinder_mesh(0.5 * setup.bending.indenter_diameter, 12e-3, 71);
  const auto mesh = stem::run_lab(setup, opt);
  INFO("rod: peak " << rod.curve.peak_force << " N, slope " << rod.curve.slope << " N/m; mesh: peak "
                    << mesh.curve.peak_force << " N, slope " << mesh.curve.slope << " N/m");
  CHECK(mesh.fractured);
  CHECK(mesh.curve.peak_force == Approx(rod.curve.peak_force).epsilon(0.02));
  CHECK(mesh.curve.slope == Approx(rod.curve.slope).epsilon(0.03));
}

TEST_CASE("Scenario: a missing indenter mesh names the file, the key and the value", "[input][mesh]") {
  const std::string path = (std::filesystem::temp_directory_path() / "sc_missing_mesh.toml").string();
  std::ifstream in("scenarios/tests/tiny_bending_mesh_indenter.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  const std::string from = "../../meshes/indenter_rod_d10mm_l12mm.obj";
  t.replace(t.find(from), from.size(), "no_such_rod.stl");
  std::ofstream(path) << t;
  std::string msg;
  try {
    scenario::ScenarioReader rr(path);
    scenario::read_lab_setup(rr);
  } catch (const sim::UserError& e) {
    msg = e.what();
  }
  CHECK_THAT(msg, Catch::Contains(path) && Catch::Contains("test.indenter_mesh") && Catch::Contains("no_such_rod.stl") &&
                      Catch::Contains("does not exist"));
}
