#include "scenario/lab_scenario.hpp"

#include "sim/format.hpp"

#include <filesystem>

#include "sim/mesh_io.hpp"
#include "stem/cks.hpp"
#include "stem/lab_registry.hpp"

namespace scenario {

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
  // >= 1; 1000 is far beyond any quasi-static use (the step grows by its square root)
  s.mass_scaling = r.number("solver.mass_scaling", s.mass_scaling, {1, 1000, false, false});
  s.coast = r.boolean("solver.coast", s.coast);
}

// [tissue.xylem], [tissue.phloem], [tissue.pith] (docs/scenario.md, "[tissue.xylem], ..."). The xylem is
// [material.stem] with the [bond] values; the others may have their own material and factors on
// the xylem's bond values. Every table and key is optional: left out, a tissue is the xylem.
static void read_tissues(ScenarioReader& r, stem::MaterialSpec& m) {
  const Range weibull{0, 1000, true, false};  // m > 0 (m -> infinity: no scatter)
  if (r.has("tissue.xylem.weibull_shape")) m.tissues.xylem.weibull_shape = r.number("tissue.xylem.weibull_shape", std::nullopt, weibull);
  for (const char* name : {"phloem", "pith"}) {
    const std::string t = std::string("tissue.") + name;
    stem::TissueSpec& ts = std::string(name) == "phloem" ? m.tissues.phloem : m.tissues.pith;
    if (r.has(t + ".density") || r.has(t + ".youngs_modulus") || r.has(t + ".poisson")) {
      sim::Material own = m.stem;
      own.density = r.quantity(t + ".density", Dim::density, m.stem.density, Range::positive());
      own.youngs = r.quantity(t + ".youngs_modulus", Dim::pressure, m.stem.youngs, Range::positive());
      own.poisson = r.number(t + ".poisson", m.stem.poisson, {-1, 0.5, true, true});
      ts.material = own;
    }
    // factors on the xylem's values, in (0, 1]: bark and pith are no stiffer or stronger than wood
    const Range factor{0, 1, true, false};
    ts.bond.kn = r.number(t + ".normal_stiffness_factor", 1.0, factor);
    ts.bond.ks = r.number(t + ".shear_stiffness_factor", 1.0, factor);
    ts.bond.sigma = r.number(t + ".normal_strength_factor", 1.0, factor);
    ts.bond.tau = r.number(t + ".shear_strength_factor", 1.0, factor);
    if (r.has(t + ".weibull_shape")) ts.weibull_shape = r.number(t + ".weibull_shape", std::nullopt, weibull);
  }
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
  // The rolling resistance's law for both pairs (sim/rolling_resistance.hpp, docs/physics.md).
  const auto rolling = r.choice("contact.rolling_model", std::string("constant_torque"), {"constant_torque", "elastic_plastic"});
  m.stem_stem.rolling_model = m.stem_steel.rolling_model =
      rolling == "elastic_plastic" ? sim::RollingModel::elastic_plastic : sim::RollingModel::constant_torque;
  m.mass_from_bulk = r.choice("stem.mass", std::string("bulk"), {"bulk", "particle"}) == "bulk";
  read_tissues(r, m);
}

// [bond.across_grain] ratios T/L and [bond.hankinson_exponent] (docs/scenario.md, "[bond.across_grain] ...").
// The ratios are in (0, 1]: across the grain wood is neither stiffer nor stronger than along it
// (USDA Wood Handbook FPL-GTR-190, tables 5-1 and 5-3). Left out: 1, the isotropic lattice.
static void read_grain(ScenarioReader& r, stem::GrainSpec& g) {
  const std::pair<const char*, stem::GrainProperty*> props[] = {
      {"normal_stiffness", &g.kn}, {"shear_stiffness", &g.ks}, {"normal_strength", &g.sigma},
      {"shear_strength", &g.tau}, {"disk_radius", &g.disk}};
  for (const auto& [name, prop] : props) {
    prop->ratio = r.number(std::string("bond.across_grain.") + name + "_ratio", 1.0, {0, 1, true, false});
    prop->exponent = r.number(std::string("bond.hankinson_exponent.") + name, 2.0, {0, 10, true, false});
  }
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
  b.softening = r.number("bond.softening_ratio", 1.0, {1, 20, false, false});
  // lambda_T, the across-grain bonds' own (docs/scenario.md): at most lambda_L, as a crack along
  // the grain (a split) costs wood far less than one across its fibres (of the order of 1 against
  // 10 kJ/m^2: Ashby & Jones, Engineering Materials 1, the table of fracture toughness)
  const double across = r.number("bond.across_grain.softening_ratio", b.softening, {1, b.softening, false, false});
  b.grain.softening.ratio = across / b.softening;
  b.grain.softening.exponent = r.number("bond.hankinson_exponent.softening", 2.0, {0, 10, true, false});
  b.compressive_strength_ratio = r.number("bond.compressive_strength_ratio", 0.0, {0, 20, false, false});
  // brittle: the bond breaks at its compressive strength; plateau: it crushes there and stays bonded
  b.crush_plateau = r.choice("bond.crushing", "brittle", {"brittle", "plateau"}) == "plateau";
  if (b.crush_plateau && !(b.compressive_strength_ratio > 0))
    r.fail("bond.crushing", "plateau", "a crushing plateau needs its stress: set bond.compressive_strength_ratio > 0");
  // phi_b: Mohr-Coulomb in the bond's shear strength (docs/physics.md, "Bond friction"); below 60
  // degrees (tan 60 = 1.73, beyond any wood or rock bond's reported friction)
  b.friction_angle = r.quantity("bond.friction_angle", Dim::angle, 0.0, {0, 60 * sim::kPi / 180, false, true});
  read_grain(r, b.grain);
  b.scatter_seed = static_cast<std::uint64_t>(r.integer("bond.scatter_seed", 1, 0, 2147483647));
  // The bond values belong to the stem packing's sphere size unless the file says otherwise; a
  // packing of other spheres (the dog-bone's neck, a finer cutting stem) gets them carried over
  // by BondSpec::scaled_to. In read_bond, so that lab and cutting scenarios take the same
  // parameter files.
  b.reference_radius = r.quantity("bond.reference_particle_radius", Dim::length, stem::CylinderSpec{}.particle_radius,
                                  Range::positive());
}

static void read_loading(ScenarioReader& r, stem::LoadingSpec& t) {
  t.speed = r.quantity("test.speed", Dim::velocity, std::nullopt, Range::positive());
  t.ramp_time = r.quantity("test.ramp_time", Dim::time, t.ramp_time, Range::non_negative());
  t.gap = r.quantity("test.gap", Dim::length, t.gap, Range::non_negative());
  t.max_displacement = r.quantity("test.max_displacement", Dim::length, std::nullopt, Range::positive());
  t.stop_drop_fraction = r.number("test.stop_drop_fraction", t.stop_drop_fraction, {0, 1, true, true});
  t.record_interval = r.quantity("test.record_interval", Dim::time, 0.0, Range::non_negative());
  t.snapshots = r.integer("test.snapshots", t.snapshots, 0, 10000);
}

static void read_stem_geometry(ScenarioReader& r, stem::CylinderSpec& g) {
  g.diameter = r.quantity("stem.diameter", Dim::length, g.diameter, Range::positive());
  g.length = r.quantity("stem.length", Dim::length, g.length, Range::positive());
  g.layer_pitch = r.quantity("stem.layer_pitch", Dim::length, g.layer_pitch, Range::positive());
  g.rings = r.int_list("stem.rings", g.rings, 3, 1000);
  g.particle_radius = r.quantity("stem.particle_radius", Dim::length, g.particle_radius, Range::positive());
  // the refined band (stem/packing.hpp, BandSpec); its centre defaults to the middle of the stem,
  // in a cutting run to the cut plane (read_cutting_setup)
  g.band.width = r.quantity("stem.band_width", Dim::length, 0.0, Range::non_negative());
  g.band.rings = r.integer("stem.band_rings", g.band.rings, 2, 60);
  g.band.centre = r.quantity("stem.band_centre", Dim::length, 0.0);
  g.band.match_fracture_energy = r.choice("stem.band_fracture_energy", "matched", {"matched", "brittle"}) == "matched";
  g.band.join_mass_scaled = r.choice("stem.band_join_mass", "scaled", {"scaled", "true"}) == "scaled";
  if (g.band.present() && !(std::abs(g.band.centre) + 0.5 * g.band.width < 0.5 * g.length))
    r.fail("stem.band_width", "", "the refined band must lie inside the stem (x -+" +
                                      sim::fmt("%.4g mm", 0.5 * g.length * 1e3) + ")");
}

static void read_dogbone(ScenarioReader& r, stem::DogboneSpec& d) {
  d.neck_diameter = r.quantity("dogbone.neck_diameter", Dim::length, d.neck_diameter, Range::positive());
  d.neck_length = r.quantity("dogbone.neck_length", Dim::length, d.neck_length, Range::positive());
  d.fillet_radius = r.quantity("dogbone.fillet_radius", Dim::length, d.fillet_radius, Range::positive());
  d.shoulder_diameter = r.quantity("dogbone.shoulder_diameter", Dim::length, d.shoulder_diameter, Range::positive());
  d.shoulder_length = r.quantity("dogbone.shoulder_length", Dim::length, d.shoulder_length, Range::positive());
  d.neck_rings = r.integer("dogbone.neck_rings", d.neck_rings, 1, 20);
  d.radius_fraction = r.number("dogbone.radius_fraction", d.radius_fraction, {0, 0.5, true, false});
  if (!(d.shoulder_diameter > d.neck_diameter))
    r.fail("dogbone.shoulder_diameter", "", "must exceed dogbone.neck_diameter");
}

static std::shared_ptr<sim::TriangleMesh> read_mesh(ScenarioReader& r, const std::string& key,
                                                   const std::string& unit_key, bool closed_solid = false) {
  // a path relative to the scenario file's folder
  const std::string rel = r.string(key, std::nullopt);
  // the length unit of the file's coordinates: a unit name ("mm") or a length ("0.001 m")
  const std::string u = r.string(unit_key, std::nullopt);
  double unit = 0;
  try {
    unit = sim::unit_factor(u, Dim::length);
  } catch (const std::invalid_argument&) {
    try {
      unit = sim::parse_quantity(u, Dim::length);
    } catch (const std::invalid_argument& e) {
      r.fail(unit_key, "\"" + u + "\"", std::string("a length unit (m, cm, mm, um) or a length: ") + e.what());
    }
  }
  if (!(unit > 0)) r.fail(unit_key, "\"" + u + "\"", "must be a positive length");
  const auto path = (std::filesystem::path(r.path()).parent_path() / rel).lexically_normal().string();
  r.note_file_read(path);
  try {
    return sim::load_mesh(path, unit, closed_solid);
  } catch (const sim::UserError& e) {
    r.fail(key, "\"" + rel + "\"", e.what());
  }
}

static void read_bending(ScenarioReader& r, stem::LabSetup& s) {
  auto& b = s.bending;
  b.span = r.quantity("test.span", Dim::length, b.span, Range::positive());
  b.indenter_diameter = r.quantity("test.indenter_diameter", Dim::length, b.indenter_diameter, Range::positive());
  b.support_diameter = r.quantity("test.support_diameter", Dim::length, b.support_diameter, Range::positive());
  if (r.has("test.indenter_mesh")) b.indenter_mesh = read_mesh(r, "test.indenter_mesh", "test.mesh_unit");
  else if (r.has("test.mesh_unit")) r.fail("test.mesh_unit", "", "only meaningful with test.indenter_mesh");
  if (b.span >= s.geometry.length) r.fail("test.span", "", "the span must be shorter than stem.length");
}

static void read_shear(ScenarioReader& r, stem::LabSetup& s) {
  auto& f = s.shear;
  f.blade_thickness = r.quantity("test.blade_thickness", Dim::length, f.blade_thickness, Range::positive());
  f.clearance = r.quantity("test.clearance", Dim::length, f.clearance, Range::non_negative());
  f.block_length = r.quantity("test.block_length", Dim::length, f.block_length, Range::positive());
  f.planes = r.integer("test.shear_planes", f.planes, 1, 2);
  if (2 * (0.5 * f.blade_thickness + f.clearance + f.block_length) > s.geometry.length)
    r.fail("test.block_length", "", "the slot and the two support blocks must fit on the stem (stem.length)");
}

stem::LabSetup read_lab_setup(ScenarioReader& r) {
  stem::LabSetup s;
  std::vector<std::string> names;
  for (const auto& t : stem::lab_tests()) names.push_back(t.name);
  const stem::LabTestInfo& info = *stem::find_lab_test(r.choice("run.test", std::nullopt, names));
  s.kind = info.kind;
  r.string("run.name", std::string("run"));
  if (info.dogbone) read_dogbone(r, s.dogbone);
  else read_stem_geometry(r, s.geometry);
  read_materials(r, s.materials);
  read_bond(r, s.bond);
  read_solver(r, s.solver);
  read_loading(r, s.test);
  // each test's own keys: the one place besides stem/lab_registry.cpp that names the tests
  switch (s.kind) {
    case stem::LabTest::bending: read_bending(r, s); break;
    case stem::LabTest::shear: read_shear(r, s); break;
    case stem::LabTest::tension:
      s.tension.grip_length = r.quantity("test.grip_length", Dim::length, s.tension.grip_length, Range::positive());
      if (s.tension.grip_length >= s.dogbone.shoulder_length)
        r.fail("test.grip_length", "", "must be shorter than dogbone.shoulder_length");
      break;
    case stem::LabTest::compression: break;
  }
  s.reference_peak = r.quantity("reference.peak_force", Dim::force, std::nullopt, Range::positive());
  s.reference_peak_sd = r.quantity("reference.peak_force_sd", Dim::force, 0.0, Range::non_negative());
  if (s.kind == stem::LabTest::bending)
    s.reference_modulus = r.quantity("reference.elastic_modulus", Dim::pressure, std::nullopt, Range::positive());
  return s;
}

}  // namespace scenario

namespace scenario {

machine::CuttingSetup read_cutting_setup(ScenarioReader& r) {
  machine::CuttingSetup c;
  read_solver(r, c.solver);
  read_materials(r, c.materials);
  read_bond(r, c.bond);
  read_stem_geometry(r, c.geometry);
  c.cutter_mesh = read_mesh(r, "cutter.mesh", "cutter.mesh_unit", true);
  c.flat_face_to_stubble =
      r.choice("cutter.face_to_stubble", std::string("flat"), {"flat", "bevel"}) == "flat";
  c.cutter_speed = r.number("cutter.speed_rpm", 600.0, Range::positive());
  for (const auto& [name, rides] : machine::bench_part_roles()) {
    const std::string key = "bench.parts." + name;
    if (r.has(key)) c.parts.push_back({name, rides, read_mesh(r, key, "bench.parts.unit", true)});
  }
  if (r.has("bench.parts.unit") && c.parts.empty()) r.fail("bench.parts.unit", "", "only meaningful with bench.parts meshes");
  c.cutter_mass_given = r.has("cutter.mass");
  c.cutter_inertia_given = r.has("cutter.inertia_kg_m2");
  c.carriage_mass_given = r.has("carriage.mass");
  c.bench.cutter_mass = r.quantity("cutter.mass", Dim::mass, c.bench.cutter_mass, Range::positive());
  c.bench.cutter_inertia = r.number("cutter.inertia_kg_m2", c.bench.cutter_inertia, Range::positive());
  c.bench.motor.rated_power = r.number("motor.rated_power_W", c.bench.motor.rated_power, Range::positive());
  c.bench.motor.rated_speed = r.number("motor.rated_speed_rpm", c.bench.motor.rated_speed, Range::positive());
  c.bench.motor.synchronous_speed = r.number("motor.synchronous_speed_rpm", c.bench.motor.synchronous_speed, Range::positive());
  c.bench.motor.breakdown_ratio = r.number("motor.breakdown_ratio", c.bench.motor.breakdown_ratio, {1, 1e300, true, false});
  c.bench.belt.driver_diameter = r.quantity("belt.driver_diameter", Dim::length, c.bench.belt.driver_diameter, Range::positive());
  c.bench.belt.driven_diameter = r.quantity("belt.driven_diameter", Dim::length, c.bench.belt.driven_diameter, Range::positive());
  c.bench.belt.pretension = r.quantity("belt.pretension", Dim::force, c.bench.belt.pretension, Range::positive());
  c.bench.belt.friction = r.number("belt.friction", c.bench.belt.friction, Range::positive());
  c.bench.carriage_mass = r.quantity("carriage.mass", Dim::mass, c.bench.carriage_mass, Range::positive());
  c.bench.feed_speed = r.quantity("carriage.feed_speed", Dim::velocity, c.bench.feed_speed, Range::positive());
  c.bench.sensor_stiffness = r.number("sensor.stiffness_N_per_m", c.bench.sensor_stiffness, Range::positive());
  c.bench.sensor_damping = r.number("sensor.damping_N_s_per_m", c.bench.sensor_damping, Range::non_negative());
  c.bench.step = r.quantity("coupling.bullet_step", Dim::time, c.bench.step, Range::positive());
  c.cut_position = r.quantity("cutting.cut_position", Dim::length, c.cut_position);
  if (!r.has("stem.band_centre")) c.geometry.band.centre = c.cut_position;
  c.clamp_length = r.quantity("cutting.clamp_length", Dim::length, c.clamp_length, Range::positive());
  c.top_clamp_length = r.quantity("cutting.top_clamp_length", Dim::length, 0.0, Range::non_negative());
  c.clamp_stiffness = r.number("cutting.clamp_stiffness_N_per_m", 0.0, Range::non_negative());
  c.clamp_locks_rotation = r.choice("cutting.clamp_rotation", std::string("locked"), {"locked", "free"}) == "locked";
  c.clamp_surface_only = r.choice("cutting.clamp_grip", std::string("all"), {"all", "surface"}) == "surface";
  c.radial_angle = r.quantity("cutting.radial_angle", Dim::angle, 0.0, {-80 * sim::kPi / 180, 80 * sim::kPi / 180, false, false});  // +-80 deg
  c.tilt = r.quantity("cutting.tilt", Dim::angle, 0.0, {-45 * sim::kPi / 180, 45 * sim::kPi / 180, false, false});  // +-45 deg
  c.approach_gap = r.quantity("cutting.approach_gap", Dim::length, c.approach_gap, Range::positive());
  c.max_travel = r.quantity("cutting.max_travel", Dim::length, 0.0, Range::non_negative());
  c.travel_after_separation = r.quantity("cutting.travel_after_separation", Dim::length, -1.0);
  if (r.has("cutting.travel_after_separation") && c.travel_after_separation < 0)
    throw sim::UserError(r.path() + ": key 'cutting.travel_after_separation' must be >= 0 (leave it out to run to max_travel)");
  if (r.has("rate_of_loading.sensitivity")) {
    // Required together: no silent reference time or cap (docs/physics.md, "Rate of loading").
    c.rate_sensitivity = r.number("rate_of_loading.sensitivity", 0.0, {0, 1, true, true});
    c.rate_reference_time = r.quantity("rate_of_loading.reference_time", Dim::time, std::nullopt, Range::positive());
    c.rate_max_factor = r.number("rate_of_loading.max_factor", std::nullopt, {1, 10, true, true});
  }
  c.record_interval = r.quantity("cutting.record_interval", Dim::time, c.record_interval, Range::positive());
  c.snapshot_interval = r.quantity("cutting.snapshot_interval", Dim::time, c.snapshot_interval, Range::positive());
  // the fixture's two sides must stay clear of the cut (checked here, before any output exists)
  const double half_length = 0.5 * c.geometry.length;
  auto mm = [](double v) { return sim::fmt("%.4g mm", v * 1e3); };
  if (!(c.clamp_length < c.cut_position + half_length))
    r.fail("cutting.clamp_length", "", "the clamp must end below the cut plane (stem from " + mm(-half_length) +
                                           ", cut_position " + mm(c.cut_position) + ")");
  if (!(c.top_clamp_length < half_length - c.cut_position))
    r.fail("cutting.top_clamp_length", "", "the top clamp must end above the cut plane (stem to " + mm(half_length) +
                                               ", cut_position " + mm(c.cut_position) + ")");
  const stem::BandSpec& band = c.geometry.band;
  if (band.present() && !(std::abs(band.centre) + 0.5 * band.width < half_length))
    r.fail("stem.band_width", "", "the refined band must lie inside the stem (x -+" + mm(half_length) + ")");
  return c;
}

}  // namespace scenario
