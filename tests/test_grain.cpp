// The stem as wood: Hankinson's off-axis bond values, the tissues' values on the right bonds,
// the Weibull strength scatter, and the isotropic limit (an equal L/T set is the old lattice).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "helpers.hpp"
#include "scenario/lab_scenario.hpp"
#include "stem/specimen.hpp"

namespace {
using sim::Vec3;
constexpr double kDeg = sim::kPi / 180;

stem::BondSpec wood_bond() {
  stem::BondSpec b;
  b.kn = 9.233e12;
  b.ks = 3.298e12;
  b.sigma_max = 1.5e8;
  b.tau_max = 1.1e8;
  b.disk = 0.5e-3;
  b.grain.kn.ratio = 0.1;
  b.grain.sigma.ratio = 1.0 / 16;
  b.grain.tau.ratio = 0.3;
  b.grain.sigma.exponent = 1.5;
  return b;
}

// Two spheres 1.02 mm apart at `theta` to the grain axis (x), bonded by build_specimen.
stem::Packing two_spheres(double theta) {
  stem::Packing p;
  p.sites.push_back({Vec3::Zero(), 0.5e-3, stem::xylem, 0, 1});
  p.sites.push_back({1.02e-3 * Vec3(std::cos(theta), std::sin(theta), 0), 0.5e-3, stem::xylem, 0, 1});
  return p;
}

// Pulls sphere 1 straight away from sphere 0 along the bond line until the bond breaks;
// returns the normal stress F/A of the last intact step.
double pull_to_break(sim::Simulation& s) {
  const Vec3 n = (s.state.x[1] - s.state.x[0]).normalized();
  s.state.v[1] = 1e-3 * n;
  const double dt = 1e-7;
  std::vector<sim::BondBreakEvent> ev;
  double last = 0;
  for (long k = 1; k < 10000000; ++k) {
    last = -s.bonds.fn[0] / s.bond_model.area(0);
    for (int i = 0; i < 2; ++i) s.state.x[i] += s.state.v[i] * dt;
    sim::update_bonds(s.bond_model, s.bonds, s.state, dt, k, k * dt, s.model, ev);
    if (!ev.empty()) return last;
  }
  FAIL("the bond never broke");
  return 0;
}
}  // namespace

TEST_CASE("Hankinson: a bond at 0, 30, 60 and 90 degrees breaks at the off-axis strength", "[grain]") {
  const stem::BondSpec b = wood_bond();
  const double sl = b.sigma_max, st = b.sigma_max / 16, n = 1.5;
  // P(theta) = P_L P_T / (P_L sin^n + P_T cos^n), written out here, not through stem::hankinson
  const double s30 = std::pow(0.5, n), c30 = std::pow(std::sqrt(3.0) / 2, n);
  const std::pair<double, double> cases[] = {
      {0, sl}, {30, sl * st / (sl * s30 + st * c30)}, {60, sl * st / (sl * c30 + st * s30)}, {90, st}};
  for (const auto& [deg, expected] : cases) {
    sim::Simulation s;
    stem::build_specimen(s, two_spheres(deg * kDeg), 1e-9, 0, stem::MaterialSpec{}, b);
    REQUIRE(s.bond_model.size() == 1);
    CHECK(s.bond_model.grain_angle[0] == Approx(deg * kDeg).margin(1e-12));
    const double at_break = pull_to_break(s);
    INFO(deg << " degrees: expected " << expected << " Pa");
    CHECK(at_break == Approx(expected).epsilon(0.005));
    // the break event carries the bond's grain angle
  }
  // the stiffness follows its own ratio and exponent (n = 2 here): at 90 degrees k_T = 0.1 k_L
  sim::Simulation s;
  stem::build_specimen(s, two_spheres(90 * kDeg), 1e-9, 0, stem::MaterialSpec{}, b);
  CHECK(s.bond_model.kn[0] == Approx(0.1 * b.kn).epsilon(1e-12));
  CHECK(s.bond_model.ks[0] == Approx(b.ks).epsilon(1e-12));  // ratio 1: isotropic
  CHECK(s.bond_model.tau_max[0] == Approx(0.3 * b.tau_max).epsilon(1e-12));
}

TEST_CASE("Hankinson: an equal L/T pair is the isotropic value exactly, whatever the exponent", "[grain]") {
  for (double deg : {0.0, 17.0, 45.0, 48.3, 90.0})
    for (double n : {1.0, 1.5, 2.0, 2.5}) CHECK(stem::hankinson(1.506e8, 1.506e8, deg * kDeg, n) == 1.506e8);
  CHECK(stem::grain_family(0) == stem::GrainFamily::along);
  CHECK(stem::grain_family(48 * kDeg) == stem::GrainFamily::oblique);
  CHECK(stem::grain_family(90 * kDeg) == stem::GrainFamily::across);
}

TEST_CASE("Grain: the softening ratio takes Hankinson's formula between lambda_L and lambda_T", "[grain][softening]") {
  stem::BondSpec b = wood_bond();
  b.softening = 8;
  b.grain.softening.ratio = 0.25;  // lambda_T = 2
  const double s45 = std::pow(std::sqrt(0.5), 2.0);
  const std::pair<double, double> cases[] = {{0, 8}, {45, 8 * 2 / (8 * s45 + 2 * s45)}, {90, 2}};
  for (const auto& [deg, expected] : cases) {
    sim::Simulation s;
    stem::build_specimen(s, two_spheres(deg * kDeg), 1e-9, 0, stem::MaterialSpec{}, b);
    REQUIRE(s.bond_model.size() == 1);
    INFO(deg << " degrees");
    CHECK(s.bond_model.softening[0] == Approx(expected).epsilon(1e-12));
    CHECK(s.bond_model.softens);
  }
  // left out (ratio 1), every bond has the along-grain value, exactly
  b.grain.softening.ratio = 1;
  sim::Simulation s;
  stem::build_specimen(s, two_spheres(60 * kDeg), 1e-9, 0, stem::MaterialSpec{}, b);
  CHECK(s.bond_model.softening[0] == 8);
  // read from a scenario: [bond.across_grain] softening_ratio is lambda_T itself
  const std::string path = (std::filesystem::temp_directory_path() / "stemcut_test_lambda_T.toml").string();
  {  // the wood set with lambda_L = 8 and lambda_T = 2 added to its tables
    std::ifstream in("scenarios/parameters/wood.toml");
    std::ofstream f(path);
    for (std::string line; std::getline(in, line);) {
      f << line << "\n";
      if (line.rfind("[bond] ", 0) == 0) f << "softening_ratio = 8\n";
      if (line.rfind("[bond.across_grain] ", 0) == 0) f << "softening_ratio = 2\n";
    }
  }
  scenario::ScenarioReader r("scenarios/tests/reduced/compression.toml");
  r.overlay_parameters(path);
  const auto setup = scenario::read_lab_setup(r);
  CHECK(setup.bond.softening == 8);
  CHECK(setup.bond.grain.softening.ratio == 0.25);
  std::filesystem::remove(path);
}

TEST_CASE("Grain: the break event carries the bond's angle to the grain", "[grain]") {
  sim::Simulation s;
  stem::build_specimen(s, two_spheres(60 * kDeg), 1e-9, 0, stem::MaterialSpec{}, wood_bond());
  s.state.v[1] = 1e-3 * (s.state.x[1] - s.state.x[0]).normalized();
  std::vector<sim::BondBreakEvent> ev;
  for (long k = 1; k < 10000000 && ev.empty(); ++k) {
    for (int i = 0; i < 2; ++i) s.state.x[i] += s.state.v[i] * 1e-7;
    sim::update_bonds(s.bond_model, s.bonds, s.state, 1e-7, k, k * 1e-7, s.model, ev);
  }
  REQUIRE(ev.size() == 1);
  CHECK(ev[0].grain_angle == Approx(60 * kDeg).margin(1e-9));
}

TEST_CASE("Weibull scatter: mean 1 and the distribution's coefficient of variation over 1e5 bonds", "[grain][weibull]") {
  // the closed form: CV(m = 5) = sqrt(Gamma(1.4) / Gamma(1.2)^2 - 1) = 0.2291
  CHECK(stem::weibull_cv(5) == Approx(0.2291).epsilon(0.001));
  for (double m : {3.0, 5.0, 12.0}) {
    double sum = 0, sum2 = 0;
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
      const double x = stem::weibull_strength_factor(m, 7, k, k + 17);
      sum += x;
      sum2 += x * x;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    INFO("shape " << m);
    CHECK(mean == Approx(1.0).epsilon(0.02));
    CHECK(sd / mean == Approx(stem::weibull_cv(m)).epsilon(0.02));
  }
  // the same bond (either order of its ends) and seed give the same factor; another seed another
  CHECK(stem::weibull_strength_factor(5, 3, 10, 11) == stem::weibull_strength_factor(5, 3, 11, 10));
  CHECK(stem::weibull_strength_factor(5, 3, 10, 11) != stem::weibull_strength_factor(5, 4, 10, 11));
}

namespace {
stem::MaterialSpec layered() {
  stem::MaterialSpec m;
  stem::TissueSpec ph;
  ph.material = sim::Material{"bark", 900, 1.0e9, 0.35};
  ph.bond = {0.2, 0.3, 0.4, 0.5};
  stem::TissueSpec pi;
  pi.bond = {0.5, 0.5, 0.25, 0.25};
  pi.weibull_shape = 4;
  m.tissues.phloem = ph;
  m.tissues.pith = pi;
  m.tissues.xylem.weibull_shape = 6;
  return m;
}
}  // namespace

TEST_CASE("Tissues: each tissue's material and bond values land on its own spheres and bonds", "[grain][tissue]") {
  stem::CylinderSpec geo;  // 98 layers of 1 pith + 6 xylem + 10 phloem cells
  stem::BondSpec b = wood_bond();
  b.grain = stem::GrainSpec{};  // isotropic, so each bond's value is its tissues' factor x the xylem's
  const stem::MaterialSpec m = layered();
  sim::Simulation s;
  stem::build_cylinder_specimen(s, geo, m, b);
  int by_tag[3] = {0, 0, 0};
  for (int p = 0; p < s.model.size(); ++p) {
    ++by_tag[s.model.tag[p]];
    const std::string& name = s.materials[s.model.material[p]].name;
    CHECK(name == (s.model.tag[p] == stem::phloem ? "cks_phloem" : "cks"));  // the pith has no own material
  }
  CHECK(by_tag[stem::pith] == 98);
  CHECK(by_tag[stem::xylem] == 98 * 6);
  CHECK(by_tag[stem::phloem] == 98 * 10);
  const stem::BondCensus c = stem::bond_census(s);
  // the families of docs/parameters.md: 1,649 axial, 1,164 diagonal, 3,528 in the cross-sections
  CHECK(c.by_family[0] == 1649);
  CHECK(c.by_family[1] == 1164);
  CHECK(c.by_family[2] == 3528);
  // every bond's stiffness is the rule's (series) combination of its two tissues' factors
  int checked = 0;
  for (int k = 0; k < s.bond_model.size(); ++k) {
    const int ta = s.model.tag[s.bond_model.i[k]], tb = s.model.tag[s.bond_model.j[k]];
    auto fkn = [](int t) { return t == stem::phloem ? 0.2 : t == stem::pith ? 0.5 : 1.0; };
    const double expect = ta == tb ? fkn(ta) : 2 * fkn(ta) * fkn(tb) / (fkn(ta) + fkn(tb));
    CHECK(s.bond_model.kn[k] == Approx(expect * b.kn).epsilon(1e-12));
    ++checked;
  }
  CHECK(checked == 6341);
  // phloem-phloem bonds: strength factor 0.4 on the xylem's, with the xylem's Weibull off for them
  // (phloem has no shape of its own here, so they take none)
  for (int k = 0; k < s.bond_model.size(); ++k) {
    const int ta = s.model.tag[s.bond_model.i[k]], tb = s.model.tag[s.bond_model.j[k]];
    if (ta == stem::phloem && tb == stem::phloem) CHECK(s.bond_model.sigma_max[k] == Approx(0.4 * b.sigma_max).epsilon(1e-12));
  }
  // the phloem's own density goes into its spheres (bulk scaling alike for every tissue)
  const int p_ph = 7, p_xy = 1;  // in layer 0: 0 = pith, 1..6 xylem, 7..16 phloem
  CHECK(s.model.tag[p_ph] == stem::phloem);
  CHECK(s.model.mass[p_ph] / s.model.mass[p_xy] == Approx(900.0 / 1014.0).epsilon(1e-12));
}

TEST_CASE("Weibull scatter: the same bonds for the same seed on 1 and 2 threads", "[grain][weibull]") {
  auto strengths = [](int threads, std::uint64_t seed) {
    sim::Simulation s;
    s.settings.threads = threads;
    stem::BondSpec b = wood_bond();
    b.scatter_seed = seed;
    stem::build_cylinder_specimen(s, stem::CylinderSpec{}, layered(), b);
    s.prepare();
    return s.bond_model.sigma_max;
  };
  const auto one = strengths(1, 11), two = strengths(2, 11), other = strengths(1, 12);
  CHECK(one == two);
  CHECK(one != other);
}

TEST_CASE("Grain and tissues: an equal L/T set with one tissue and no scatter is the isotropic lattice, bit for bit", "[grain]") {
  stem::BondSpec iso = wood_bond();
  iso.grain = stem::GrainSpec{};
  stem::BondSpec equal = iso;  // ratios 1, other exponents: still isotropic
  equal.grain.sigma.exponent = 1.5;
  equal.grain.kn.exponent = 2.5;
  sim::Simulation a, b;
  stem::build_cylinder_specimen(a, stem::CylinderSpec{}, stem::MaterialSpec{}, iso);
  stem::build_cylinder_specimen(b, stem::CylinderSpec{}, stem::MaterialSpec{}, equal);
  CHECK(a.bond_model.kn == b.bond_model.kn);
  CHECK(a.bond_model.sigma_max == b.bond_model.sigma_max);
  CHECK(a.bond_model.radius == b.bond_model.radius);
  for (double v : a.bond_model.kn) CHECK(v == iso.kn);
  for (double v : a.bond_model.sigma_max) CHECK(v == iso.sigma_max);
}

TEST_CASE("Materials: a pair that can touch but has no coefficients is one clear error naming both", "[grain][input]") {
  sim::Simulation s;
  s.materials.add({"xylem", 1014, 6.46e9, 0.4});
  s.materials.add({"bark", 900, 1e9, 0.35});
  s.materials.set_pair(0, 0, {0.4, 0.2, 0.1});
  s.materials.set_pair(1, 1, {0.4, 0.2, 0.1});
  testing::add_sphere(s, 0.5e-3, {0, 0, 0});
  const int j = testing::add_sphere(s, 0.5e-3, {2e-3, 0, 0});
  s.model.material[j] = 1;
  CHECK_THROWS_WITH(s.prepare(), Catch::Contains("'xylem' and 'bark'") && Catch::Contains("no contact coefficients"));
}

#include "stem/lattice_moduli.hpp"
#include "stem/virtual_lattice_test.hpp"
#include "stem/wood_derivation.hpp"

TEST_CASE("Lattice moduli: the affine E_L is the older axial estimate, and the isotropic lattice relaxes < 5 % below it",
          "[grain][lattice]") {
  stem::BondSpec iso;  // docs/parameters.md's isotropic derived set
  iso.kn = 9.233e12;
  iso.ks = 3.298e12;
  iso.sigma_max = 1.506e8;
  iso.tau_max = 1.145e8;
  iso.disk = 0.5e-3;
  stem::CylinderSpec geo;
  geo.length = 20 * geo.layer_pitch;
  sim::Simulation s;
  stem::build_cylinder_specimen(s, geo, stem::MaterialSpec{}, iso);
  const double area = sim::kPi * 9e-6, lo = -0.5 * geo.length, hi = 0.5 * geo.length;
  const auto m = stem::affine_moduli(s.bond_model, s.state, lo, hi, area);
  CHECK(m.E_L == Approx(stem::affine_axial_modulus_in(s.bond_model, s.state, lo, hi, area)).epsilon(1e-12));
  const auto v = stem::virtual_lattice_test(geo, stem::MaterialSpec{}, iso);
  CHECK(v.residual_speed < 1e-9);  // at rest
  CHECK(v.relaxed.E_L < v.affine.E_L);  // the affine estimate is an upper bound
  CHECK(v.relaxed.E_L > 0.95 * v.affine.E_L);
  CHECK(v.relaxed.E_T < v.affine.E_T);
  CHECK(v.relaxed.G_LT < v.affine.G_LT);
}

TEST_CASE("Wood derivation: the virtual test of the derived lattice meets E_L and E_T within 5 %", "[grain][lattice]") {
  stem::BondSpec base;
  base.disk = 0.5e-3;
  const stem::WoodTargets t;  // E_L 6.46 GPa, E_T / E_L 0.1
  const auto d = stem::derive_wood(stem::CylinderSpec{}, base, t);
  INFO(d.report());
  CHECK(d.measured.E_L == Approx(d.moduli.E_L).epsilon(0.05));
  CHECK(d.measured.E_T == Approx(d.moduli.E_T).epsilon(0.05));
  CHECK(d.moduli.E_T == Approx(t.stiffness_ratio * d.moduli.E_L).epsilon(0.05));  // the chosen ratio
  CHECK(d.moduli.E_L > t.modulus);  // above the apparent bending modulus, by the shear deflection
  CHECK(d.moduli.E_L < 1.15 * t.modulus);
  // the along values and the ratios are in their physical ranges
  CHECK(d.bond.grain.kn.ratio > 0);
  CHECK(d.bond.grain.kn.ratio <= 1);
  CHECK(d.bond.grain.sigma.ratio <= 1);
  CHECK(d.bond.grain.tau.ratio <= 1);
  // the fibre bond's strength follows the bending formula of docs/parameters.md with the new k_L
  const double J = sim::kPi * std::pow(6e-3, 4) / 64, M = 115.67 * 0.08 / 4;
  CHECK(d.bond.sigma_max == Approx(d.bond.kn * 1.0204e-3 * M * (2.341e-3 + 0.5e-3) / (d.moduli.E_L * J)).epsilon(0.002));
}

#include "studies/calibration_runs.hpp"

TEST_CASE("Calibration factors: the across-grain ratios and the softening ratio are factors a calibration can set", "[grain][input]") {
  for (const char* sym : {"kn_T", "ks_T", "sigma_T", "tau_T", "Rb_T", "lambda", "c_crush"}) CHECK_NOTHROW(studies::check_factor_symbol("t", sym));
  CHECK_THROWS_WITH(studies::check_factor_symbol("factors.csv", "sigma_X"), Catch::Contains("factors.csv: factor 'sigma_X'"));
  // a parameter file made from the wood set with sigma_T set, read back as a scenario overlay
  const std::string out = (std::filesystem::temp_directory_path() / "stemcut_test_sigma_T.toml").string();
  studies::write_parameter_file(out, "scenarios/parameters/wood.toml", {{"sigma_T", 0.03}, {"lambda", 2.5}, {"c_crush", 1.5}}, "# test\n");
  scenario::ScenarioReader r("scenarios/tests/reduced/compression.toml");
  r.overlay_parameters(out);
  const auto setup = scenario::read_lab_setup(r);
  CHECK(setup.bond.grain.sigma.ratio == 0.03);
  CHECK(setup.bond.softening == 2.5);  // the softening ratio as a factor
  CHECK(setup.bond.compressive_strength_ratio == 1.5);  // and the crushing ratio
  CHECK(setup.bond.grain.kn.ratio == Approx(0.04618));  // the rest from the wood set
  std::filesystem::remove(out);
}

TEST_CASE("Calibration factors: the tied k_L and k_T set their followers by the wood set's rules", "[grain][input]") {
  const std::string out = (std::filesystem::temp_directory_path() / "stemcut_test_k_tied.toml").string();
  studies::write_parameter_file(out, "scenarios/parameters/wood.toml", {{"k_L", 2.0e13}, {"k_T", 0.08}}, "# test\n");
  scenario::ScenarioReader r("scenarios/tests/reduced/compression.toml");
  r.overlay_parameters(out);
  const auto setup = scenario::read_lab_setup(r);
  CHECK(setup.bond.kn == 2.0e13);
  CHECK(setup.bond.ks == Approx(2.0e13 / (2 * (1 + 0.4))).epsilon(1e-12));  // nu = 0.4, the stem's
  CHECK(setup.bond.grain.kn.ratio == 0.08);
  CHECK(setup.bond.grain.ks.ratio == 0.08);
  CHECK(setup.bond.grain.sigma.ratio == Approx(0.05898));  // untouched: the wood set's
  std::filesystem::remove(out);
}
