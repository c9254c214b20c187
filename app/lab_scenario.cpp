#include "app/lab_scenario.hpp"

#include <filesystem>

#include "sim/mesh_io.hpp"
#include "stem/cks.hpp"

namespace app {

using sim::Dim;

static void read_solver(ScenarioReader& r, sim::SolverSettings& s) {
  if (r.has("solver.time_step")) {
    // "auto" or a quantity
    bool is_auto = false;
    try {
      is_auto = r.string("solver.time_step", std::nullopt) == "auto";
    } catch (const sim::UserError&) {
    }
    s.dt = is_auto ? 0.0 : r.quantity("solver.time_step", Dim::time, 0.0, Range::positive());
  }
  s.rayleigh_fraction = r.number("solver.rayleigh_fraction", s.rayleigh_fraction, {0, 1, true, false});
  s.bond_fraction = r.number("solver.bond_fraction", s.bond_fraction, {0, 1.4, true, false});
  s.local_damping = r.number("solver.local_damping", s.local_damping, {0, 1, false, true});
  s.gravity = r.vector3("solver.gravity", Dim::acceleration, s.gravity);
  s.skin = r.quantity("solver.skin", Dim::length, 0.0, Range::non_negative());
  s.threads = r.integer("solver.threads", 0, 0, 1024);
  s.max_speed = r.quantity("solver.max_speed", Dim::velocity, s.max_speed, Range::positive());
}

static void read_materials(ScenarioReader& r, stem::MaterialSpec& m) {
  m.stem.density = r.quantity("material.stem.density", Dim::density, stem::cks::density, Range::positive());
  m.stem.youngs = r.quantity("material.stem.youngs_modulus", Dim::pressure, stem::cks::youngs, Range::positive());
  m.stem.poisson = r.number("material.stem.poisson", stem::cks::poisson, {-1, 0.5, true, true});
  m.steel.density = r.quantity("material.steel.density", Dim::density, stem::cks::steel_density, Range::positive());
  m.steel.youngs = r.quantity("material.steel.youngs_modulus", Dim::pressure, stem::cks::steel_youngs, Range::positive());
  m.steel.poisson = r.number("material.steel.poisson", stem::cks::steel_poisson, {-1, 0.5, true, true});
  auto pair = [&](const std::string& t, sim::PairCoefficients& c, double e, double mu, double mur) {
    c.restitution = r.number(t + ".restitution", e, {0, 1, true, false});
    c.static_friction = r.number(t + ".static_friction", mu, Range::non_negative());
    c.rolling_friction = r.number(t + ".rolling_friction", mur, Range::non_negative());
  };
  pair("contact.stem_stem", m.stem_stem, stem::cks::e_cks_cks, stem::cks::mu_cks_cks, stem::cks::mur_cks_cks);
  pair("contact.stem_steel", m.stem_steel, stem::cks::e_cks_steel, stem::cks::mu_cks_steel, stem::cks::mur_cks_steel);
  m.mass_from_bulk = r.choice("stem.mass", std::string("bulk"), {"bulk", "particle"}) == "bulk";
}

static void read_bond(ScenarioReader& r, stem::BondSpec& b) {
  b.kn = r.quantity("bond.normal_stiffness", Dim::stiffness_per_area, std::nullopt, Range::positive());
  b.ks = r.quantity("bond.shear_stiffness", Dim::stiffness_per_area, std::nullopt, Range::positive());
  b.sigma_max = r.quantity("bond.normal_strength", Dim::pressure, std::nullopt, Range::positive());
  b.tau_max = r.quantity("bond.shear_strength", Dim::pressure, std::nullopt, Range::positive());
  const bool abs = r.has("bond.disk_radius"), scale = r.has("bond.disk_scale");
  if (abs == scale)
    r.fail("bond.disk_radius", "", "give exactly one of bond.disk_radius (an absolute radius, e.g. \"0.93 mm\") "
                                   "or bond.disk_scale (a multiple of the smaller particle radius)");
  if (abs) {
    b.reading = stem::DiskReading::absolute_radius;
    b.disk = r.quantity("bond.disk_radius", Dim::length, std::nullopt, Range::positive());
  } else {
    b.reading = stem::DiskReading::scale_of_smaller_radius;
    b.disk = r.number("bond.disk_scale", std::nullopt, Range::positive());
  }
  b.contact_radius_factor = r.number("bond.contact_radius_factor", 1.6, {1, 3, false, false});
  b.damping_ratio = r.number("bond.damping_ratio", 0.0, {0, 1, false, false});
}

stem::BendingSetup read_bending_setup(ScenarioReader& r) {
  stem::BendingSetup s;
  r.choice("run.test", std::nullopt, {"three_point_bending"});
  r.string("run.name", std::string("run"));
  auto& g = s.geometry;
  g.diameter = r.quantity("stem.diameter", Dim::length, g.diameter, Range::positive());
  g.length = r.quantity("stem.length", Dim::length, g.length, Range::positive());
  g.layer_pitch = r.quantity("stem.layer_pitch", Dim::length, g.layer_pitch, Range::positive());
  g.rings = r.int_list("stem.rings", g.rings, 3, 1000);
  g.particle_radius = r.quantity("stem.particle_radius", Dim::length, g.particle_radius, Range::positive());
  read_materials(r, s.materials);
  read_bond(r, s.bond);
  read_solver(r, s.solver);
  auto& t = s.test;
  t.span = r.quantity("test.span", Dim::length, t.span, Range::positive());
  t.indenter_diameter = r.quantity("test.indenter_diameter", Dim::length, t.indenter_diameter, Range::positive());
  t.support_diameter = r.quantity("test.support_diameter", Dim::length, t.support_diameter, Range::positive());
  t.speed = r.quantity("test.speed", Dim::velocity, t.speed, Range::positive());
  t.ramp_time = r.quantity("test.ramp_time", Dim::time, t.ramp_time, Range::non_negative());
  t.gap = r.quantity("test.gap", Dim::length, t.gap, Range::non_negative());
  t.max_displacement = r.quantity("test.max_displacement", Dim::length, t.max_displacement, Range::positive());
  t.stop_drop_fraction = r.number("test.stop_drop_fraction", t.stop_drop_fraction, {0, 1, true, true});
  t.record_interval = r.quantity("test.record_interval", Dim::time, 0.0, Range::non_negative());
  t.snapshots = r.integer("test.snapshots", t.snapshots, 0, 10000);
  if (r.has("test.indenter_mesh")) {
    // a path relative to the scenario file's folder
    const std::string rel = r.string("test.indenter_mesh", std::nullopt);
    // the length unit of the file's coordinates: a unit name ("mm") or a length ("0.001 m")
    const std::string u = r.string("test.mesh_unit", std::nullopt);
    double unit = 0;
    try {
      unit = sim::unit_factor(u, Dim::length);
    } catch (const std::invalid_argument&) {
      try {
        unit = sim::parse_quantity(u, Dim::length);
      } catch (const std::invalid_argument& e) {
        r.fail("test.mesh_unit", "\"" + u + "\"", std::string("a length unit (m, cm, mm, um) or a length: ") + e.what());
      }
    }
    if (!(unit > 0)) r.fail("test.mesh_unit", "\"" + u + "\"", "must be a positive length");
    const auto path = (std::filesystem::path(r.path()).parent_path() / rel).lexically_normal().string();
    try {
      t.indenter_mesh = sim::load_mesh(path, unit);
    } catch (const sim::UserError& e) {
      r.fail("test.indenter_mesh", "\"" + rel + "\"", e.what());
    }
  } else if (r.has("test.mesh_unit")) {
    r.fail("test.mesh_unit", "", "only meaningful with test.indenter_mesh");
  }
  s.reference_peak = r.quantity("reference.peak_force", Dim::force, s.reference_peak, Range::positive());
  s.reference_modulus = r.quantity("reference.elastic_modulus", Dim::pressure, s.reference_modulus, Range::positive());
  if (t.span >= g.length) r.fail("test.span", "", "the span must be shorter than stem.length");
  return s;
}

}  // namespace app
