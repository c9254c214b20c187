// stemcut validate: the four lab tests with one parameter set, against the physical specimens
// (docs/validation.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "studies/result_files.hpp"
#include "sim/format.hpp"
#include "studies/studies.hpp"
#include "studies/plot_script.hpp"
#include "studies/lab_run.hpp"
#include "stem/lab_registry.hpp"
#include "scenario/lab_scenario.hpp"
#include "scenario/physical_tests.hpp"
#include "calibration/sample_correlation.hpp"
#include "stem/lab_registry.hpp"

namespace studies {

namespace {

struct SpecimenRun {
  int number = 0;
  double diameter = 0, physical = 0;  // m, N
  double force_scale = 1;             // simulated force x this = the force of the real specimen
  stem::LabResult result;
  double peak() const { return force_scale * result.curve.peak_force; }
};

struct TestRow {
  std::string scenario, name;
  std::string text;  // the scenario (and parameter file) text, for the run files' provenance
  stem::LabSetup setup;
  scenario::Stats physical;               // N
  stem::LabResult nominal;
  std::vector<SpecimenRun> specimens;
};

// table7's tension lengths (about 100 mm) are read as the specimens' overall lengths; the
// model's neck length is scaled by length / this (docs/validation.md).
constexpr double kNominalTensionLength = 100e-3;  // m

std::string signed_pct(double v) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, "%+.1f %%", v);
  return b;
}

}  // namespace

int validate(const ValidateArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> labels;
  for (const auto& t : stem::lab_tests()) labels.push_back(t.label);
  for (const auto& o : a.only)
    if (std::find(labels.begin(), labels.end(), o) == labels.end()) {
      std::string list;
      for (const auto& l : labels) list += (list.empty() ? "" : ", ") + l;
      throw sim::UserError("validate --only: '" + o + "' is not a lab test (" + list + ")");
    }
  const std::string reference = validation_reference(a.scenarios, a.reference);
  const auto rows7 = scenario::read_table7(reference);
  std::vector<TestRow> tests;
  std::vector<RunStamp> stamps;  // what is validated: the stamp this validation writes (run_stamp.hpp)
  // Read and check every scenario before the first run: a typo must not cost minutes.
  for (const auto& f : validation_scenario_files(a.scenarios, a.only)) {
    TestRow t;
    t.scenario = f;
    scenario::ScenarioReader r(t.scenario);
    if (!a.parameters.empty()) r.overlay_parameters(a.parameters);
    t.name = r.string("run.name", std::string("run"));
    t.setup = scenario::read_lab_setup(r);
    r.check_all_used();
    t.text = r.text();
    stamps.push_back(stamp_of(r));
    if (a.threads > 0) t.setup.solver.threads = a.threads;
    const auto it7 = rows7.find(stem::lab_test_name(t.setup.kind));
    const std::vector<scenario::PhysicalPoint> col = it7 == rows7.end() ? std::vector<scenario::PhysicalPoint>{} : it7->second;
    if (col.empty()) {
      t.physical = {t.setup.reference_peak, t.setup.reference_peak_sd, 0};  // bending: the paper's mean only
    } else {
      std::vector<double> f7;
      for (const auto& p : col) f7.push_back(p.force);
      t.physical = scenario::stats(f7);
    }
    tests.push_back(std::move(t));
  }
  std::filesystem::create_directories(a.out);
  // Files of an earlier validation in this folder must not pass for this one's.
  for (const char* stale : {"validation.md", "validation.csv", "specimens.csv", "distribution.csv", "validated_parameters.toml",
                            "validated_stamp.txt"})
    std::filesystem::remove(std::filesystem::path(a.out) / stale);
  for (const auto& t : tests) std::filesystem::remove(std::filesystem::path(a.out) / (t.name + ".png"));
  install_signal_handlers();
  for (auto& t : tests) {
    t.nominal = run_lab_once(t.setup, a.out + "/" + t.name + "/nominal", t.name, t.text);
    print_lab(t.setup, t.nominal, a.out + "/" + t.name + "/nominal");
    if (t.nominal.interrupted) return 130;
    if (!a.per_specimen) continue;
    const auto it7 = rows7.find(stem::lab_test_name(t.setup.kind));
    if (it7 == rows7.end()) continue;
    for (const auto& phys : it7->second) {
      const double d = phys.diameter;
      SpecimenRun sr;
      sr.number = static_cast<int>(t.specimens.size()) + 1;
      sr.diameter = d;
      sr.physical = phys.force;
      stem::LabSetup s = t.setup;
      // each specimen is another piece of wood: its own draw of the strength scatter
      s.bond.scatter_seed = t.setup.bond.scatter_seed + static_cast<std::uint64_t>(sr.number);
      if (s.kind == stem::LabTest::tension) {
        // The whole dog-bone scales with its neck (fillet, shoulders, grips; the lattice pitch
        // follows the neck by construction): the lattice is exactly similar, so its steps at
        // the fillets, where it breaks, sit at the same place in every specimen.
        auto& g = s.dogbone;
        const double k = d / g.neck_diameter;
        g.neck_diameter = d;
        g.neck_length *= k;
        g.fillet_radius *= k;
        g.shoulder_diameter *= k;
        g.shoulder_length *= k;
        s.tension.grip_length *= k;
        g.neck_length *= phys.length / kNominalTensionLength;  // and its own length
      } else {
        // The whole stem scales with the diameter, packing included (spheres, pitch, length):
        // an exactly similar lattice, so the same material at another size (the bond values
        // follow through bond.reference_particle_radius). A partly scaled packing would not do:
        // the bond set (pairs within the contact radius) would change with the diameter. The
        // compression segment is then k x 20 mm long, and as a prism between plates carries a
        // force in proportion to its length: its peak is reported for the real length (x 1/k).
        auto& g = s.geometry;
        const double k = d / g.diameter;
        g.diameter = d;
        g.length *= k;
        g.layer_pitch *= k;
        g.particle_radius *= k;
        if (s.kind == stem::LabTest::compression) sr.force_scale = 1.0 / k;
      }
      char dir[32];
      std::snprintf(dir, sizeof dir, "/specimen_%02d", sr.number);
      sr.result = run_lab_once(s, a.out + "/" + t.name + dir, t.name + dir, t.text);
      if (sr.result.interrupted) return 130;
      t.specimens.push_back(std::move(sr));
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // The tables.
  std::vector<ValidationRow> table;
  std::ostringstream md;
  md << "# stemcut validation: the four lab tests with one parameter set\n\n"
     << "Parameters: " << (a.parameters.empty() ? "each scenario's own (" + a.scenarios + "/*.toml)" : a.parameters)
     << ". Bond disk reading: "
     << (tests[0].setup.bond.reading == stem::DiskReading::absolute_radius ? "absolute radius" : "scale x smaller particle radius")
     << ". Physical values: table7 of Cao et al. 2024 (10 specimens; sample sd), bending from the paper's text "
        "(mean only).\n\n"
     << "| test | physical peak (N) | simulated peak (N) | error | simulated slope (N/mm) | slope error | "
        "displacement at peak (mm) | fractured | wall (s) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : tests) {
    const auto& r = t.nominal;
    const double ref_slope = reference_slope(t.setup);
    const double slope_err = ref_slope > 0 ? sim::pct(r.curve.slope, ref_slope) : NAN;
    const std::string phys = sim::fixed(t.physical.mean) + (t.physical.sd > 0 ? " +- " + sim::fixed(t.physical.sd) : " (sd n/a)");
    md << "| " << stem::lab_test_name(t.setup.kind) << " | " << phys << " | " << sim::fixed(r.curve.peak_force) << " | "
       << signed_pct(sim::pct(r.curve.peak_force, t.physical.mean)) << " | " << sim::fixed(r.curve.slope * 1e-3) << " | "
       << (ref_slope > 0 ? signed_pct(slope_err) : "n/a (physical slope not published)") << " | "
       << sim::fixed(r.curve.disp_at_peak * 1e3, 3) << " | " << (r.fractured ? "yes" : "no") << " | " << sim::fixed(r.wall_seconds, 1)
       << " |\n";
    table.push_back({stem::lab_test_name(t.setup.kind), t.physical.mean, t.physical.sd, r.curve.peak_force,
                     sim::pct(r.curve.peak_force, t.physical.mean), r.curve.slope * 1e-3, ref_slope > 0 ? ref_slope * 1e-3 : 0.0,
                     slope_err, r.curve.disp_at_peak * 1e3, r.fractured, r.wall_seconds, t.name + "/nominal"});
  }
  if (a.per_specimen) {
    std::ofstream sp(a.out + "/specimens.csv"), dist(a.out + "/distribution.csv");
    sp << "test,specimen,diameter_mm,physical_force_N,simulated_force_N,force_scale,fractured,run_dir\n";
    dist << "test,n,physical_mean_N,physical_sd_N,simulated_mean_N,simulated_sd_N,r_physical_diameter,"
            "r_simulated_diameter,r_physical_diameter2,r_simulated_diameter2\n";
    md << "\n## Specimen by specimen (each physical specimen's own measured diameter)\n\n"
       << "Diameter: the stem's (compression, shear) or the neck's (tension). Each specimen is the nominal model "
          "scaled to its diameter (packing included: the same material at another size; tension: the whole dog-bone "
          "scaled to its neck); compression peaks are "
          "given for the real 20 mm segment (x 1/k, the segment being k x 20 mm long). r: Pearson correlation of "
          "the peak force with the diameter and with its square.\n\n"
       << "| test | n | physical mean +- sd (N) | simulated mean +- sd (N) | r(D, F) physical | r(D, F) simulated | "
          "r(D^2, F) physical | r(D^2, F) simulated |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& t : tests) {
      if (t.specimens.empty()) continue;
      std::vector<double> d, d2, fp, fs;
      for (const auto& s : t.specimens) {
        d.push_back(s.diameter);
        d2.push_back(s.diameter * s.diameter);
        fp.push_back(s.physical);
        fs.push_back(s.peak());
        char dir[32];
        std::snprintf(dir, sizeof dir, "specimen_%02d", s.number);
        sp << stem::lab_test_name(t.setup.kind) << "," << s.number << "," << s.diameter * 1e3 << "," << s.physical << ","
           << s.peak() << "," << s.force_scale << "," << (s.result.fractured ? 1 : 0) << "," << t.name << "/" << dir << "\n";
      }
      const scenario::Stats P = scenario::stats(fp), S = scenario::stats(fs);
      const double rp = calibration::correlation(d, fp), rs = calibration::correlation(d, fs), rp2 = calibration::correlation(d2, fp), rs2 = calibration::correlation(d2, fs);
      md << "| " << stem::lab_test_name(t.setup.kind) << " | " << P.n << " | " << sim::fixed(P.mean) << " +- " << sim::fixed(P.sd)
         << " | " << sim::fixed(S.mean) << " +- " << sim::fixed(S.sd) << " | " << sim::fixed(rp, 3) << " | " << sim::fixed(rs, 3) << " | "
         << sim::fixed(rp2, 3) << " | " << sim::fixed(rs2, 3) << " |\n";
      dist << stem::lab_test_name(t.setup.kind) << "," << P.n << "," << P.mean << "," << P.sd << "," << S.mean << ","
           << S.sd << "," << rp << "," << rs << "," << rp2 << "," << rs2 << "\n";
    }
    md << "\nBending has no per-specimen data in the study (its specimens' diameters are not published); it runs "
          "on the nominal stem only.\n";
  }
  md << "\nTotal wall time: " << sim::fixed(wall, 1) << " s. Plots: ";
  for (const auto& t : tests) md << "[" << t.name << "](" << t.name << ".png) ";
  md << "\n";
  std::ofstream(a.out + "/validation.md") << md.str();
  write_validation_csv(a.out + "/validation.csv", table);  // last: its presence marks the validation whole
  // The stamp of what was validated (calibration_runs.hpp, validation_done): written by the run
  // itself, so that a validation run from a job list (GNU parallel, Slurm) counts as done too.
  if (!a.parameters.empty())
    std::filesystem::copy_file(a.parameters, a.out + "/validated_parameters.toml",
                               std::filesystem::copy_options::overwrite_existing);
  write_validation_stamp(a.out, validation_stamp(reference, stamps));
  std::printf("\n%s", md.str().c_str());
  std::printf("\nwrote %s/validation.md, validation.csv%s\n", a.out.c_str(),
              a.per_specimen ? ", specimens.csv, distribution.csv" : "");
  std::fflush(stdout);
  if (!a.plots) return 0;
  return draw_plots("plot_validation.py", "\"" + a.out + "\"", "the plots") ? 0 : 1;
}

}  // namespace studies
