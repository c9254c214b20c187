#include "machine/cutting_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "machine/bench_mass.hpp"
#include "machine/coupling.hpp"
#include "machine/cut_pieces.hpp"
#include "machine/fixture_clamp.hpp"
#include "sim/format.hpp"
#include "sim/mass_properties.hpp"
#include "sim/revolution.hpp"
#include "stem/packing.hpp"

namespace machine {

const std::vector<sim::CurveColumn>& cutting_curve_columns() {
  static const std::vector<sim::CurveColumn> c = {
      {"time", "s"},         {"travel", "m"},       {"sensor_force", "N"}, {"force_on_cutter", "N"},
      {"clamp_force", "N"},  {"cutter_speed", "rpm"}, {"motor_torque", "N m"}, {"belt_force", "N"},
      {"carriage_speed", "m/s"}, {"intact_bonds", "-"}};
  return c;
}
std::vector<double> cutting_curve_row(const CuttingSample& c) {
  return {c.time,         c.travel,     c.sensor_force,   c.force_on_cutter, c.clamp_force,
          c.cutter_rpm,   c.motor_torque, c.belt_force,   c.carriage_speed, static_cast<double>(c.intact_bonds)};
}

namespace {
// The blade's nearest approach to the stem's surface, over its mesh's vertices that lie along the
// stem: the least distance from the stem's axis less its radius, and the direction (in the cross
// section) to that vertex.
struct Approach {
  double clearance = INFINITY;  // m
  sim::Vec3 outward = sim::Vec3::UnitY();
};
Approach nearest_approach(const CuttingSetup& S, const CutterPlacement& p) {
  const sim::Quat q = sim::Quat::FromTwoVectors(sim::Vec3::UnitZ(), p.axis);  // as the wall is posed
  Approach a;
  for (const auto& v : S.cutter_mesh->vertices()) {
    const sim::Vec3 w = p.centre + q * v;
    if (std::abs(w.x()) > 0.5 * S.geometry.length) continue;
    const double r = std::hypot(w.y(), w.z());
    if (r - 0.5 * S.geometry.diameter < a.clearance) {
      a.clearance = r - 0.5 * S.geometry.diameter;
      a.outward = r > 0 ? sim::Vec3(0, w.y() / r, w.z() / r) : sim::Vec3::UnitY();
    }
  }
  return a;
}

// Head on, the rim point on the radius through the stem's axis is the blade's nearest point to
// the stem. Tilted and at a radial angle it need not be: the disc's plane cuts the stem in an
// ellipse longer than the stem is wide, and the faces' ellipses lie off the mid-plane's along it
// (by the half thickness x tan(tilt) x sin(angle)), so a vertex can come nearer than
// approach_gap, or start inside the stem (tilt 30 and 40 degrees radial, tests/test_cutter.cpp).
// The cutter is then moved back along its line of approach until none is nearer.
// Vertices only: a rim segment of length l passing at r from the axis comes nearer than its ends
// by at most sqrt(r^2 + l^2 / 4) - r, 9 um for the mesh's 0.5 mm segments at r = 3.5 mm, against
// the 0.5 mm approach_gap.
void keep_blade_clear(const CuttingSetup& S, CutterPlacement& p, const sim::Vec3& toward) {
  for (int k = 0; k < 50; ++k) {
    const Approach a = nearest_approach(S, p);
    const double deficit = S.approach_gap - a.clearance;
    if (!(deficit > 1e-9)) return;  // within a nanometre: head-on placements stay as they were
    const double along = std::max(0.1, toward.dot(a.outward));  // clearance gained per metre moved
    p.centre += (deficit / along) * toward;
    p.contact_point += (deficit / along) * toward;
  }
}
}  // namespace

CutterPlacement place_cutter(const CuttingSetup& S, double R) {
  const double sign = S.flat_face_to_stubble ? 1.0 : -1.0;
  CutterPlacement p;
  p.axis = sign * sim::Vec3(std::cos(S.tilt), 0, std::sin(S.tilt));
  const sim::Vec3 feed = sim::Vec3::UnitY();
  const sim::Vec3 across = (sign * p.axis).cross(feed).normalized();  // in the disc's plane, normal to the feed
  // The radius at the radial angle from the line of feed passes through the stem's axis, and its
  // rim point lies approach_gap from the stem's surface: every rim point is then at least that far
  // from it. (Until 2026-12-25 that rim point was put on the line of feed through the axis, which
  // left the rim about (D/2 + gap) cos(angle) from the axis: inside a 6 mm stem from 31.3 degrees on.)
  const sim::Vec3 toward = std::cos(S.radial_angle) * feed - std::sin(S.radial_angle) * across;  // axis to the centre
  p.contact_point = sim::Vec3(S.cut_position, 0, 0) + (0.5 * S.geometry.diameter + S.approach_gap) * toward;
  p.centre = p.contact_point + R * toward;
  if (S.cutter_mesh) keep_blade_clear(S, p, toward);
  return p;
}

namespace {
// The blade's radius (its mesh's largest distance from the axis), half thickness (its largest
// |z|) and how far its faces reach along the stem from the cut plane, the tilt included.
struct BladeExtent {
  double radius = 0, half_thickness = 0, reach = 0;
  double tip_z = 0;  // the edge's tip along the axis (local z): the middle of the rim's outermost vertices' z
};
BladeExtent blade_extent(const CuttingSetup& S) {
  BladeExtent e;
  for (const auto& v : S.cutter_mesh->vertices()) {
    e.radius = std::max(e.radius, std::hypot(v.x(), v.y()));
    e.half_thickness = std::max(e.half_thickness, std::abs(v.z()));
  }
  // the tip: the vertices at the largest radius (within 1e-9 of it; a single bevel's land, a
  // double bevel's tip at mid-thickness, a tooth's point)
  double zlo = INFINITY, zhi = -INFINITY;
  for (const auto& v : S.cutter_mesh->vertices())
    if (std::hypot(v.x(), v.y()) >= e.radius * (1 - 1e-9)) {
      zlo = std::min(zlo, v.z());
      zhi = std::max(zhi, v.z());
    }
  e.tip_z = 0.5 * (zlo + zhi);
  e.reach = e.half_thickness / std::cos(S.tilt) + 0.5 * S.geometry.diameter * std::abs(std::tan(S.tilt));
  return e;
}

// The q-quantile of the values, interpolated linearly between the order statistics at q (n - 1)
// (numpy's default, so that a check from run.h5 gets the same number); NaN when there are none.
double quantile_linear(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const size_t k = static_cast<size_t>(at);
  if (k + 1 >= v.size()) return v.back();
  return v[k] + (at - static_cast<double>(k)) * (v[k + 1] - v[k]);
}
}  // namespace

void check_cutting_setup(const CuttingSetup& S) {
  if (!S.cutter_mesh) throw sim::UserError("cutting run: no cutter mesh");
  if (!(S.bond.kn > 0) || !(S.bond.ks > 0) || !(S.bond.sigma_max > 0) || !(S.bond.tau_max > 0) || !(S.bond.disk > 0))
    throw sim::UserError("cutting run: the bond parameters (k_n, k_s, sigma_max, tau_max, disk) must all be > 0");
  const double L = S.geometry.length;
  if (!(S.clamp_length > 0 && S.clamp_length < S.cut_position + 0.5 * L))
    throw sim::UserError("cutting run: the clamp (clamp_length) must end below the cut plane (cut_position)");
  if (!(S.top_clamp_length >= 0 && S.top_clamp_length < 0.5 * L - S.cut_position))
    throw sim::UserError("cutting run: the top clamp (top_clamp_length) must end above the cut plane (cut_position)");
  const double blade_reach = blade_extent(S).reach;
  // the jaws must stop short of the blade's stubble-side face: the lever between them is > 0
  const double jaws_end = -0.5 * L + S.clamp_length;
  if (!(jaws_end < S.cut_position - blade_reach))
    throw sim::UserError("cutting run: the clamp's jaws (to x " + sim::fmt("%.4g", jaws_end * 1e3) +
                         " mm) reach the blade's path (from x " + sim::fmt("%.4g", (S.cut_position - blade_reach) * 1e3) +
                         " mm): the lever from the jaws to the blade must be positive (cutting.clamp_length, "
                         "cutting.cut_position)");
  // a refined band must hold the blade's path through the stem (its faces, tilt included), two of
  // its layers clear of each end: the join zone there never breaks (stem/specimen.cpp)
  const stem::BandSpec& band = S.geometry.band;
  if (band.present()) {
    const stem::Packing packing = stem::pack_cylinder(S.geometry);
    // The band may run into the jaws: a tear along the grain then ends at the jaws' edge, as in
    // the rig, and not at the band's join zone, which never breaks (docs/machine.md, "The band
    // into the jaws"). Rigid jaws hold each sphere in place, whatever its size; compliant pads
    // give each sphere its share of the held volume (machine/fixture_clamp.hpp).
    const double lo = packing.band_lo + 2 * packing.band_layer_pitch, hi = packing.band_hi - 2 * packing.band_layer_pitch;
    if (!(lo <= S.cut_position - blade_reach && hi >= S.cut_position + blade_reach))
      throw sim::UserError("cutting run: the refined band's breakable part (x " + sim::fmt("%.4g", lo * 1e3) + " to " +
                           sim::fmt("%.4g", hi * 1e3) + " mm, two band layers inside its ends) must hold the blade's "
                           "path through the stem (x " + sim::fmt("%.4g", (S.cut_position - blade_reach) * 1e3) +
                           " to " + sim::fmt("%.4g", (S.cut_position + blade_reach) * 1e3) +
                           " mm): widen stem.band_width");
  }
}

CuttingResult run_cutting(const CuttingSetup& S, const CuttingHooks& hooks) {
  check_cutting_setup(S);
  sim::Simulation s;
  s.settings = S.solver;
  s.settings.gravity.setZero();  // the stem's weight is carried by the clamp; it is negligible here
  const stem::SpecimenInfo specimen = stem::build_cylinder_specimen(s, S.geometry, S.materials, S.bond);
  if (hooks.on_note && !specimen.band.empty()) hooks.on_note(specimen.band);
  if (hooks.on_note && !specimen.band_warning.empty()) hooks.on_note(specimen.band_warning);
  if (S.rate_sensitivity > 0) {
    s.bond_model.rate_sensitivity = S.rate_sensitivity;
    s.bond_model.rate_reference_time = S.rate_reference_time;
    s.bond_model.rate_max_factor = S.rate_max_factor;
    s.bonds.load_start.assign(s.bond_model.size(), -1.0);
    if (hooks.on_note)
      hooks.on_note("rate of loading: the bonds' tensile and shear strengths x 1 + " + sim::fmt("%g", S.rate_sensitivity) +
                    " log10(" + sim::fmt("%g", S.rate_reference_time) + " s / t_L), at most x " +
                    sim::fmt("%g", S.rate_max_factor) + " (t_L: the time since a bond's stress ratio rose past 1/2)");
  }
  // the clamp: every sphere of the stubble end, riding with the carriage
  FixtureClamp fixture = make_fixture_clamp(S, s, specimen);
  const std::vector<int> stubble_held = std::move(fixture.stubble_held);
  if (hooks.on_note && fixture.band_spheres_held > 0)
    hooks.on_note("note: the jaws hold " + std::to_string(fixture.band_spheres_held) + " of the refined band's spheres" +
                  (S.clamp_stiffness > 0
                       ? "; the pads' springs, a stiffness per unit of held volume, sum to " +
                             sim::fmt("%.4g", fixture.pad_stiffness) + " N/m, " + sim::fmt("%.4g", fixture.band_pad_stiffness) +
                             " N/m of it on the band's spheres"
                       : std::string("; a rigid jaw's edge is a stress concentration, which the band's finer lattice "
                                     "resolves more sharply than the coarse stem's, and a section can fail there")) +
                  " (docs/machine.md, \"The band into the jaws\")");
  const int ci = s.add_clamp(std::move(fixture.clamp));
  // the cutter: where the placement puts it
  BenchSpec b = S.bench;
  b.feed_direction = sim::Vec3::UnitY();
  const BladeExtent blade = blade_extent(S);
  const double R = blade.radius, half_thickness = blade.half_thickness, blade_reach = blade.reach;
  // the normal of the blade's mid-plane toward the free end, and the tip's height along it (the
  // mesh's local z is the cutter's axis, which points to the free end with the flat face to the stubble)
  const double to_free = S.flat_face_to_stubble ? 1.0 : -1.0;
  const double tip_height = to_free * blade.tip_z;
  const CutterPlacement place = place_cutter(S, R);
  b.cutter_radius = R;
  b.cutter_centre = place.centre;
  b.cutter_axis = place.axis;
  sim::Wall w;
  w.name = "cutter";
  w.kind = sim::WallKind::mesh;
  w.material = 1;
  w.mesh = S.cutter_mesh;
  w.state.origin = b.cutter_centre;
  w.state.orientation = sim::Quat::FromTwoVectors(sim::Vec3::UnitZ(), b.cutter_axis);
  w.external_motion = true;
  // a cutter without teeth is a body of revolution about its local z: its spin moves no surface
  const sim::Revolution rev = sim::revolution_about(*S.cutter_mesh, sim::Vec3::UnitZ());
  if (rev.is_revolution) {
    w.spin_axis_local = sim::Vec3::UnitZ();
    w.spin_tolerance = rev.tolerance;
  }
  const int wi = s.add_wall(std::move(w));
  SeparationWatch watch(s, stubble_held, S.cut_position + blade_reach);
  apply_mesh_masses(b, *S.cutter_mesh, S.parts, S.materials.steel.density,
                    {S.cutter_mass_given, S.cutter_inertia_given, S.carriage_mass_given});
  // the rig's carriage is at its feed speed before the stem reaches the cutter: so are the
  // carriage, its drive and the stem here, from the start
  b.feed_ramp = 0;
  for (auto& v : s.state.v) v = b.feed_speed * b.feed_direction;
  // and the clamp, before prepare() evaluates the first forces: a compliant clamp's dampers pull
  // its spheres toward the clamp's velocity, and at rest they would kick every held sphere back
  // (by some 5 mm/s on the main job's stem), which also kept the stem from coasting to the blade
  s.clamps[ci].state.velocity = b.feed_speed * b.feed_direction;
  s.prepare();
  if (hooks.on_note && s.selective_scaling_report().listed > 0) hooks.on_note(s.selective_scaling_report().describe());
  const std::vector<sim::Vec3> x0 = s.state.x;  // the reference configuration, for the faces
  Bench bench(b);
  bench.set_cutter_speed(S.cutter_speed * 2 * sim::kPi / 60);
  bench.set_carriage_speed(b.feed_speed);
  BenchCoupling coupling(bench, s, wi, ci);
  CuttingResult res;
  res.cutter_mass = b.cutter_mass;
  res.cutter_inertia = b.cutter_inertia;
  res.carriage_mass = b.carriage_mass;
  res.rotor_inertia = b.motor.rotor_inertia;
  res.substeps = coupling.substeps();
  res.dem_dt = s.dt;
  res.selective_scaling = s.selective_scaling_report();
  res.particles = s.model.size();
  res.clamped = static_cast<int>(s.clamps[ci].particles.size());
  res.initial_bonds = static_cast<long>(s.bonds.intact.size());
  const double max_travel = S.max_travel > 0 ? S.max_travel : S.geometry.diameter + S.approach_gap + 2e-3;
  res.min_cutter_rpm = 1e300;
  double next_record = 0, next_snapshot = 0;
  const long initial = res.initial_bonds;
  sim::H5Output* out = hooks.out;
  if (out) {
    out->set_attribute("test", "cutting");
    out->set_attribute("time_step", s.dt);
    out->set_attribute("bullet_step", b.step);
    out->set_attribute("substeps", static_cast<double>(res.substeps));
    out->set_attribute("cut_plane_x", S.cut_position);
    out->set_attribute("cutter_half_thickness", half_thickness);
    // breaks below the blade (-1) are on the stubble's side, above it (+1) on the free end's
    out->set_reference_plane(sim::Vec3(S.cut_position, 0, 0), b.cutter_axis * to_free,
                             half_thickness);
    out->set_attribute("cutter_face_to_stubble", S.flat_face_to_stubble ? "flat" : "bevel");
    // the edge's tip, m from the blade's mid-plane along the reference plane's normal (+: toward
    // the free end): -half thickness with the flat face to the stubble, + with the bevel, 0 with a
    // double bevel
    out->set_attribute("edge_tip_height", tip_height);
    out->write_static(s);
    for (const auto& part : S.parts) out->add_part(part.name, *part.mesh, part.rides != Rides::frame);
  }
  // each moving part's motion from its rest pose: the body's, about the body's pivot
  const BodyState cutter0 = bench.cutter(), rotor0 = bench.rotor(), carriage0 = bench.carriage();
  std::vector<sim::Vec3> pivot;
  for (const auto& part : S.parts)
    pivot.push_back(part.rides == Rides::motor ? sim::mass_properties(*part.mesh).centroid : b.cutter_centre);
  auto move_parts = [&] {
    for (size_t k = 0; k < S.parts.size(); ++k) {
      const Rides r = S.parts[k].rides;
      if (r == Rides::frame) continue;
      if (r == Rides::carriage) {
        out->set_part_motion(static_cast<int>(k), sim::Mat3::Identity(), bench.carriage().origin - carriage0.origin);
        continue;
      }
      const BodyState now = r == Rides::cutter ? bench.cutter() : bench.rotor();
      const BodyState& then = r == Rides::cutter ? cutter0 : rotor0;
      const sim::Mat3 R = (now.orientation * then.orientation.inverse()).toRotationMatrix();
      out->set_part_motion(static_cast<int>(k), R, pivot[k] - R * pivot[k]);
    }
  };
  std::vector<int> broken;  // bond indices, in order
  std::vector<double> depth_below_tip;  // m, of each break, toward the stubble from the edge's tip
  const sim::Vec3 blade_point(S.cut_position, 0, 0);  // on the blade's mid-plane (normal: the cutter's axis)
  const std::function<void()> record_breaks = [&] {
    if (s.new_breaks.empty()) return;
    for (const auto& e : s.new_breaks) {
      broken.push_back(e.bond);
      const double height = (e.midpoint - blade_point).dot(b.cutter_axis);  // along the axis from the mid-plane
      if (std::abs(height) <= half_thickness + kAtBladeMargin) ++res.breaks_at_blade;
      depth_below_tip.push_back(tip_height - to_free * height);
    }
    if (out) out->append_breaks(s.new_breaks);
  };
  long breaks_seen = 0;
  std::chrono::steady_clock::time_point wall_contact;
  while (true) {
    if (out && s.time >= next_snapshot) {
      move_parts();
      out->write_snapshot(s);
      next_snapshot += S.snapshot_interval;
    }
    coupling.advance(record_breaks);
    const BenchSignals& g = bench.signals();
    if (res.first_contact_time < 0 && coupling.cutter_load().force.squaredNorm() > 0) {
      res.first_contact_time = g.time;
      wall_contact = std::chrono::steady_clock::now();
    }
    if (res.separation_time < 0 && s.total_breaks != breaks_seen) {
      breaks_seen = s.total_breaks;
      if (watch.separated()) {
        res.separation_time = g.time;
        res.travel_at_separation = g.carriage_position;
        res.wall_to_separation = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_contact).count();
      }
    }
    res.peak_clamp_force = std::max(res.peak_clamp_force, -coupling.carriage_load().force.dot(b.feed_direction));
    res.min_cutter_rpm = std::min(res.min_cutter_rpm, g.cutter_omega * 60 / (2 * sim::kPi));
    if (g.sensor_force > res.peak_force) {
      res.peak_force = g.sensor_force;
      res.travel_at_peak = g.carriage_position;
    }
    res.interrupted = hooks.interrupt && hooks.interrupt->load();
    const bool done = g.carriage_position >= max_travel || res.interrupted ||
                      (S.travel_after_separation >= 0 && res.separation_time >= 0 &&
                       g.carriage_position >= res.travel_at_separation + S.travel_after_separation);
    if (g.time >= next_record || done) {
      const long intact = initial - static_cast<long>(s.total_breaks);
      CuttingSample c{g.time,         g.carriage_position, g.sensor_force, g.cutter_omega * 60 / (2 * sim::kPi),
                      g.motor_torque, g.belt_force,        g.carriage_speed,
                      -coupling.cutter_load().force.dot(b.feed_direction),
                      -coupling.carriage_load().force.dot(b.feed_direction), intact};
      res.samples.push_back(c);
      if (hooks.on_sample) hooks.on_sample(c);
      if (out) out->append_curve(cutting_curve_row(c));
      next_record += S.record_interval;
    }
    if (done) break;
  }
  res.broken_bonds = static_cast<long>(s.total_breaks);
  res.break_depth_below_tip_p90 = quantile_linear(depth_below_tip, 0.9);
  res.edge_tip_height = tip_height;
  res.dem_steps = static_cast<long>(s.step_count);
  res.dem_steps_coasted = static_cast<long>(s.coasted_steps);
  res.rebuilds = static_cast<long>(s.rebuild_count);
  const sim::Wall& cw = s.walls[wi];
  for (const auto& x : s.state.x)
    if (cw.mesh->contains(cw.state.orientation.inverse() * (x - cw.state.origin))) ++res.particles_inside_cutter;
  // the faces, measured where the pieces started: in columns of the band's spheres where it has
  // one (the face lies in it), else of the stem's mean sphere. A stem that has not parted has no
  // faces (its "stubble" would be the whole stem).
  if (res.separation_time >= 0) {
    double face_cell = 0;
    if (S.geometry.band.present())
      for (int p = 0; p < s.model.size(); ++p)
        face_cell = face_cell > 0 ? std::min(face_cell, 2 * s.model.radius[p]) : 2 * s.model.radius[p];
    const CutFaces faces = measure_faces(s, x0, stubble_held.front(), broken, S.cut_position,
                                         b.cutter_axis * to_free, half_thickness,
                                         face_cell);
    res.stubble_face = faces.stubble;
    res.free_face = faces.free_end;
  } else {
    res.stubble_face = stem::not_measured(-1);
    res.free_face = stem::not_measured(+1);
  }
  if (out) {
    for (const auto* f : {&res.stubble_face, &res.free_face})
      out->write_group(f->side < 0 ? "section/stubble" : "section/free",
                       {{"columns", static_cast<double>(f->columns)}, {"mean_height", f->mean_height}, {"rq", f->rq},
                        {"peak_to_valley", f->peak_to_valley}, {"damage_mean", f->damage_mean}, {"damage_max", f->damage_max},
                        {"broken_bonds", static_cast<double>(f->broken_bonds)}, {"torn_fraction", f->torn_fraction}},
                       {{"u", "m", f->u}, {"v", "m", f->v}, {"height", "m", f->height}});
    move_parts();
    out->write_snapshot(s);
    out->set_attribute("peak_force", res.peak_force);
    out->set_attribute("travel_at_peak", res.travel_at_peak);
    out->set_attribute("broken_bonds", static_cast<double>(res.broken_bonds));
    out->set_attribute("particles_inside_cutter", static_cast<double>(res.particles_inside_cutter));
  }
  return res;
}

}  // namespace machine
