// stemcut compare FILE: cutting runs side by side (docs/compare.md). Each case is the base
// cutting scenario with some keys set (as `stemcut run --set`); the cases run as independent
// processes (or go to a job list), and their results make one table, F-x overlays and
// metric-versus-angle plots, and a statement of whether the study's findings hold here.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "studies/calibration_runs.hpp"
#include "studies/studies.hpp"
#include "studies/plot_script.hpp"
#include "studies/result_files.hpp"
#include "studies/run_stamp.hpp"
#include "calibration/csv.hpp"
#include "calibration/findings.hpp"
#include "scenario/physical_tests.hpp"
#include "machine/cutting_run.hpp"

namespace studies {

namespace fs = std::filesystem;

namespace {

struct Case {
  std::string id, label, group;  // group: "edge", "radial_angle", "bevel_angle", or "case"
  double angle = 0;              // deg, for the sweeps
  int seed = 1;                  // bond.scatter_seed: the repeat's draw of the strength scatter
  std::vector<std::string> sets; // key=value
  std::string parameters_text;   // the parameter file laid over, as read (a changed file is run again)
  calibration::Job job;
  RunStamp stamp;                // what its run must have run to count as done
  std::string run_of;            // the case whose run this one is (the same scenario), or empty: its own
  std::map<std::string, std::string> summary;
  // from curve.csv
  double mean_force = 0, energy = 0;
  int sharp_drops = 0;
};


// The case's settings as given (its folder's case.txt: for the reader; whether its run is
// current goes by the run's stamp, studies/run_stamp.hpp).
std::string settings_of(const Case& c) {
  std::string s;
  for (const auto& kv : c.sets) s += kv + "\n";
  return s + c.parameters_text;
}

// Over the contact (sensor and clamp from curve.csv): the mean clamp force while the stem
// touches the cutter, the work of the clamp force over the travel, and the sharp drops (the
// clamp force falling by more than half its peak from one record to the next).
void read_curve(Case& c) {
  const calibration::CsvTable t = calibration::read_csv_table(c.job.dir + "/curve.csv");
  const auto& cols = machine::cutting_curve_columns();
  const std::vector<double> x = read_curve_column(t, sim::curve_column(cols, "travel"));
  const std::vector<double> F = read_curve_column(t, sim::curve_column(cols, "clamp_force"));
  double peak = 0, sum = 0;
  int n = 0;
  for (double v : F) peak = std::max(peak, v);
  for (size_t k = 0; k < F.size(); ++k) {
    if (F[k] > 0.02 * peak) { sum += F[k]; ++n; }
    if (k > 0) {
      c.energy += 0.5 * (F[k] + F[k - 1]) * (x[k] - x[k - 1]);
      if (F[k - 1] - F[k] > 0.5 * peak) ++c.sharp_drops;
    }
  }
  c.mean_force = n ? sum / n : 0;
}

bool complete(const Case& c) {
  const auto it = c.summary.find("status");
  return it != c.summary.end() && it->second == "complete";
}

double num(const Case& c, const std::string& k) {
  const auto it = c.summary.find(k);
  return it == c.summary.end() || it->second.empty() ? NAN : std::stod(it->second);
}

}  // namespace

int compare(const BatchArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  scenario::ScenarioReader r(a.file);
  const fs::path here = fs::path(a.file).parent_path();
  const std::string base = (here / r.string("compare.scenario", std::nullopt)).lexically_normal().string();
  if (!fs::is_regular_file(base)) r.fail("compare.scenario", base, "no such scenario file");
  const int file_jobs = r.integer("compare.jobs", 2, 1, 256);  // read even when --jobs overrides it (else "unknown key")
  const int jobs = a.jobs > 0 ? a.jobs : file_jobs;
  const int threads = r.integer("compare.threads_per_run", 1, 1, 256);
  std::vector<std::string> common;
  if (r.has("compare.set")) common = r.string_list("compare.set");
  // a parameter file laid over every case's scenario (as `stemcut run --parameters`)
  std::string parameters, parameters_text;
  if (r.has("compare.parameters")) {
    parameters = (here / r.string("compare.parameters", std::nullopt)).lexically_normal().string();
    if (!fs::is_regular_file(parameters)) r.fail("compare.parameters", parameters, "no such parameter file");
    std::ifstream f(parameters);
    std::stringstream ss;
    ss << f.rdbuf();
    parameters_text = "--parameters " + parameters + "\n" + ss.str();
  }
  // Repeats differ only in their draw of the strength scatter (bond.scatter_seed 1, 2, ...), so
  // they need scatter to differ at all.
  const int repeats = r.integer("compare.repeats", 1, 1, 20);
  long base_seed = 1;  // the scenario's own bond.scatter_seed (1 when it sets none): repeat k takes base_seed + k - 1
  if (repeats > 1) {
    scenario::ScenarioReader b(base);
    if (!parameters.empty()) b.overlay_parameters(parameters);
    for (const auto& kv : common) b.set(kv);
    if (b.has("bond.scatter_seed")) base_seed = b.integer("bond.scatter_seed", 1, 0, 2147483647);
    bool scatter = false;
    for (const char* t : {"xylem", "phloem", "pith"}) scatter = scatter || b.has(std::string("tissue.") + t + ".weibull_shape");
    if (!scatter)
      r.fail("compare.repeats", std::to_string(repeats),
             "repeats differ only in bond.scatter_seed, and " + base +
                 " (with compare.parameters and compare.set) has no strength scatter ([tissue.<name>] weibull_shape): they would be one run " +
                 std::to_string(repeats) + " times");
  }
  std::vector<Case> cases;
  int labels = 0;
  auto add = [&](const std::string& group, const std::string& label, double angle, std::vector<std::string> sets) {
    ++labels;
    for (int k = 1; k <= repeats; ++k) {
      Case c;
      char id[24];
      std::snprintf(id, sizeof id, "%02d_", labels);
      c.id = id + label + (k > 1 ? "_seed" + std::to_string(k) : "");
      c.label = label;
      c.group = group;
      c.angle = angle;
      c.seed = static_cast<int>(base_seed + k - 1);
      c.parameters_text = parameters_text;
      c.sets = common;
      c.sets.insert(c.sets.end(), sets.begin(), sets.end());
      // the first repeat is the run without repeats (the scenario's own seed)
      if (k > 1) c.sets.push_back("bond.scatter_seed=" + std::to_string(c.seed));
      cases.push_back(c);
    }
  };
  // the edge comparison: the flat face, then the bevel, toward the stubble
  add("edge", "flat_to_stubble", 0, {"cutter.face_to_stubble=\"flat\""});
  add("edge", "bevel_to_stubble", 0, {"cutter.face_to_stubble=\"bevel\""});
  if (r.has("compare.radial_angles_deg"))
    for (double d : r.number_list("compare.radial_angles_deg"))
      add("radial_angle", "radial_" + sim::fmt("%g", d) + "deg", d, {"cutting.radial_angle=\"" + sim::fmt("%g", d) + " deg\""});
  if (r.has("compare.bevel_meshes")) {
    const auto meshes = r.string_list("compare.bevel_meshes");
    const auto angles = r.number_list("compare.bevel_angles_deg");
    if (angles.size() != meshes.size()) r.fail("compare.bevel_angles_deg", "", "needs one angle per file of compare.bevel_meshes");
    for (size_t k = 0; k < meshes.size(); ++k) {
      // a path relative to this file, written relative to the base scenario's folder
      const fs::path m = fs::relative((here / meshes[k]).lexically_normal(), fs::path(base).parent_path());
      if (!fs::is_regular_file(here / meshes[k])) r.fail("compare.bevel_meshes", meshes[k], "no such mesh file");
      add("bevel_angle", "bevel_" + sim::fmt("%g", angles[k]) + "deg", angles[k], {"cutter.mesh=\"" + m.string() + "\""});
    }
  }
  r.check_all_used();
  // A case whose scenario, with everything laid over and set, is that of an earlier case is that
  // case's run, not a second one (the radial sweep's 0 degrees and the bevel sweep's default mesh
  // are the edge comparison's flat case): it is simulated once and counted once in the findings.
  {
    std::vector<std::pair<const Case*, scenario::ScenarioReader>> distinct;
    for (auto& c : cases) {
      scenario::ScenarioReader doc(base);
      if (!parameters.empty()) doc.overlay_parameters(parameters);
      for (const auto& kv : c.sets) doc.set(kv);
      for (const auto& [earlier, d] : distinct)
        if (d.same_document(doc)) { c.run_of = earlier->id; break; }
      if (c.run_of.empty()) distinct.emplace_back(&c, std::move(doc));
    }
  }
  const std::string dir = a.out.empty() ? "out/compare" : a.out;
  fs::create_directories(dir);
  std::vector<calibration::Job> js;
  for (auto& c : cases) {
    c.job.id = c.id;
    c.job.dir = dir + "/" + (c.run_of.empty() ? c.id : c.run_of);
    if (!c.run_of.empty()) continue;
    fs::create_directories(c.job.dir);
    c.job.argv = {self_exe(), "run", base, "--out", c.job.dir, "--threads", std::to_string(threads)};
    if (!parameters.empty()) {
      c.job.argv.push_back("--parameters");
      c.job.argv.push_back(parameters);
    }
    for (const auto& kv : c.sets) {
      c.job.argv.push_back("--set");
      c.job.argv.push_back(kv);
    }
    js.push_back(c.job);
  }
  const size_t shared = cases.size() - js.size();
  std::printf("compare: %zu cases, %zu cutting runs of %s (%zu case(s) the run of an earlier one), %d at a time, %d thread(s) each\n",
              cases.size(), js.size(), base.c_str(), shared, jobs, threads);
  std::fflush(stdout);
  // A run is done when its summary is complete and its stamp is what the case's run would write
  // today (the same simulator, scenario as resolved, meshes); else it is run again, its old
  // summary gone first, so that one killed or failed part way is never taken for done.
  for (auto& c : cases)
    if (c.run_of.empty()) {
      c.stamp = expected_run_stamp(base, parameters, c.sets);
      std::ofstream(c.job.dir + "/case.txt") << settings_of(c);
    }
  auto done = [&](const calibration::Job& j) {
    for (const auto& c : cases)
      if (c.id == j.id) return resume_run(c.id, c.job.dir, c.stamp, {"case.txt"});
    return false;
  };
  if (!execute_jobs(js, done, jobs, a.job_list, "compare", "cutting runs", "compare")) return 0;
  int failed = 0;
  for (auto& c : cases) {
    c.summary = read_summary_csv(c.job.dir);
    if (!complete(c)) { ++failed; continue; }
    read_curve(c);
  }

  // the table
  const std::vector<std::pair<std::string, std::string>> cols = {
      {"peak_force", "peak cutting force, sensor (N)"}, {"peak_clamp_force", "peak stem-on-clamp force (N)"},
      {"mean_force", "mean clamp force in contact (N)"}, {"energy", "cutting energy, clamp force x travel (mJ)"},
      {"speed_drop", "cutter speed drop (rpm)"},           {"sharp_drops", "sharp drops"},
      {"breaks_at_blade_fraction", "broken bonds within 1 mm of the blade's faces (%)"},
      {"break_depth_below_tip_p90", "depth below the edge's tip holding 90 % of the broken bonds (mm)"},
      {"travel_at_separation", "travel at the free end's separation (mm; -: not separated)"},
      {"stubble_mean_height", "stubble face height from the cut plane (mm)"},
      {"stubble_rq", "stubble Rq (mm)"},                  {"stubble_peak_to_valley", "stubble peak-to-valley (mm)"},
      {"stubble_damage_mean", "stubble damage depth, mean (mm)"}, {"stubble_damage_max", "stubble damage depth, max (mm)"},
      {"stubble_broken_bonds", "stubble broken bonds"},   {"stubble_torn_fraction", "stubble torn (%)"},
      {"free_mean_height", "free-end face height from the cut plane (mm)"},
      {"free_rq", "free-end Rq (mm)"},                    {"free_peak_to_valley", "free-end peak-to-valley (mm)"},
      {"free_damage_mean", "free-end damage depth, mean (mm)"}, {"free_damage_max", "free-end damage depth, max (mm)"},
      {"free_broken_bonds", "free-end broken bonds"},     {"free_torn_fraction", "free-end torn (%)"}};
  auto value = [&](const Case& c, const std::string& k) -> double {
    if (k == "mean_force") return c.mean_force;
    if (k == "energy") return c.energy * 1e3;
    if (k == "sharp_drops") return c.sharp_drops;
    if (k == "speed_drop") return 600.0 - num(c, "min_cutter_speed");
    const double v = num(c, k);
    if (k.find("torn") != std::string::npos || k == "breaks_at_blade_fraction") return 100 * v;
    if (k == "travel_at_separation") return v < 0 ? NAN : 1e3 * v;
    if (k == "break_depth_below_tip_p90") return 1e3 * v;  // NaN in a summary from before it was counted
    if (k.find("rq") != std::string::npos || k.find("peak_to_valley") != std::string::npos || k.find("damage") != std::string::npos ||
        k.find("height") != std::string::npos)
      return std::abs(v) < 1e-12 ? 0.0 : 1e3 * v;  // (a flat face's Rq is 0, not round-off)
    return v;
  };
  std::ofstream csv(dir + "/compare.csv");
  csv << "case,group,angle_deg,status";
  for (const auto& [k, name] : cols) csv << "," << k;
  csv << ",run,seed\n";
  for (const auto& c : cases) {
    const bool ok = complete(c);
    csv << c.id << "," << c.group << "," << c.angle << "," << (ok ? "complete" : "failed: " + c.job.dir + "/job.log");
    for (const auto& [k, name] : cols) csv << "," << (ok ? sim::fmt("%.6g", value(c, k)) : "");
    csv << "," << (c.run_of.empty() ? c.id : c.run_of) << "," << c.seed << "\n";
  }
  csv.close();
  // The table: one column per case, its repeats as mean +- sd (n).
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Case*>> by_label;
  for (const auto& c : cases) {
    if (!by_label.count(c.label)) order.push_back(c.label);
    by_label[c.label].push_back(&c);
  }
  std::ostringstream md;
  md << "# stemcut compare\n\nFile: " << a.file << "; base scenario: " << base << "; " << cases.size() << " cases, "
     << js.size() << " runs (" << failed << " case(s) failed)" << (repeats > 1 ? ", " + std::to_string(repeats) + " repeats of each case (bond.scatter_seed " +
                                                   std::to_string(base_seed) + " to " + std::to_string(base_seed + repeats - 1) +
                                                   "), shown as mean +- sd (n complete)"
                                             : std::string())
     << ".\nForces: the sensor's (the rig's record) and the stem's on the clamp (DEM); energy: the clamp "
     << "force's work over the travel; sharp drops: the clamp force falling by more than half its peak within 0.1 ms; "
     << "faces: docs/section_quality.md.\n\n| quantity |";
  for (const auto& l : order) md << " " << l << " |";
  md << "\n|---|";
  for (size_t k = 0; k < order.size(); ++k) md << "---|";
  md << "\n";
  for (const auto& [k, name] : cols) {
    md << "| " << name << " |";
    for (const auto& l : order) {
      std::vector<double> v;
      bool any = false;
      for (const Case* c : by_label[l])
        if (complete(*c)) {
          any = true;
          const double x = value(*c, k);
          if (!std::isnan(x)) v.push_back(x);  // not separated, or a summary from before the quantity existed
        }
      if (v.empty()) {
        md << (any ? " - |" : " failed |");
        continue;
      }
      const scenario::Stats st = scenario::stats(v);
      md << " " << sim::fmt("%.3g", st.mean);
      if (repeats > 1) md << " +- " << sim::fmt("%.2g", st.sd) << " (" << st.n << ")";
      md << " |";
    }
    md << "\n";
  }

  std::string shared_runs;
  for (const auto& c : cases)
    if (!c.run_of.empty()) shared_runs += (shared_runs.empty() ? "" : ", ") + c.id + " is " + c.run_of;
  if (!shared_runs.empty())
    md << "\nThe same scenario, run once: " << shared_runs << " (compare.csv's `run` column).\n";
  // the study's findings, tested: each on every complete repeat of its cases
  md << "\n## Do the study's findings hold here?\n\n";
  // A run tests an edge when the stem was severed at the blade: most of its broken bonds lie
  // within 1 mm of the blade's faces (summary.csv breaks_at_blade_fraction); otherwise it broke
  // somewhere else (e.g. at the jaws), and comparing its faces would not test the edge. A run
  // from before that count existed falls back on its stubble face: most of it within one column
  // of the blade's face (torn < 50 %), a test that tightens with the column (a refined band's
  // 0.46 mm columns call a face torn that the coarse stem's 1 mm ones would not).
  // A stubble face torn whole (100 %: no column of it within one column of the blade's face) did
  // not part at the blade anywhere, however many of the breaks lie there: the blade cut part of
  // the section and the rest failed elsewhere, e.g. at the jaws' edge (2026-12-25, a bevel run
  // with 66 % of its breaks at the blade and its stubble face 9.81 mm below the cut plane, at the
  // jaws: docs/compare.md, "The band into the jaws"). A run whose free end never came off was not
  // severed at all (2026-12-25, bevel runs on compliant pads: 66-68 % of the breaks at the blade,
  // the stubble torn inside the jaws); it has no faces, and leaving it out of a finding silently
  // would test the finding on the repeats that did part.
  auto separated = [&](const Case& c) { return !(num(c, "travel_at_separation") < 0); };  // NaN: a summary from before it
  auto at_blade = [&](const Case& c) {
    const double f = value(c, "breaks_at_blade_fraction");
    const double torn = value(c, "stubble_torn_fraction");
    return separated(c) && (std::isnan(f) ? torn < 50 : f > 50 && !(torn >= 100));
  };
  auto where = [&](const Case& c) {
    const double f = value(c, "breaks_at_blade_fraction");  // NaN in a summary from before the count
    return c.id + " (" + (std::isnan(f) ? std::string() : sim::fmt("%.0f", f) + " % of the breaks at the blade; ") +
           (separated(c) ? "stubble face " + sim::fmt("%+.2f", value(c, "stubble_mean_height")) + " mm from the cut plane, torn " +
                               sim::fmt("%.0f", value(c, "stubble_torn_fraction")) + " %)"
                         : std::string("the free end not separated)"));
  };
  auto verdict = [](const calibration::FindingTest& t) { return std::string(calibration::verdict_name(t.verdict)); };
  std::vector<double> rq_flat, rq_bevel;
  std::string off_blade;
  for (const auto& c : cases) {
    if (!complete(c) || c.group != "edge") continue;
    const double rq = value(c, "stubble_rq");  // NaN: the stem did not part, it has no face
    if (!std::isnan(rq)) (c.label == "flat_to_stubble" ? rq_flat : rq_bevel).push_back(rq);
    if (!at_blade(c)) off_blade += (off_blade.empty() ? "" : "; ") + where(c);
  }
  auto listed = [](const std::vector<double>& v) {
    std::string s;
    for (double x : v) s += (s.empty() ? "" : ", ") + sim::fmt("%.3f", x);
    return s;
  };
  if (!rq_flat.empty() && !rq_bevel.empty()) {
    const auto t = calibration::claim_less(rq_flat, rq_bevel);
    md << "- The flat side leaves a smoother stubble than the bevel: **"
       << (off_blade.empty() ? verdict(t) : std::string("not testable here")) << "**. ";
    if (!off_blade.empty()) md << "The stem did not break at the blade in " << off_blade << ". ";
    md << "Stubble Rq " << listed(rq_flat) << " mm with the flat face toward the stubble, " << listed(rq_bevel)
       << " mm with the bevel; " << t.why << ".\n";
  } else {
    md << "- The flat side leaves a smoother stubble than the bevel: **not tested**: it needs a complete run with a stubble "
       << "face of each (flat " << rq_flat.size() << ", bevel " << rq_bevel.size() << ").\n";
  }
  std::vector<double> ang, dmg;
  std::string elsewhere;
  for (const auto& c : cases) {
    if (c.group != "radial_angle" || !complete(c)) continue;
    if (!at_blade(c)) elsewhere += (elsewhere.empty() ? "" : ", ") + c.id;
    if (std::isnan(value(c, "stubble_damage_mean"))) continue;  // not separated: no face
    ang.push_back(c.angle);
    dmg.push_back(value(c, "stubble_damage_mean"));
  }
  if (ang.size() >= 2) {
    const auto t = calibration::claim_rising(ang, dmg);
    const std::string range = sim::fmt("%g", *std::min_element(ang.begin(), ang.end())) + " to " +
                              sim::fmt("%g", *std::max_element(ang.begin(), ang.end())) + " deg";
    md << "- A smaller radial angle gives less damage: **" << (elsewhere.empty() ? verdict(t) : std::string("not testable here"))
       << "**. ";
    if (!elsewhere.empty())
      md << "In " << elsewhere << " the stem broke away from the blade (half of its breaks or more farther than 1 mm from "
         << "the blade's faces, its stubble face torn whole, or its free end not separated), and those breaks set the damage depth. ";
    md << "The stubble's mean damage depth against the angle over " << ang.size() << " runs (" << range << "): " << t.why
       << (elsewhere.empty() ? "" : ", for what that is worth") << ".\n";
  } else {
    // said, not left out: a reader of the report should not have to infer that a finding was not run
    md << "- A smaller radial angle gives less damage: **not tested**: the comparison has " << ang.size()
       << " complete run" << (ang.size() == 1 ? "" : "s") << " at a radial angle, and the finding needs two angles or more "
       << "(compare.radial_angles_deg).\n";
  }
  std::vector<int> drops;
  for (const auto& c : cases)
    if (complete(c) && c.run_of.empty()) drops.push_back(c.sharp_drops);
  const auto td = calibration::claim_every(drops, 2);
  md << "- Two sharp drops in the cutting force (hard xylem, then soft phloem): **" << verdict(td) << "**. " << td.why
     << ". The default stem's phloem has the xylem's bond values (no phloem data is published; [tissue.phloem] sets its "
     << "own, docs/stem.md), so a second drop would have to come from something else.\n";
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  md << "\nWall time of this invocation: " << sim::fmt("%.1f", wall) << " s (runs already complete are not redone).\n";
  std::ofstream(dir + "/compare.md") << md.str();
  std::printf("\n%s\nwrote %s/compare.md, compare.csv\n", md.str().c_str(), dir.c_str());
  if (!draw_plots("plot_compare.py", "\"" + dir + "\"", "the comparison's plots")) return 1;
  return failed ? 1 : 0;
}

}  // namespace studies
