// `stemcut run`: one scenario (a lab test or a cutting run) with progress, log, the result block
// printed and summary.csv, curve.csv, run.h5 written; the quasi-static rate check.
#include "studies/lab_run.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "machine/cutting_run.hpp"
#include "scenario/lab_scenario.hpp"
#include "scenario/reader.hpp"
#include "sim/format.hpp"
#include "sim/h5_output.hpp"
#include "sim/units.hpp"
#include "stem/bending_test.hpp"
#include "stem/lab_registry.hpp"
#include "studies/progress.hpp"
#include "studies/result_files.hpp"
#include "studies/studies.hpp"

namespace studies {

namespace {

std::atomic<bool> g_interrupt{false};
void on_signal(int) { g_interrupt = true; }

}  // namespace

stem::LabResult run_lab_once(const stem::LabSetup& setup, const std::string& out_dir, const std::string& label,
                             const std::string& scenario_text) {
  Progress prog(label);
  std::filesystem::create_directories(out_dir);
  prog.open_log(out_dir + "/run.log");
  stem::RunOptions opt;
  opt.output_dir = out_dir;
  opt.scenario_text = scenario_text;
  opt.progress = [&](double f, double t, const std::string& st) { prog.update(f, t, st); };
  opt.log = [&](const std::string& m) { prog.log(m); };
  opt.interrupt = &g_interrupt;
  auto r = stem::run_lab(setup, opt);
  prog.end_line();
  std::ostringstream m;
  m << "done: " << r.steps << " steps, " << r.sim_time * 1e3 << " ms simulated, " << r.wall_seconds << " s wall, "
    << r.rebuilds << " neighbour rebuilds"
    << (r.interrupted ? " (INTERRUPTED)" : "");
  prog.log(m.str());
  return r;
}

double reference_slope(const stem::LabSetup& s) {
  return s.kind == stem::LabTest::bending ? stem::beam_slope(s.reference_modulus, s.bending.span, s.geometry.diameter)
                                          : 0.0;
}

std::string describe_rig(const stem::LabSetup& s) {
  std::ostringstream d;
  d.precision(4);
  d << stem::lab_test_info(s.kind).describe(s) << ", speed " << s.test.speed << " m/s";
  return d.str();
}

static void add_stamp(SummaryCsv& sum, const RunStamp& stamp) {
  sum.text("simulator", stamp.simulator);
  sum.text("inputs", stamp.inputs);
}

void print_lab(const stem::LabSetup& s, const stem::LabResult& r, const std::string& dir, const RunStamp* stamp) {
  std::printf("\n%s%s\n", describe_rig(s).c_str(),
              r.interrupted ? "\n  INTERRUPTED: partial results of an unfinished run" : "");
  std::printf("  bond disk: %s\n", s.bond.reading == stem::DiskReading::absolute_radius
                                       ? "absolute radius (bond.disk_radius)"
                                       : "scale x smaller particle radius (bond.disk_scale)");
  std::string sd = s.reference_peak_sd > 0 ? " +- " + std::to_string(s.reference_peak_sd).substr(0, 6) + " N" : "";
  std::printf("  peak force           %10.2f N      physical %.2f N%s   error %+.1f %%\n", r.curve.peak_force,
              s.reference_peak, sd.c_str(), sim::pct(r.curve.peak_force, s.reference_peak));
  const double ref_slope = reference_slope(s);
  if (ref_slope > 0)
    std::printf("  linear-phase slope   %10.2f N/mm   physical %.2f N/mm  error %+.1f %%   (fit %.0f-%.0f N, %d points, R^2 %.4f)\n",
                r.curve.slope * 1e-3, ref_slope * 1e-3, sim::pct(r.curve.slope, ref_slope), r.curve.fit_lo, r.curve.fit_hi,
                r.curve.fit_points, r.curve.slope_r2);
  else
    std::printf("  linear-phase slope   %10.2f N/mm   (physical slope not published; fit %.0f-%.0f N, %d points, R^2 %.4f)\n",
                r.curve.slope * 1e-3, r.curve.fit_lo, r.curve.fit_hi, r.curve.fit_points, r.curve.slope_r2);
  if (s.kind == stem::LabTest::bending)
    std::printf("  apparent modulus     %10.3e Pa     physical %.3e Pa  error %+.1f %%   (y = F S^3 / (48 E J))\n",
                r.modulus, s.reference_modulus, sim::pct(r.modulus, s.reference_modulus));
  std::printf("  displacement at peak %10.3f mm;  fractured: %s;  bonds %d -> %d (%lld broken)\n",
              r.curve.disp_at_peak * 1e3, r.fractured ? "yes" : "NO (stopped at max_displacement)",
              r.specimen.bonds, r.bonds_intact_end, static_cast<long long>(r.breaks));
  std::printf("  equilibrium check    load cell vs the other fixtures - weight over the linear window: rms %.2f %% of the force\n",
              100 * r.equilibrium_error);
  std::printf("  run: %d spheres, %lld steps of %.3g s (%s), %.2f ms simulated, %.1f s wall\n", r.specimen.particles,
              static_cast<long long>(r.steps), r.dt, r.time_step.limited_by, r.sim_time * 1e3, r.wall_seconds);
  std::printf("outputs in %s/: run.h5, run.xdmf (ParaView), curve.csv, summary.csv, run.log\n", dir.c_str());
  SummaryCsv sum;
  sum.text("test", stem::lab_test_name(s.kind));
  sum.text("status", r.interrupted ? "interrupted" : "complete");
  sum.value("peak_force", r.curve.peak_force, "N", s.reference_peak, sim::pct(r.curve.peak_force, s.reference_peak));
  if (ref_slope > 0)
    sum.value("linear_slope", r.curve.slope * 1e-3, "N/mm", ref_slope * 1e-3, sim::pct(r.curve.slope, ref_slope));
  else
    sum.value("linear_slope", r.curve.slope * 1e-3, "N/mm");
  if (s.kind == stem::LabTest::bending)
    sum.value("apparent_modulus", r.modulus, "Pa", s.reference_modulus, sim::pct(r.modulus, s.reference_modulus));
  sum.value("displacement_at_peak", r.curve.disp_at_peak, "m");
  sum.count("fractured", r.fractured ? 1 : 0);
  sum.count("broken_bonds", r.breaks);
  sum.value("wall_time", r.wall_seconds, "s");
  if (stamp) add_stamp(sum, *stamp);
  sum.write(dir + "/summary.csv");
}

void install_signal_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

namespace {

// A cutting scenario on the bench: the stem fed into the spinning cutter (docs/machine.md).
int run_cutting_scenario(scenario::ScenarioReader& reader, const RunArgs& a, const std::string& name) {
  machine::CuttingSetup setup = scenario::read_cutting_setup(reader);
  const double reference = reader.quantity("reference.peak_force", sim::Dim::force, 0.0, scenario::Range::non_negative());
  reader.check_all_used();
  const RunStamp stamp = stamp_of(reader);
  if (a.rate_check) throw sim::UserError(a.file + ": --rate-check is for the lab tests, not for a cutting run");
  if (a.threads > 0) setup.solver.threads = a.threads;
  machine::check_cutting_setup(setup);  // before any output exists
  const std::string dir = a.out.empty() ? "out/" + name : a.out;
  std::filesystem::create_directories(dir);
  const auto t0 = std::chrono::steady_clock::now();
  std::printf("[%s] cutting: stem %.2f mm x %.1f mm, cutter %s face to the stubble, %.0f rpm, feed %.3g m/s, "
              "radial angle %.2f deg, tilt %.2f deg\n",
              name.c_str(), setup.geometry.diameter * 1e3, setup.geometry.length * 1e3,
              setup.flat_face_to_stubble ? "flat" : "bevelled", setup.cutter_speed, setup.bench.feed_speed,
              setup.radial_angle * 180 / sim::kPi, setup.tilt * 180 / sim::kPi);
  std::fflush(stdout);
  install_signal_handlers();
  sim::H5Output h5(dir + "/run.h5", machine::cutting_curve_columns());
  h5.set_attribute("scenario", reader.text());
  machine::CuttingHooks hooks;
  hooks.out = &h5;
  hooks.interrupt = &g_interrupt;
  double next_print = 0;
  hooks.on_note = [&](const std::string& note) { std::printf("[%s] %s\n", name.c_str(), note.c_str()); };
  hooks.on_sample = [&](const machine::CuttingSample& c) {
    if (c.time < next_print) return;
    next_print = c.time + 1e-3;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[%s] t = %.2f ms  travel %.3f mm  sensor %.2f N  on cutter %.2f N  clamp %.2f N  cutter %.1f rpm  bonds %ld  "
                "elapsed %.0f s\n",
                name.c_str(), c.time * 1e3, c.travel * 1e3, c.sensor_force, c.force_on_cutter, c.clamp_force, c.cutter_rpm,
                c.intact_bonds, el);
    std::fflush(stdout);
  };
  const machine::CuttingResult r = machine::run_cutting(setup, hooks);
  h5.finish(r.interrupted ? "interrupted" : "complete");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<std::vector<double>> rows;
  for (const auto& c : r.samples) rows.push_back(machine::cutting_curve_row(c));
  sim::write_curve_csv(dir + "/curve.csv", "cutting run " + name, r.interrupted, machine::cutting_curve_columns(), rows);
  const double rs = 0.5 * setup.geometry.diameter;
  const double tau = r.peak_force / (sim::kPi * rs * rs);
  std::printf("[%s] peak cutting force (sensor) %.2f N at %.3f mm travel; tau = F/(pi r^2) = %.3f MPa",
              name.c_str(), r.peak_force, r.travel_at_peak * 1e3, tau * 1e-6);
  if (reference > 0) std::printf("; physical %.2f N, error %+.1f %%", reference, 100 * (r.peak_force - reference) / reference);
  std::printf("\n[%s] peak stem-on-clamp force %.2f N (DEM, averaged over a Bullet step)", name.c_str(), r.peak_clamp_force);
  if (r.first_contact_time >= 0) std::printf("; first contact at %.3f ms", r.first_contact_time * 1e3);
  if (r.separation_time >= 0)
    std::printf("; full separation at %.3f ms (travel %.3f mm), %.1f s wall after first contact", r.separation_time * 1e3,
                r.travel_at_separation * 1e3, r.wall_to_separation);
  else
    std::printf("; NOT separated: the free end is still bonded to the stubble");
  std::printf("\n[%s] %d spheres, %ld of %ld bonds broken, slowest cutter %.2f rpm; DEM dt %.3g s x %d sub-steps per "
              "Bullet step %.3g s; %ld DEM steps, %ld neighbour rebuilds; %.1f s wall\n",
              name.c_str(), r.particles, r.broken_bonds, r.initial_bonds, r.min_cutter_rpm, r.dem_dt, r.substeps,
              setup.bench.step, r.dem_steps, r.rebuilds, wall);
  std::printf("[%s] at the blade: %ld of %ld broken bonds (%.1f %%) within %.3g mm of the blade's faces\n", name.c_str(),
              r.breaks_at_blade, r.broken_bonds, r.broken_bonds ? 100.0 * r.breaks_at_blade / r.broken_bonds : 0.0,
              machine::kAtBladeMargin * 1e3);
  if (std::isfinite(r.break_depth_below_tip_p90))
    std::printf("[%s] 90 %% of the broken bonds within %.3f mm below the edge's tip (toward the stubble; the tip %+.3f mm "
                "from the blade's mid-plane)\n",
                name.c_str(), r.break_depth_below_tip_p90 * 1e3, r.edge_tip_height * 1e3);
  if (r.separation_time < 0) {
    std::printf("[%s] faces: not measured (the free end has not parted from the stubble)\n", name.c_str());
  } else {
    for (const auto* f : {&r.stubble_face, &r.free_face})
      std::printf("[%s] %s face: %d columns, Rq %.3f mm, peak-to-valley %.3f mm, mean height %+.3f mm from the cut "
                  "plane, %d broken bonds at mean depth %.3f mm (max %.3f mm), torn %.0f %%\n",
                  name.c_str(), f->side < 0 ? "stubble" : "free-end", f->columns, f->rq * 1e3, f->peak_to_valley * 1e3,
                  f->mean_height * 1e3, f->broken_bonds, f->damage_mean * 1e3, f->damage_max * 1e3, 100 * f->torn_fraction);
  }
  std::printf("[%s] the clamp holds %d spheres (%s%s, %s)\n", name.c_str(), r.clamped,
              setup.clamp_surface_only ? "the outer ring only" : "all of the stubble end",
              setup.top_clamp_length > 0 ? (" and of the free end's last " + sim::fmt("%.3g", setup.top_clamp_length * 1e3) + " mm").c_str() : "",
              setup.clamp_stiffness > 0 ? ("compliant, " + sim::fmt("%.3g", setup.clamp_stiffness) + " N/m per sphere of the stem's " +
                                            sim::fmt("%.3g", setup.geometry.particle_radius * 1e3) + " mm radius, a smaller one's by its held volume").c_str() : "rigid");
  std::printf("[%s] bodies: cutter %.3f kg, %.4f kg m^2%s; carriage %.3f kg%s; motor rotor %.4f kg m^2\n", name.c_str(),
              r.cutter_mass, r.cutter_inertia,
              setup.cutter_mass_given || setup.cutter_inertia_given ? " (scenario)" : " (cutter mesh and driven pulley at the steel's density)",
              r.carriage_mass, setup.carriage_mass_given ? " (scenario)" : setup.parts.empty() ? " (default)" : " (carriage and clamp meshes)",
              r.rotor_inertia);
  std::printf("[%s] sphere centres inside the cutter at the end: %d%s\n", name.c_str(), r.particles_inside_cutter,
              r.particles_inside_cutter ? " (WARNING: the contact let spheres through the blade)" : "");
  SummaryCsv sum;
  sum.text("status", r.interrupted ? "interrupted" : "complete");
  sum.value("peak_force", r.peak_force, "N");
  sum.value("travel_at_peak", r.travel_at_peak, "m");
  sum.value("shear_stress", tau, "Pa");
  sum.count("broken_bonds", r.broken_bonds);
  sum.count("breaks_at_blade", r.breaks_at_blade);
  sum.value("breaks_at_blade_fraction", r.broken_bonds ? static_cast<double>(r.breaks_at_blade) / r.broken_bonds : NAN, "-");
  sum.value("break_depth_below_tip_p90", r.break_depth_below_tip_p90, "m");
  sum.value("min_cutter_speed", r.min_cutter_rpm, "rpm");
  sum.value("peak_clamp_force", r.peak_clamp_force, "N");
  sum.value("first_contact_time", r.first_contact_time, "s");
  sum.value("separation_time", r.separation_time, "s");
  sum.value("travel_at_separation", r.travel_at_separation, "m");
  sum.value("wall_contact_to_separation", r.wall_to_separation, "s");
  sum.count("particles_inside_cutter", r.particles_inside_cutter);
  sum.value("dem_time_step", r.dem_dt, "s");
  sum.count("dem_steps", r.dem_steps);
  sum.count("dem_steps_coasted", r.dem_steps_coasted);
  sum.count("mass_scaled_join_spheres", r.selective_scaling.scaled);
  sum.value("join_added_mass_fraction", r.selective_scaling.total_mass > 0 ? r.selective_scaling.added_mass / r.selective_scaling.total_mass : 0.0, "-");
  for (const auto* f : {&r.stubble_face, &r.free_face}) {
    const std::string k = f->side < 0 ? "stubble_" : "free_";
    sum.value(k + "rq", f->rq, "m");
    sum.value(k + "peak_to_valley", f->peak_to_valley, "m");
    sum.value(k + "mean_height", f->mean_height, "m");
    sum.value(k + "damage_mean", f->damage_mean, "m");
    sum.value(k + "damage_max", f->damage_max, "m");
    sum.count(k + "broken_bonds", f->broken_bonds);
    sum.value(k + "torn_fraction", f->torn_fraction, "-");
  }
  sum.value("wall_time", wall, "s");
  add_stamp(sum, stamp);
  sum.write(dir + "/summary.csv");
  std::printf("outputs in %s/: run.h5, run.xdmf (ParaView: stem, bonds, cutter), curve.csv, summary.csv\n", dir.c_str());
  return 0;
}

}  // namespace

int run_scenario(const RunArgs& a) {
  scenario::ScenarioReader reader(a.file);
  if (!a.parameters.empty()) reader.overlay_parameters(a.parameters);
  for (const auto& kv : a.set) reader.set(kv);  // after the parameter file: a --set refines it
  const std::string name = reader.string("run.name", std::string("run"));
  if (reader.has("run.test") && reader.string("run.test", std::nullopt) == "cutting")
    return run_cutting_scenario(reader, a, name);
  stem::LabSetup setup = scenario::read_lab_setup(reader);
  reader.check_all_used();
  if (a.threads > 0) setup.solver.threads = a.threads;
  const std::string dir = a.out.empty() ? "out/" + name : a.out;
  install_signal_handlers();
  if (!a.rate_check) {
    auto r = run_lab_once(setup, dir, name, reader.text());
    const RunStamp stamp = stamp_of(reader);
    print_lab(setup, r, dir, &stamp);
    return r.interrupted ? 130 : 0;
  }
  // Quasi-static check: the same scenario at half the loading speed (and twice the ramp time,
  // so the start is just as gentle) must give a peak within 2 %. A density-scaled run
  // (solver.mass_scaling > 1) must also give the true-inertia run's peak within 1 %.
  auto full = run_lab_once(setup, dir + "/speed_full", name + " v", reader.text());
  stem::LabSetup half = setup;
  half.test.speed *= 0.5;
  half.test.ramp_time *= 2.0;
  auto slow = run_lab_once(half, dir + "/speed_half", name + " v/2", reader.text());
  const double d = sim::pct(slow.curve.peak_force, full.curve.peak_force);
  const double ds = sim::pct(slow.curve.slope, full.curve.slope);
  const bool scaled = setup.solver.mass_scaling != 1;
  stem::LabResult unscaled;
  if (scaled) {
    stem::LabSetup truth = setup;
    truth.solver.mass_scaling = 1;
    unscaled = run_lab_once(truth, dir + "/unscaled", name + " m x1", reader.text());
  }
  auto line = [](const char* what, double speed, const stem::LabResult& r) {
    std::printf("  %-22s speed %.4g m/s: peak %.2f N at %.3f mm, slope %.2f N/mm, time step %.4g s, %.1f s wall\n",
                what, speed, r.curve.peak_force, r.curve.disp_at_peak * 1e3, r.curve.slope * 1e-3, r.dt,
                r.wall_seconds);
  };
  std::printf("\nrate check (%s, %s)\n", a.file.c_str(), stem::lab_test_name(setup.kind));
  char what[64];
  std::snprintf(what, sizeof what, "mass x %.4g:", setup.solver.mass_scaling);
  line(what, setup.test.speed, full);
  line(what, half.test.speed, slow);
  const bool slow_ok = std::abs(d) < 2.0;
  std::printf("  peak difference at half speed %+.2f %% (limit 2 %%), slope difference %+.2f %%: %s\n", d, ds,
              slow_ok ? "QUASI-STATIC" : "NOT quasi-static: lower test.speed");
  bool scaled_ok = true;
  if (scaled) {
    line("true inertia (mass x 1):", setup.test.speed, unscaled);
    const double du = sim::pct(full.curve.peak_force, unscaled.curve.peak_force);
    const double dsu = sim::pct(full.curve.slope, unscaled.curve.slope);
    scaled_ok = std::abs(du) < 1.0;
    std::printf("  density-scaled against true inertia: peak %+.2f %% (limit 1 %%), slope %+.2f %%, wall %.1f s vs %.1f s: %s\n",
                du, dsu, full.wall_seconds, unscaled.wall_seconds,
                scaled_ok ? "SCALING HARMLESS" : "scaling changes the result: lower solver.mass_scaling");
  }
  std::printf("outputs in %s/speed_full/ and %s/speed_half/%s\n", dir.c_str(), dir.c_str(),
              scaled ? (" and " + dir + "/unscaled/").c_str() : "");
  return slow_ok && scaled_ok ? 0 : 1;
}

}  // namespace studies
