#include "stem/lab_test.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "sim/h5_output.hpp"
#include "stem/lab_registry.hpp"
#include "stem/bending_test.hpp"
#include "stem/compression_test.hpp"
#include "stem/shear_test.hpp"
#include "stem/tension_test.hpp"

namespace stem {

const std::vector<sim::CurveColumn>& lab_curve_columns() {
  static const std::vector<sim::CurveColumn> c = {{"time", "s"}, {"displacement", "m"}, {"force", "N"}, {"reaction_force", "N"}};
  return c;
}

const char* lab_test_name(LabTest t) { return lab_test_info(t).name; }

double LabRig::displacement() const {
  const sim::Vec3 d = load_wall >= 0 ? sim->walls[load_wall].state.displacement : sim->clamps[load_clamp].state.displacement;
  return d.dot(direction);
}

double LabRig::force() const {
  const sim::Vec3 f = load_wall >= 0 ? sim->walls[load_wall].state.force : sim->clamps[load_clamp].state.force;
  return -f.dot(direction);
}

double LabRig::reaction() const {
  sim::Vec3 f = sim::Vec3::Zero();
  for (int w : reaction_walls) f += sim->walls[w].state.force;
  for (int c : reaction_clamps) f += sim->clamps[c].state.force;
  return f.dot(direction) - weight_along();
}

double LabRig::weight_along() const {
  double m = 0;
  for (int p = 0; p < sim->model.size(); ++p) m += sim->true_mass(p);
  return m * sim->settings.gravity.dot(direction);
}

LabRig start_stem_rig(const LabSetup& setup) {
  LabRig rig;
  rig.sim = std::make_unique<sim::Simulation>();
  rig.sim->settings = setup.solver;
  rig.specimen = build_cylinder_specimen(*rig.sim, setup.geometry, setup.materials, setup.bond);
  return rig;
}

sim::PrescribedMotion crosshead_motion(const LabSetup& setup, const sim::Vec3& direction) {
  sim::PrescribedMotion m;
  m.velocity = setup.test.speed * direction;
  m.ramp_time = setup.test.ramp_time;
  return m;
}

LabRig build_rig(const LabSetup& setup) {
  if (!(setup.test.speed > 0)) throw sim::UserError("test speed must be positive");
  if (!(setup.test.max_displacement > 0)) throw sim::UserError("test max_displacement must be positive");
  return lab_test_info(setup.kind).build(setup);
}

LabResult run_lab(const LabSetup& setup, const RunOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  const LoadingSpec& T = setup.test;
  LabResult res;
  res.kind = setup.kind;
  LabRig rig = build_rig(setup);
  sim::Simulation& s = *rig.sim;
  res.specimen = rig.specimen;
  res.time_step = rig.time_step;
  res.dt = s.dt;

  // Duration estimate: ramp (average half speed) plus travel to max displacement.
  const double t_end = T.max_displacement / T.speed + 0.5 * T.ramp_time;
  const double rec_dt = T.record_interval > 0 ? T.record_interval : t_end / 2000;
  const double snap_dt = T.snapshots > 0 ? t_end / T.snapshots : 1e300;
  const std::int64_t rec_every = std::max<std::int64_t>(1, std::llround(rec_dt / s.dt));
  const std::int64_t snap_every = std::max<std::int64_t>(1, std::llround(snap_dt / s.dt));

  std::unique_ptr<sim::H5Output> out;
  if (!opt.output_dir.empty()) {
    std::filesystem::create_directories(opt.output_dir);
    // Files of an earlier run in this folder must not pass for this run's results.
    for (const char* stale : {"curve.csv", "summary.csv", "run.xdmf", "curve.png"})
      std::filesystem::remove(std::filesystem::path(opt.output_dir) / stale);
    res.h5_path = opt.output_dir + "/run.h5";
    res.csv_path = opt.output_dir + "/curve.csv";
    out = std::make_unique<sim::H5Output>(
        res.h5_path, std::vector<sim::CurveColumn>{{"time", "s"}, {"displacement", "m"}, {"force", "N"},
                                                   {"reaction_force", "N"}, {"intact_bonds", "-"}, {"contacts", "-"},
                                                   {"kinetic_energy", "J"}});
    out->set_attribute("test", lab_test_name(setup.kind));
    out->set_attribute("scenario", opt.scenario_text);
    out->set_attribute("time_step", s.dt);
    out->set_attribute("time_step_limited_by", res.time_step.limited_by);
    out->set_attribute("bond_disk_reading", setup.bond.reading == DiskReading::absolute_radius
                                                ? "absolute radius" : "scale x smaller particle radius");
    out->set_attribute("bond_normal_stiffness_as_built", rig.specimen.bond_kn);
    out->set_attribute("bond_disk_radius_as_built", rig.specimen.bond_disk_radius);
    out->set_attribute("bond_strength_as_built", rig.specimen.bond_sigma_max);
    if (!rig.notes.empty()) out->set_attribute("rig_notes", rig.notes);
    out->write_static(s);
    out->write_snapshot(s);
  }
  auto log = [&](const std::string& m) { if (opt.log) opt.log(m); };
  {
    std::ostringstream m;
    m << lab_test_name(setup.kind) << " specimen: " << res.specimen.particles << " spheres of radius "
      << res.specimen.particle_radius * 1e3 << " mm (" << res.specimen.layers << " layers), " << res.specimen.bonds
      << " bonds (k_n " << res.specimen.bond_kn << " N/m^3, disk radius " << res.specimen.bond_disk_radius * 1e3
       << " mm, sigma_max " << res.specimen.bond_sigma_max << " Pa as built); time step " << s.dt << " s (" << res.time_step.limited_by << "; Rayleigh "
      << res.time_step.rayleigh << " s, bond " << std::min(res.time_step.bond_translation, res.time_step.bond_rotation)
      << " s)";
    if (res.specimen.affine_axial_modulus > 0)
      m << "; lattice axial modulus (affine estimate) " << res.specimen.affine_axial_modulus << " Pa";
    log(m.str());
    if (!res.specimen.band.empty()) log(res.specimen.band);
    if (!res.specimen.band_warning.empty()) log(res.specimen.band_warning);
    if (s.selective_scaling_report().listed > 0) log(s.selective_scaling_report().describe());
    log(describe_census(bond_census(s)));
    if (s.held_bond_count() > 0)
      log(std::to_string(s.held_bond_count()) + " bonds held rigidly within a grip: passed by each step (their motion is zero)");
    if (!rig.notes.empty()) log(rig.notes);
  }

  double peak = 0;
  bool seen_peak_drop = false;
  // A run that fails (a blow-up) leaves its file marked "failed: ..." and no curve.csv.
  auto step_or_fail = [&] {
    try {
      s.step();
    } catch (const sim::UserError& e) {
      if (out) out->finish(std::string("failed: ") + e.what());
      throw;
    }
  };
  while (true) {
    step_or_fail();
    if (out && !s.new_breaks.empty()) out->append_breaks(s.new_breaks);
    const double disp = rig.displacement();
    const bool record = s.step_count % rec_every == 0;
    if (record) {
      const double f = rig.force();
      const double fr = rig.reaction();
      res.time.push_back(s.time);
      res.disp.push_back(disp);
      res.force.push_back(f);
      res.reaction.push_back(fr);
      peak = std::max(peak, f);
      if (out) {
        out->append_curve({s.time, disp, f, fr, static_cast<double>(s.bonds.count_intact()),
                           static_cast<double>(s.contact_count()), s.kinetic_energy()});
      }
      if (peak > 0 && f < T.stop_drop_fraction * peak && s.total_breaks > 0) seen_peak_drop = true;
      if (opt.progress && s.step_count % (rec_every * 20) == 0) {
        std::ostringstream st;
        st << std::fixed << std::setprecision(3) << "d=" << disp * 1e3 << " mm F=" << std::setprecision(2) << f
           << " N broken=" << s.total_breaks;
        opt.progress(std::min(1.0, disp / T.max_displacement), s.time, st.str());
      }
    }
    if (out && s.step_count % snap_every == 0) out->write_snapshot(s);
    if (seen_peak_drop) { res.fractured = true; break; }
    if (disp >= T.max_displacement) break;
    if (opt.interrupt && opt.interrupt->load()) { res.interrupted = true; break; }
  }
  res.steps = s.step_count;
  res.rebuilds = s.rebuild_count;
  res.sim_time = s.time;
  res.breaks = s.total_breaks;
  res.bonds_intact_end = s.bonds.count_intact();
  res.curve = analyse_curve(res.disp, res.force);
  if (setup.kind == LabTest::bending)
    res.modulus = apparent_modulus(res.curve.slope, setup.bending.span, setup.geometry.diameter);
  // Quasi-static equilibrium over the linear window: crosshead force = the other fixtures'
  // reaction less the weight, up to the specimen's inertia (rms of the gap / mean force).
  double sq = 0, fsum = 0;
  int cnt = 0;
  for (int k = 0; k < res.curve.peak_index; ++k)
    if (res.force[k] > res.curve.fit_lo && res.force[k] < res.curve.fit_hi) {
      const double gap = res.force[k] - res.reaction[k];
      sq += gap * gap;
      fsum += res.force[k];
      ++cnt;
    }
  res.equilibrium_error = cnt ? std::sqrt(sq / cnt) / (fsum / cnt) : 0.0;
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  if (out) {
    out->write_snapshot(s);
    out->set_attribute("peak_force", res.curve.peak_force);
    out->set_attribute("displacement_at_peak", res.curve.disp_at_peak);
    out->set_attribute("linear_slope", res.curve.slope);
    if (setup.kind == LabTest::bending) out->set_attribute("apparent_modulus", res.modulus);
    out->set_attribute("fractured", res.fractured ? "yes" : "no");
    std::vector<std::vector<double>> rows;
    for (size_t k = 0; k < res.time.size(); ++k) rows.push_back({res.time[k], res.disp[k], res.force[k], res.reaction[k]});
    sim::write_curve_csv(res.csv_path, std::string(lab_test_name(setup.kind)) + " curve", res.interrupted,
                         lab_curve_columns(), rows);
    out->finish(res.interrupted ? "interrupted" : "complete");
  }
  return res;
}

}  // namespace stem
