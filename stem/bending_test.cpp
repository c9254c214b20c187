#include "stem/bending_test.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "sim/h5_output.hpp"

namespace stem {

double apparent_modulus(double slope, double span, double diameter) {
  const double J = sim::kPi * std::pow(diameter, 4) / 64;
  return slope * span * span * span / (48 * J);
}
double beam_slope(double modulus, double span, double diameter) {
  const double J = sim::kPi * std::pow(diameter, 4) / 64;
  return 48 * modulus * J / (span * span * span);
}

static sim::Wall rod(const std::string& name, int material, const sim::Vec3& at, double radius,
                     double half_length) {
  sim::Wall w;
  w.name = name;
  w.kind = sim::WallKind::cylinder;
  w.material = material;
  w.origin = at;
  w.axis_local = sim::Vec3::UnitY();
  w.radius = radius;
  w.half_length = half_length;
  return w;
}

BendingRig build_bending_rig(const BendingSetup& setup) {
  const BendingSpec& T = setup.test;
  if (!(T.span > 0 && T.span < setup.geometry.length))
    throw sim::UserError("bending span must be positive and shorter than the stem");
  if (!(T.speed > 0)) throw sim::UserError("bending speed must be positive");
  if (!(T.max_displacement > 0)) throw sim::UserError("bending max_displacement must be positive");
  BendingRig rig;
  rig.sim = std::make_unique<sim::Simulation>();
  sim::Simulation& s = *rig.sim;
  s.settings = setup.solver;
  rig.specimen = build_cylinder_specimen(s, setup.geometry, setup.materials, setup.bond);
  const int steel = 1;
  const double hl = setup.geometry.diameter;  // rods longer than the stem is wide
  const double rs = 0.5 * T.support_diameter, ri = 0.5 * T.indenter_diameter;
  const double zs = rig.specimen.z_min - rs;
  rig.support_left = s.add_wall(rod("support_left", steel, {-0.5 * T.span, 0, zs}, rs, hl));
  rig.support_right = s.add_wall(rod("support_right", steel, {0.5 * T.span, 0, zs}, rs, hl));
  sim::Wall ind = rod("indenter", steel, {0, 0, rig.specimen.z_max + ri + T.gap}, ri, hl);
  if (T.indenter_mesh) {
    // the mesh's lowest point sits where the rod's would
    double zmin = 1e300;
    for (const auto& v : T.indenter_mesh->vertices()) zmin = std::min(zmin, v.z());
    ind.kind = sim::WallKind::mesh;
    ind.mesh = T.indenter_mesh;
    ind.origin = {0, 0, rig.specimen.z_max + T.gap - zmin};
  }
  ind.motion.velocity = sim::Vec3(0, 0, -T.speed);
  ind.motion.ramp_time = T.ramp_time;
  rig.indenter = s.add_wall(ind);
  rig.time_step = s.prepare();
  return rig;
}

BendingResult run_bending(const BendingSetup& setup, const RunOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  const BendingSpec& T = setup.test;
  BendingResult res;
  BendingRig rig = build_bending_rig(setup);
  sim::Simulation& s = *rig.sim;
  res.specimen = rig.specimen;
  res.time_step = rig.time_step;
  res.dt = s.dt;
  const int w_left = rig.support_left, w_right = rig.support_right, w_ind = rig.indenter;
  double mass = 0;
  for (double m : s.model.mass) mass += m;
  const double weight = mass * -s.settings.gravity.z();  // N, carried by the supports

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
    for (const char* stale : {"curve.csv", "summary.csv", "run.xdmf"})
      std::filesystem::remove(std::filesystem::path(opt.output_dir) / stale);
    res.h5_path = opt.output_dir + "/run.h5";
    res.csv_path = opt.output_dir + "/curve.csv";
    out = std::make_unique<sim::H5Output>(
        res.h5_path,
        std::vector<std::string>{"time", "displacement", "force", "support_force", "intact_bonds", "contacts", "kinetic_energy"},
        std::vector<std::string>{"s", "m", "N", "N", "-", "-", "J"});
    out->set_attribute("test", "three_point_bending");
    out->set_attribute("scenario", opt.scenario_text);
    out->set_attribute("time_step", s.dt);
    out->set_attribute("time_step_limited_by", res.time_step.limited_by);
    out->set_attribute("bond_disk_reading", setup.bond.reading == DiskReading::absolute_radius
                                                ? "absolute radius" : "scale x smaller particle radius");
    out->write_static(s);
    out->write_snapshot(s);
  }
  auto log = [&](const std::string& m) { if (opt.log) opt.log(m); };
  {
    std::ostringstream m;
    m << "specimen: " << res.specimen.particles << " spheres (" << res.specimen.layers << " layers x "
      << res.specimen.per_layer << "), " << res.specimen.bonds << " bonds; time step " << s.dt
      << " s (" << res.time_step.limited_by << "; Rayleigh " << res.time_step.rayleigh << " s, bond "
      << std::min(res.time_step.bond_translation, res.time_step.bond_rotation) << " s); lattice axial modulus "
      << "(affine estimate) " << res.specimen.affine_axial_modulus << " Pa";
    log(m.str());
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
    const double disp = -s.walls[w_ind].displacement.z();
    const bool record = s.step_count % rec_every == 0;
    if (record) {
      const double f = s.walls[w_ind].force.z();
      const double fs = -(s.walls[w_left].force.z() + s.walls[w_right].force.z());
      res.time.push_back(s.time);
      res.disp.push_back(disp);
      res.force.push_back(f);
      res.support_force.push_back(fs);
      peak = std::max(peak, f);
      if (out) {
        out->append_curve({s.time, disp, f, fs, static_cast<double>(s.bonds.count_intact()),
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
  res.sim_time = s.time;
  res.breaks = s.total_breaks;
  res.bonds_intact_end = s.bonds.count_intact();
  res.curve = analyse_curve(res.disp, res.force);
  res.modulus = apparent_modulus(res.curve.slope, T.span, setup.geometry.diameter);
  // Quasi-static equilibrium over the linear window: indenter force = support reactions -
  // weight, up to the stem's inertia (rms of the gap / mean force).
  double sq = 0, fsum = 0;
  int cnt = 0;
  for (int k = 0; k < res.curve.peak_index; ++k)
    if (res.force[k] > res.curve.fit_lo && res.force[k] < res.curve.fit_hi) {
      const double gap = res.force[k] - (res.support_force[k] - weight);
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
    out->set_attribute("apparent_modulus", res.modulus);
    out->set_attribute("fractured", res.fractured ? "yes" : "no");
    std::ofstream csv(res.csv_path);
    csv << "# stemcut three-point bending curve; status: " << (res.interrupted ? "interrupted" : "complete") << "\n";
    csv << "time_s,displacement_m,force_N,support_force_N\n" << std::setprecision(10);
    for (size_t k = 0; k < res.time.size(); ++k)
      csv << res.time[k] << "," << res.disp[k] << "," << res.force[k] << "," << res.support_force[k] << "\n";
    out->finish(res.interrupted ? "interrupted" : "complete");
  }
  return res;
}

}  // namespace stem
