// The refined band across a stem (stem/packing.hpp BandSpec, stem/lattice_transfer.hpp): it
// replaces whole coarse layers without gaps or overlaps, every sphere is bonded, its bonds are
// the pairs a brute-force search finds, its lattice has the stem lattice's moduli, and the
// joined stem keeps the uniform stem's affine axial stiffness, and the band's own bonds soften by
// the crack band rule. (A bending run through the band
// is a scenario run, docs/stem.md "The refined band": the full bending test, 2 min with a band.)
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "scenario/lab_scenario.hpp"
#include "stem/lattice_moduli.hpp"
#include "stem/lab_test.hpp"
#include "stem/lattice_transfer.hpp"

namespace {

stem::CylinderSpec banded_stem() {
  stem::CylinderSpec g;
  g.length = 12e-3;
  g.band.width = 3e-3;
  g.band.centre = 0.4e-3;
  g.band.rings = 5;
  return g;
}

stem::LabSetup reduced_bending() {
  scenario::ScenarioReader r("scenarios/tests/reduced/bending.toml");
  auto s = scenario::read_lab_setup(r);
  r.check_all_used();
  s.solver.threads = 1;
  return s;
}

}  // namespace

TEST_CASE("A refined band replaces whole coarse layers, with no sphere overlapping another", "[band]") {
  const stem::CylinderSpec g = banded_stem();
  const stem::Packing p = stem::pack_cylinder(g);
  const stem::Packing coarse = stem::pack_cylinder([&] { stem::CylinderSpec c = g; c.band = stem::BandSpec{}; return c; }());
  REQUIRE(p.has_band());
  const double t = coarse.layer_thickness;
  // the band spans whole coarse layers and holds the asked-for width
  CHECK(p.band_lo <= g.band.centre - 0.5 * g.band.width);
  CHECK(p.band_hi >= g.band.centre + 0.5 * g.band.width);
  CHECK(std::remainder(p.band_lo + 0.5 * g.length, t) == Approx(0).margin(1e-12));
  CHECK(p.band_hi - p.band_lo < g.band.width + 2 * t);
  const int replaced = static_cast<int>(std::lround((p.band_hi - p.band_lo) / t));
  CHECK(p.layers == coarse.layers - replaced);
  CHECK(p.band_per_layer == 1 + 3 * 5 * 6);
  CHECK(static_cast<int>(p.sites.size()) == p.layers * p.per_layer + p.band_layers * p.band_per_layer);
  // every band site inside the band, every coarse one outside it
  for (const auto& s : p.sites) {
    if (s.band) CHECK((s.x.x() > p.band_lo && s.x.x() < p.band_hi));
    else CHECK((s.x.x() < p.band_lo || s.x.x() > p.band_hi));
  }
  // brute force: no two spheres overlap
  double worst = 1e300;
  for (size_t a = 0; a < p.sites.size(); ++a)
    for (size_t b = a + 1; b < p.sites.size(); ++b)
      worst = std::min(worst, (p.sites[a].x - p.sites[b].x).norm() / (p.sites[a].radius + p.sites[b].radius));
  CHECK(worst >= 1 - 1e-12);
}

TEST_CASE("Every sphere of a banded stem is bonded, and its bonds are the pairs a brute-force search finds",
          "[band]") {
  const stem::CylinderSpec g = banded_stem();
  const stem::Packing p = stem::pack_cylinder(g);
  const auto setup = reduced_bending();
  sim::Simulation s;
  const stem::SpecimenInfo info = stem::build_cylinder_specimen(s, g, setup.materials, setup.bond);
  INFO(info.band);
  REQUIRE(s.model.size() == static_cast<int>(p.sites.size()));
  const auto& bm = s.bond_model;
  std::vector<int> degree(s.model.size(), 0);
  int band_bonds = 0, interface_bonds = 0;
  for (int k = 0; k < bm.size(); ++k) {
    ++degree[bm.i[k]];
    ++degree[bm.j[k]];
    const bool bi = p.sites[bm.i[k]].band, bj = p.sites[bm.j[k]].band;
    if (bi || bj) ++band_bonds;
    if (bi != bj) ++interface_bonds;
  }
  for (int d : degree) REQUIRE(d > 0);
  // brute force over every pair with a band sphere
  const double f = setup.bond.contact_radius_factor;
  int expected = 0, expected_interface = 0;
  for (size_t a = 0; a < p.sites.size(); ++a)
    for (size_t b = a + 1; b < p.sites.size(); ++b) {
      if (!p.sites[a].band && !p.sites[b].band) continue;
      if ((p.sites[a].x - p.sites[b].x).norm() < f * (p.sites[a].radius + p.sites[b].radius)) {
        ++expected;
        if (p.sites[a].band != p.sites[b].band) ++expected_interface;
      }
    }
  CHECK(band_bonds == expected);
  CHECK(interface_bonds == expected_interface);
  CHECK(interface_bonds > 0);
  // every coarse sphere next to the band is bonded into it (no gap at the joins)
  const double t = p.layer_thickness;
  for (int i = 0; i < s.model.size(); ++i) {
    if (p.sites[i].band) continue;
    const double x = p.sites[i].x.x();
    if (std::abs(x - p.band_lo) > t && std::abs(x - p.band_hi) > t) continue;
    bool joined = false;
    for (int k = 0; k < bm.size(); ++k)
      if ((bm.i[k] == i && p.sites[bm.j[k]].band) || (bm.j[k] == i && p.sites[bm.i[k]].band)) joined = true;
    CHECK(joined);
  }
}

TEST_CASE("The joined stem keeps the affine energy of the uniform one in axial strain, and within 20 percent in shear and across", "[band]") {
  const stem::CylinderSpec g = banded_stem();
  const auto setup = reduced_bending();
  stem::CylinderSpec u = g;
  u.band = stem::BandSpec{};
  sim::Simulation sj, su;
  const auto info = stem::build_cylinder_specimen(sj, g, setup.materials, setup.bond);
  stem::build_cylinder_specimen(su, u, setup.materials, setup.bond);
  INFO(info.band);
  Eigen::Matrix3d axial = Eigen::Matrix3d::Zero(), shear = Eigen::Matrix3d::Zero(), across = Eigen::Matrix3d::Zero();
  axial(0, 0) = 1;
  shear(0, 1) = shear(1, 0) = 0.5;
  across(1, 1) = 1;
  auto energy = [](const sim::Simulation& s, const Eigen::Matrix3d& e) {
    return stem::affine_energy_density(s.bond_model, s.state, e, -1, 1, 1);  // every bond, the same volume
  };
  CHECK(energy(sj, axial) == Approx(energy(su, axial)).epsilon(1e-9));
  // in LT shear and across the grain the band is matched in its own lattice (G_LT, E_T), not in
  // the joins, whose oblique bonds carry shear through k_n: within 20 % on this 12 mm stem
  const stem::BandBonds bb = stem::band_bonds(g, setup.materials, setup.bond);
  CHECK(energy(sj, shear) / energy(su, shear) == Approx(bb.shear_energy_ratio).epsilon(1e-9));
  CHECK(energy(sj, shear) == Approx(energy(su, shear)).epsilon(0.20));
  CHECK(energy(sj, across) == Approx(energy(su, across)).epsilon(0.20));
  // the band's own lattice, built here with the band's values, has the O-grid's three affine
  // moduli (both lattices of the xylem alone, as the transfer takes them)
  const stem::BandBonds b = stem::band_bonds(g, setup.materials, setup.bond);
  const stem::MaterialSpec xylem = stem::xylem_only(setup.materials);
  const stem::Packing p = stem::pack_cylinder(g);
  stem::Packing lattice;
  const int layers = 10;
  const double h = p.band_layer_pitch, area = sim::kPi * 9e-6;
  stem::add_polar_layers(lattice, 0, layers, h, p.band_pitch, g.band.rings, p.band_radius, -1, 1e300, false);
  sim::Simulation sb, so;
  stem::build_specimen(sb, lattice, 1.0, 0.0, xylem, b.band.bond);
  const auto band = stem::affine_moduli(sb.bond_model, sb.state, 0.5 * h - 1e-12, (layers - 0.5) * h + 1e-12, area);
  stem::CylinderSpec o;
  o.length = 20 * o.layer_pitch;
  stem::build_cylinder_specimen(so, o, xylem, setup.bond);
  const double half = 0.5 * (o.length - o.length / 20);  // the end layers' centres
  const auto grid = stem::affine_moduli(so.bond_model, so.state, -half - 1e-12, half + 1e-12, area);
  // E_L to round-off; E_T and G_LT within 2 %: the affine slab counts its end layers' in-layer
  // bonds over (layers - 1) gaps, so a 10-layer piece reads E_T 0.9 % above the 12-layer piece
  // the transfer matched on (a per-layer difference of two slabs would remove the bias)
  CHECK(band.E_L == Approx(grid.E_L).epsilon(1e-6));
  CHECK(band.E_T == Approx(grid.E_T).epsilon(0.02));
  CHECK(band.G_LT == Approx(grid.G_LT).epsilon(0.02));
  CHECK(b.interface_factor > 0);
}

TEST_CASE("A bark far softer than the wood joins the band as the wood does: the same join factor, every bond built", "[band]") {
  // Balanced on the tissues, a phloem at 0.05 x the xylem's stiffness gave a negative join factor
  // ("widen the band") and no cut of such a stem could start (the gap diagnosis's phloem level).
  const stem::CylinderSpec g = banded_stem();
  const auto setup = reduced_bending();
  stem::MaterialSpec soft = setup.materials;
  soft.tissues.phloem.bond.kn = soft.tissues.phloem.bond.ks = 0.05;
  const stem::BandBonds wood = stem::band_bonds(g, setup.materials, setup.bond);
  const stem::BandBonds bark = stem::band_bonds(g, soft, setup.bond);
  CHECK(bark.interface_factor > 0);
  CHECK(bark.interface_factor == wood.interface_factor);
  sim::Simulation s;
  const auto info = stem::build_cylinder_specimen(s, g, soft, setup.bond);
  INFO(info.band);
  // the bonds inside the bark, the joins' among them, take its factor: the stiffest of them is
  // under a tenth of the stiffest other bond
  double kn_wood = 0, kn_bark = 0;
  const auto& bm = s.bond_model;
  for (int k = 0; k < bm.size(); ++k) {
    const bool bark_ends = s.model.tag[bm.i[k]] == stem::phloem && s.model.tag[bm.j[k]] == stem::phloem;
    double& top = bark_ends ? kn_bark : kn_wood;
    top = std::max(top, bm.kn[k]);
  }
  CHECK(kn_bark > 0);
  CHECK(kn_bark < 0.1 * kn_wood);
}

TEST_CASE("A bending run through a refined band between support and indenter has the uniform stem's slope within 3 %",
          "[.][band][slow]") {
  // the study's bending test (80 mm span, quasi-static), the band at a quarter of the span where
  // the beam carries both moment and shear, clear of the indenter and the supports. About 4
  // minutes on one core: a ctest of the `slow` label. The reduced 32 mm beam is too fast to be
  // quasi-static for a 3 % comparison (its slopes' R^2 0.95).
  scenario::ScenarioReader r("scenarios/bending.toml");
  stem::LabSetup uniform = scenario::read_lab_setup(r);
  r.check_all_used();
  stem::LabSetup banded = uniform;
  banded.geometry.band.width = 3e-3;
  banded.geometry.band.centre = 20e-3;
  banded.geometry.band.rings = 6;
  stem::RunOptions opt;
  const auto ru = stem::run_lab(uniform, opt);
  const auto rb = stem::run_lab(banded, opt);
  INFO("uniform slope " << ru.curve.slope << " N/m (R^2 " << ru.curve.slope_r2 << "), peak " << ru.curve.peak_force
                        << " N; banded " << rb.curve.slope << " N/m (R^2 " << rb.curve.slope_r2 << "), peak "
                        << rb.curve.peak_force << " N; " << rb.specimen.band);
  REQUIRE(ru.curve.slope > 0);
  CHECK(rb.curve.slope == Approx(ru.curve.slope).epsilon(0.03));
  CHECK(rb.curve.peak_force == Approx(ru.curve.peak_force).epsilon(0.03));
  // a band that broke first would end the test early (docs/stem.md: before the join zone, it did)
  CHECK(rb.curve.disp_at_peak == Approx(ru.curve.disp_at_peak).epsilon(0.03));
}

TEST_CASE("The band's own bonds soften by the crack band rule, the coarse stem's and the joins' do not", "[band]") {
  const stem::CylinderSpec g = banded_stem();
  const stem::Packing p = stem::pack_cylinder(g);
  const auto setup = reduced_bending();
  const double coarse_radius = g.particle_radius, band_radius = p.band_radius;
  for (const bool matched : {true, false}) {
    stem::CylinderSpec gm = g;
    gm.band.match_fracture_energy = matched;
    sim::Simulation s;
    stem::build_cylinder_specimen(s, gm, setup.materials, setup.bond);
    const auto& bm = s.bond_model;
    int softened = 0, band_inner = 0;
    for (int k = 0; k < bm.size(); ++k) {
      const auto &a = p.sites[bm.i[k]], &b = p.sites[bm.j[k]];
      const bool inner = a.band && b.band;
      band_inner += inner;
      // lambda x R / r on the band's own bonds (the given lambda is 1: brittle)
      const double expect = inner && matched ? coarse_radius / band_radius : 1.0;
      if (bm.softening[k] == Approx(expect).epsilon(1e-12)) ++softened;
      else FAIL_CHECK("bond " << k << " (band " << a.band << b.band << "): lambda " << bm.softening[k] << ", expected " << expect);
    }
    CHECK(softened == bm.size());
    CHECK(band_inner > 0);
    CHECK(bm.softens == matched);  // the softening path runs only where some bond softens
  }
  CHECK(coarse_radius / band_radius > 1.5);  // the rule has something to do on this band
}

TEST_CASE("The bond census leaves the join zone's unbreakable bonds out of the strengths' means", "[band]") {
  const stem::CylinderSpec g = banded_stem();
  const auto setup = reduced_bending();
  const stem::Packing p = stem::pack_cylinder(g);
  sim::Simulation s;
  stem::build_cylinder_specimen(s, g, setup.materials, setup.bond);
  // the join zone from the packing (docs/parameters.md): the joins, and every bond touching the
  // band's first or last layer
  auto edge_layer = [&](int a) { return p.sites[a].band && (p.sites[a].layer == 0 || p.sites[a].layer == p.band_layers - 1); };
  int join_zone = 0;
  for (int k = 0; k < s.bond_model.size(); ++k) {
    const auto &a = p.sites[s.bond_model.i[k]], &b = p.sites[s.bond_model.j[k]];
    join_zone += a.band != b.band || (a.band && b.band && (edge_layer(s.bond_model.i[k]) || edge_layer(s.bond_model.j[k])));
  }
  const stem::BondCensus c = stem::bond_census(s);
  INFO(stem::describe_census(c));
  CHECK(join_zone > 0);
  CHECK(c.never_break == join_zone);
  CHECK(c.by_family[0] + c.by_family[1] + c.by_family[2] == s.bond_model.size());  // still counted
  for (int f = 0; f < 3; ++f) {
    if (!c.by_family[f]) continue;
    CHECK(c.mean_sigma[f] > 0);
    CHECK(c.mean_sigma[f] < 1e10);  // a wood's strength, not the join zone's 1e12 x
    CHECK(c.mean_tau[f] < 1e10);
  }
}

TEST_CASE("The band's join spheres carry the mass that keeps the band's own step, under 1 % of the stem's",
          "[band][mass_scaling]") {
  const stem::CylinderSpec g = banded_stem();
  const stem::Packing p = stem::pack_cylinder(g);
  const auto setup = reduced_bending();
  sim::Simulation scaled, plain;
  stem::CylinderSpec g_true = g;
  g_true.band.join_mass_scaled = false;
  stem::build_cylinder_specimen(scaled, g, setup.materials, setup.bond);
  stem::build_cylinder_specimen(plain, g_true, setup.materials, setup.bond);
  CHECK(plain.selective_mass_scaling.empty());
  // the listed spheres are those of the joins, on both sides, and only those: told here by the
  // spheres' radii (a join bonds a band sphere to a coarse one), not by the packing's band flag
  // that join_spheres reads
  REQUIRE(p.band_radius < 0.9 * g.particle_radius);
  std::vector<char> on_join(p.sites.size(), 0);
  for (int k = 0; k < scaled.bond_model.size(); ++k) {
    const int i = scaled.bond_model.i[k], j = scaled.bond_model.j[k];
    if (std::abs(scaled.model.radius[i] - scaled.model.radius[j]) > 0.1 * g.particle_radius) on_join[i] = on_join[j] = 1;
  }
  REQUIRE(!scaled.selective_mass_scaling.empty());
  for (int q : scaled.selective_mass_scaling) CHECK(on_join[q]);
  CHECK(static_cast<long>(scaled.selective_mass_scaling.size()) == std::count(on_join.begin(), on_join.end(), 1));
  const auto r_plain = plain.prepare();
  const auto r_scaled = scaled.prepare();
  const sim::SelectiveScalingReport& rep = scaled.selective_scaling_report();
  INFO(rep.describe() << "; steps " << r_plain.chosen << " and " << r_scaled.chosen << " s");
  // the joins did set the step, and now the band's own bonds do
  CHECK(rep.listed_limit < 0.8 * rep.target);
  CHECK(r_scaled.chosen / r_plain.chosen == Approx(rep.target / rep.listed_limit).epsilon(1e-9));
  // the mass added: two layers' worth of join spheres at most, under 1 % of this 12 mm stem (0.61 %;
  // the cutting stem of 100 mm with its 6-ring band: 0.135 %, docs/stem.md)
  CHECK(rep.added_mass / rep.total_mass < 1e-2);
}

TEST_CASE("A band that follows the crack band rule on a stem whose splits soften is warned of", "[band]") {
  stem::BondSpec ductile;
  ductile.softening = 8;  // lambda_L
  ductile.grain.softening.ratio = 1;  // lambda_T 8: the crushing stem's
  stem::BondSpec tough = ductile;
  tough.grain.softening.ratio = 1.0 / 8;  // lambda_T 1: the tough-fibre stem's splits snap
  const double crack_band = 2.21;  // R / r of a 6-ring band
  const std::string w = stem::band_toughness_warning(ductile, crack_band);
  INFO(w);
  CHECK(w.find("17.7") != std::string::npos);  // 8 x 2.21, the band's own lambda_T
  CHECK(w.find("\"brittle\"") != std::string::npos);
  CHECK(stem::band_toughness_warning(ductile, 1.0).empty());  // band_fracture_energy = "brittle"
  CHECK(stem::band_toughness_warning(tough, crack_band).empty());
}
