// stemcut calibrate: the study's calibration sequence on our simulator (docs/calibration.md):
// Plackett-Burman screening, a Box-Behnken surface on the strongest factors, a central composite
// surface on the two strengths, the optimum, and its validation on the four lab tests.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <toml++/toml.h>

#ifndef STEMCUT_SOURCE_DIR
#define STEMCUT_SOURCE_DIR "."
#endif

#include "app/commands.hpp"
#include "app/scenario_reader.hpp"
#include "calibration/design.hpp"
#include "calibration/job_queue.hpp"
#include "calibration/optimise.hpp"
#include "calibration/response_surface.hpp"

namespace app {

namespace {

namespace fs = std::filesystem;
using namespace calibration;

// The factors of table1, by symbol, and the scenario key each one sets.
const std::map<std::string, std::string> kFactorKeys = {
    {"x1", "contact.stem_steel.restitution"},   {"x2", "contact.stem_steel.static_friction"},
    {"x3", "contact.stem_steel.rolling_friction"}, {"x4", "contact.stem_stem.restitution"},
    {"x5", "contact.stem_stem.static_friction"}, {"x6", "contact.stem_stem.rolling_friction"},
    {"kn", "bond.normal_stiffness"},            {"ks", "bond.shear_stiffness"},
    {"sigma_max", "bond.normal_strength"},      {"tau_max", "bond.shear_strength"},
    {"Rb", "bond.disk_radius"}};

struct Settings {
  std::string file, dir, scenario, factors_file, validate_scenarios, reference;
  std::vector<Factor> factors;
  std::vector<std::string> strengths;
  int surface_factors = 3, centre_points = 3, jobs = 2, threads_per_run = 1;
  double target_peak = 0, target_slope = 0;  // N, N/m
};

struct RunResult {
  std::vector<double> coded;  // of the stage's factors
  std::map<std::string, double> values;  // every factor's physical value
  bool ok = false;
  std::string status;
  double peak = 0, slope = 0;  // N, N/m
};

struct Stage {
  std::string name;
  std::vector<std::string> factors;  // symbols varied
  std::vector<RunResult> runs;
  Fit peak_fit, slope_fit;
};

const Factor& factor(const Settings& s, const std::string& sym) {
  for (const auto& f : s.factors)
    if (f.symbol == sym) return f;
  throw sim::UserError(s.factors_file + ": no factor '" + sym + "'");
}

void set_path(toml::table& t, const std::string& dotted, double v) {
  toml::table* cur = &t;
  std::stringstream ss(dotted);
  std::string part, last;
  std::vector<std::string> parts;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  for (size_t k = 0; k + 1 < parts.size(); ++k) {
    if (!cur->contains(parts[k])) cur->insert(parts[k], toml::table{});
    cur = (*cur)[parts[k]].as_table();
  }
  cur->insert_or_assign(parts.back(), v);
}

// summary.csv of a finished `stemcut run`: status complete, peak, slope.
bool read_summary(const std::string& dir, RunResult& r) {
  std::ifstream f(dir + "/summary.csv");
  if (!f) return false;
  std::string line;
  std::map<std::string, std::string> v;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string k, val;
    std::getline(ss, k, ',');
    std::getline(ss, val, ',');
    v[k] = val;
  }
  if (v["status"] != "complete") return false;
  r.peak = std::stod(v["peak_force"]);
  r.slope = std::stod(v["linear_slope"]) * 1e3;
  r.status = v["fractured"] == "1" ? "fractured" : "no fracture";
  r.ok = true;
  return true;
}

// This program's own path, for the child runs. Resolved once: if the file is replaced while a
// calibration runs (a rebuild), /proc/self/exe then names the old, deleted file.
std::string self_exe() {
  static const std::string path = [] {
    std::error_code ec;
    std::string p = fs::read_symlink("/proc/self/exe", ec).string();
    if (ec) throw sim::UserError("cannot find the stemcut executable (/proc/self/exe)");
    const std::string deleted = " (deleted)";
    if (p.size() > deleted.size() && p.compare(p.size() - deleted.size(), deleted.size(), deleted) == 0)
      p.resize(p.size() - deleted.size());  // replaced on disk: the new file at the same path
    return p;
  }();
  return path;
}

// Runs (or resumes) one stage: a scenario per design row, then fits of peak and slope.
// Returns false when the stage was only written as a job list.
bool run_stage(const Settings& S, const CalibrateArgs& a, Stage& st, const Design& d,
               const std::map<std::string, double>& fixed, ModelKind model) {
  const std::string sdir = S.dir + "/" + st.name;
  fs::create_directories(sdir);
  toml::table base;
  try {
    base = toml::parse_file(S.scenario);
  } catch (const toml::parse_error& e) {
    throw sim::UserError(S.scenario + ": TOML syntax error: " + std::string(e.description()));
  }
  std::vector<Job> jobs;
  st.runs.assign(d.runs.size(), {});
  for (size_t r = 0; r < d.runs.size(); ++r) {
    RunResult& rr = st.runs[r];
    rr.coded = d.runs[r];
    rr.values = fixed;
    for (size_t j = 0; j < st.factors.size(); ++j) rr.values[st.factors[j]] = factor(S, st.factors[j]).decode(d.runs[r][j]);
    toml::table t = base;
    for (const auto& [sym, v] : rr.values) set_path(t, kFactorKeys.at(sym), v);
    t.insert_or_assign("run", toml::table{{"name", st.name + "_" + std::to_string(r + 1)},
                                          {"test", "three_point_bending"}});
    char id[24];
    std::snprintf(id, sizeof id, "%03zu", r + 1);
    const std::string dir = sdir + "/" + id;
    fs::create_directories(dir);
    {
      std::ofstream f(dir + "/scenario.toml");
      f << "# generated by stemcut calibrate (" << S.file << "), stage " << st.name << ", run " << r + 1 << "\n" << t
        << "\n";
    }
    jobs.push_back({st.name + "/" + id, dir,
                    {self_exe(), "run", dir + "/scenario.toml", "--out", dir, "--threads",
                     std::to_string(S.threads_per_run)}});
  }
  auto done = [&](const Job& j) {
    RunResult tmp;
    return read_summary(j.dir, tmp);
  };
  if (!a.job_list.empty()) {
    std::vector<Job> todo;
    for (const auto& j : jobs)
      if (!done(j)) todo.push_back(j);
    if (!todo.empty()) {
      write_job_list(a.job_list, todo);
      std::printf("stage %s: %zu of %zu runs to do, written to %s (one shell command per line: e.g. "
                  "`parallel -j N < %s`, or line $SLURM_ARRAY_TASK_ID of it in a Slurm array); run stemcut "
                  "calibrate again afterwards to collect them and go on\n",
                  st.name.c_str(), todo.size(), jobs.size(), a.job_list.c_str(), a.job_list.c_str());
      return false;
    }
  } else {
    std::printf("stage %s: %zu runs, %d at a time\n", st.name.c_str(), jobs.size(), S.jobs);
    std::fflush(stdout);
    run_jobs(jobs, S.jobs, done, [&](const JobOutcome& o, int k, int n) {
      std::printf("  [%d/%d] %s %s\n", k, n, o.id.c_str(),
                  o.resumed ? "already done (resumed)" : o.exit_code == 0 ? "done" : ("FAILED, exit " + std::to_string(o.exit_code) + ": see its job.log").c_str());
      std::fflush(stdout);
    });
  }
  std::vector<std::vector<double>> X;
  std::vector<double> yp, ys;
  int failed = 0;
  for (size_t r = 0; r < st.runs.size(); ++r) {
    if (!read_summary(jobs[r].dir, st.runs[r])) {
      st.runs[r].status = "failed (excluded): " + jobs[r].dir + "/job.log";
      ++failed;
      continue;
    }
    X.push_back(st.runs[r].coded);
    yp.push_back(st.runs[r].peak);
    ys.push_back(st.runs[r].slope * 1e-3);
  }
  if (failed) std::printf("stage %s: %d run(s) failed and are excluded from the fit\n", st.name.c_str(), failed);
  std::fflush(stdout);
  if (X.size() <= model_terms(st.factors, model).size())
    throw sim::UserError("stage " + st.name + ": only " + std::to_string(X.size()) + " of " +
                         std::to_string(st.runs.size()) + " runs completed, too few to fit; see the runs' job.log in " + sdir);
  // The simulator repeats its centre runs exactly: a curvature term would leave no residual
  // to test against, so the screening's curvature stays in its residual.
  st.peak_fit = fit_response_surface(st.factors, X, yp, model, false);
  st.slope_fit = fit_response_surface(st.factors, X, ys, model, false);
  // the stage's table: every run, its settings and results
  std::ofstream c(sdir + "/runs.csv");
  c << "run";
  for (const auto& f : st.factors) c << "," << f;
  for (const auto& f : S.factors) c << "," << f.symbol << "_value";
  c << ",peak_N,slope_N_per_mm,status\n";
  for (size_t r = 0; r < st.runs.size(); ++r) {
    const auto& rr = st.runs[r];
    c << r + 1;
    for (double x : rr.coded) c << "," << x;
    for (const auto& f : S.factors) c << "," << (rr.values.count(f.symbol) ? rr.values.at(f.symbol) : f.medium);
    c << "," << (rr.ok ? std::to_string(rr.peak) : "") << "," << (rr.ok ? std::to_string(rr.slope * 1e-3) : "") << ","
      << rr.status << "\n";
  }
  write_fit_files(st.peak_fit, sdir + "/peak_");
  write_fit_files(st.slope_fit, sdir + "/slope_");
  return true;
}

// Among the settings that give the target peak, the one whose predicted slope is closest to
// the target slope (a model with the right peak and the wrong stiffness is not calibrated).
Solution best_solution(const Stage& st, double target_peak, double target_slope, double box) {
  const auto sols = solve_for_target(st.peak_fit, target_peak, box);
  if (sols.empty())
    throw sim::UserError("stage " + st.name + ": no setting inside the design box gives the target peak " +
                         std::to_string(target_peak) + " N; widen the factor ranges");
  Solution best = sols.front();
  double err = 1e300;
  for (const auto& s : sols) {
    const double e = std::abs(st.slope_fit.predict(s.coded) - target_slope * 1e-3);
    if (e < err) { err = e; best = s; }
  }
  return best;
}

}  // namespace

int cmd_calibrate(const CalibrateArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  ScenarioReader r(a.file);
  Settings S;
  S.file = a.file;
  const fs::path here = fs::path(a.file).parent_path();
  S.scenario = (here / r.string("calibrate.scenario", std::nullopt)).lexically_normal().string();
  S.factors_file = (here / r.string("calibrate.factors", std::nullopt)).lexically_normal().string();
  S.factors = read_factor_table(S.factors_file);
  for (const auto& f : S.factors)
    if (!kFactorKeys.count(f.symbol))
      throw sim::UserError(S.factors_file + ": factor '" + f.symbol + "' is not one stemcut can set (x1..x6, kn, ks, "
                           "sigma_max, tau_max, Rb)");
  S.surface_factors = r.integer("calibrate.surface_factors", 3, 3, 3);
  S.centre_points = r.integer("calibrate.centre_points", 3, 1, 20);
  S.jobs = a.jobs > 0 ? a.jobs : r.integer("calibrate.jobs", 2, 1, 256);
  S.threads_per_run = r.integer("calibrate.threads_per_run", 1, 1, 256);
  S.target_peak = r.quantity("target.peak_force", sim::Dim::force, std::nullopt, Range::positive());
  const double E = r.quantity("target.elastic_modulus", sim::Dim::pressure, std::nullopt, Range::positive());
  const double span = r.quantity("target.span", sim::Dim::length, 80e-3, Range::positive());
  const double D = r.quantity("target.diameter", sim::Dim::length, 6e-3, Range::positive());
  S.target_slope = 48 * E * (sim::kPi * std::pow(D, 4) / 64) / std::pow(span, 3);
  S.strengths = {"sigma_max", "tau_max"};
  // the four lab-test scenarios the optimum is validated on, and table7
  S.validate_scenarios = (here / r.string("calibrate.validate_scenarios", std::string("."))).lexically_normal().string();
  S.reference = (here / r.string("calibrate.reference", std::string("reference/table7_physical_tests.csv")))
                    .lexically_normal().string();
  r.check_all_used();
  S.dir = a.out.empty() ? "out/calibrate" : a.out;
  fs::create_directories(S.dir);
  std::printf("calibrate: response = the bending test of %s; targets peak %.2f N, slope %.2f N/mm (E = %.3g Pa)\n",
              S.scenario.c_str(), S.target_peak, S.target_slope * 1e-3, E);

  std::vector<std::string> all;
  for (const auto& f : S.factors) all.push_back(f.symbol);
  // 1. screening
  Stage pb{"screening", all, {}, {}, {}};
  if (!run_stage(S, a, pb, plackett_burman(all, S.centre_points), {}, ModelKind::linear)) return 0;
  std::vector<std::pair<double, std::string>> eff;
  for (size_t k = 1; k < pb.peak_fit.terms.size(); ++k)
    if (!pb.peak_fit.terms[k].curvature &&
        std::find(S.strengths.begin(), S.strengths.end(), pb.peak_fit.terms[k].name) == S.strengths.end())
      eff.push_back({std::abs(pb.peak_fit.t[k]), pb.peak_fit.terms[k].name});
  std::sort(eff.rbegin(), eff.rend());
  std::vector<std::string> top;
  for (int k = 0; k < S.surface_factors; ++k) top.push_back(eff[k].second);
  std::printf("screening: the largest effects on the peak (|t|): %s %.2f, %s %.2f, %s %.2f\n", eff[0].second.c_str(),
              eff[0].first, eff[1].second.c_str(), eff[1].first, eff[2].second.c_str(), eff[2].first);
  std::map<std::string, double> medium;
  for (const auto& f : S.factors) medium[f.symbol] = f.medium;
  // 2. Box-Behnken on them, the rest at their medium level
  Stage bbd{"box_behnken", top, {}, {}, {}};
  std::map<std::string, double> fixed = medium;
  for (const auto& t : top) fixed.erase(t);
  if (!run_stage(S, a, bbd, box_behnken(top, S.centre_points), fixed, ModelKind::quadratic)) return 0;
  const Solution s1 = best_solution(bbd, S.target_peak, S.target_slope, 1.0);
  std::map<std::string, double> opt = medium;
  for (size_t j = 0; j < top.size(); ++j) opt[top[j]] = factor(S, top[j]).decode(s1.coded[j]);
  // 3. central composite on the strengths, the surface factors at their optimum
  Stage ccd{"central_composite", S.strengths, {}, {}, {}};
  fixed = opt;
  for (const auto& t : S.strengths) fixed.erase(t);
  const double alpha = rotatable_alpha(2);
  if (!run_stage(S, a, ccd, central_composite(S.strengths, alpha, S.centre_points), fixed, ModelKind::quadratic))
    return 0;
  const Solution s2 = best_solution(ccd, S.target_peak, S.target_slope, alpha);
  for (size_t j = 0; j < S.strengths.size(); ++j) opt[S.strengths[j]] = factor(S, S.strengths[j]).decode(s2.coded[j]);
  // 4. the optimum as a parameter file, checked by a run of its own, then validated
  const std::string params = S.dir + "/calibrated.toml";
  {
    toml::table base = toml::parse_file(S.scenario);
    toml::table p;
    for (const char* t : {"material", "contact", "bond"})
      if (base.contains(t)) p.insert(t, *base[t].as_table());
    for (const auto& [sym, v] : opt) set_path(p, kFactorKeys.at(sym), v);
    std::ofstream f(params);
    f << "# stemcut calibrate (" << S.file << "): the optimum of the study's sequence on our bending test\n" << p << "\n";
  }
  const std::string vdir = S.dir + "/validate";
  std::vector<Job> v{{"validate", vdir, {self_exe(), "validate", "--parameters", params, "--scenarios",
                                         S.validate_scenarios, "--reference", S.reference, "--out", vdir, "--threads",
                                         std::to_string(std::max(1, S.threads_per_run * S.jobs))}}};
  // A validation counts only for the parameter set it validated (a changed optimum redoes it).
  auto slurp = [](const std::string& path) {
    std::ifstream f(path);
    return f ? std::string(std::istreambuf_iterator<char>(f), {}) : std::string("\x01missing");
  };
  const std::string stamp = vdir + "/validated_parameters.toml";
  auto vdone = [&](const Job&) { return fs::exists(vdir + "/validation.md") && slurp(stamp) == slurp(params); };
  if (!a.job_list.empty() && !vdone(v[0])) {
    write_job_list(a.job_list, v);
    std::printf("validation of the optimum written to %s; run it, then stemcut calibrate again for the report\n",
                a.job_list.c_str());
    return 0;
  }
  const auto vo = run_jobs(v, 1, vdone, nullptr);
  if (vo[0].exit_code == 0 && !vo[0].resumed) fs::copy_file(params, stamp, fs::copy_options::overwrite_existing);
  // the report
  std::ostringstream md;
  md << "# stemcut calibration report\n\nCalibration file: " << S.file << "; response: the bending test of "
     << S.scenario << "; factor table: " << S.factors_file << ".\nTargets: peak " << S.target_peak
     << " N, linear-phase slope " << S.target_slope * 1e-3 << " N/mm.\n\n";
  for (const Stage* st : {&pb, &bbd, &ccd}) {
    int ok = 0;
    for (const auto& rr : st->runs) ok += rr.ok;
    md << "## " << st->name << ": " << st->runs.size() << " runs (" << ok << " complete), factors";
    for (const auto& f : st->factors) md << " " << f;
    md << "\n\n| source | SS | df | F | p |\n|---|---|---|---|---|\n";
    for (const auto& row : st->peak_fit.anova) {
      char F[32] = "", p[32] = "";
      if (std::isfinite(row.F)) std::snprintf(F, sizeof F, "%.4g", row.F);
      if (std::isfinite(row.p)) std::snprintf(p, sizeof p, "%.4f", row.p);
      md << "| " << row.source << " | " << row.sum_of_squares << " | " << row.df << " | " << F << " | " << p << " |\n";
    }
    md << "\nPeak model: R^2 " << st->peak_fit.r2 << ", adjusted " << st->peak_fit.adj_r2 << ", predicted "
       << st->peak_fit.pred_r2 << "; slope model: R^2 " << st->slope_fit.r2 << ". Runs: " << st->name
       << "/runs.csv; ANOVA: " << st->name << "/peak_anova.csv, slope_anova.csv.\n\n";
  }
  md << "## Optimum\n\n| factor | value |\n|---|---|\n";
  for (const auto& [sym, val] : opt) md << "| " << sym << " (" << kFactorKeys.at(sym) << ") | " << val << " |\n";
  md << "\nPredicted at the optimum by the last surface: peak " << ccd.peak_fit.predict(s2.coded) << " N, slope "
     << ccd.slope_fit.predict(s2.coded) << " N/mm. Parameter file: calibrated.toml. Validation on the four tests: "
     << (vo[0].exit_code == 0 ? "validate/validation.md" : "FAILED (validate/job.log)") << ".\n";
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  md << "\nWall time of this invocation: " << wall << " s.\n";
  md << "\nPlots: pareto_and_surfaces.png, predicted_vs_simulated.png (scripts/plot_calibration.py).\n";
  std::ofstream(S.dir + "/report.md") << md.str();
  std::printf("\n%s\nwrote %s/report.md\n", md.str().c_str(), S.dir.c_str());
  if (fs::exists(vdir + "/validation.md")) {
    std::ifstream vin(vdir + "/validation.md");
    std::printf("\n%s", std::string(std::istreambuf_iterator<char>(vin), {}).c_str());
  }
  const std::string plot = "/usr/bin/python3 \"" STEMCUT_SOURCE_DIR "/scripts/plot_calibration.py\" \"" + S.dir + "\"";
  std::fflush(stdout);  // our lines before the script's
  if (std::system(plot.c_str()) != 0) {
    std::fprintf(stderr, "stemcut: error: the calibration plots were not drawn (%s failed)\n", plot.c_str());
    return 1;
  }
  return vo[0].exit_code == 0 ? 0 : 1;
}

}  // namespace app
