#include "studies/calibration_runs.hpp"
#include "studies/run_stamp.hpp"
#include "studies/result_files.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calibration/csv.hpp"
#include "sim/types.hpp"

namespace studies {

namespace fs = std::filesystem;

const std::map<std::string, std::string>& factor_keys() {
  static const std::map<std::string, std::string> keys = {
      {"x1", "contact.stem_steel.restitution"},      {"x2", "contact.stem_steel.static_friction"},
      {"x3", "contact.stem_steel.rolling_friction"}, {"x4", "contact.stem_stem.restitution"},
      {"x5", "contact.stem_stem.static_friction"},   {"x6", "contact.stem_stem.rolling_friction"},
      {"kn", "bond.normal_stiffness"},               {"ks", "bond.shear_stiffness"},
      {"sigma_max", "bond.normal_strength"},         {"tau_max", "bond.shear_strength"},
      {"Rb", "bond.disk_radius"},
      // the stem as wood: the across-grain ratios (docs/scenario.md, "[bond.across_grain]")
      {"kn_T", "bond.across_grain.normal_stiffness_ratio"}, {"ks_T", "bond.across_grain.shear_stiffness_ratio"},
      {"sigma_T", "bond.across_grain.normal_strength_ratio"}, {"tau_T", "bond.across_grain.shear_strength_ratio"},
      {"Rb_T", "bond.across_grain.disk_radius_ratio"},
      // bond softening, lambda = delta_u / delta_0 (docs/physics.md, "Bond softening")
      {"lambda", "bond.softening_ratio"},
      // bond crushing, sigma_c,max / sigma_max (docs/physics.md, "Bond crushing")
      {"c_crush", "bond.compressive_strength_ratio"},
      // the bark's contact modulus (Hertz-Mindlin, docs/scenario.md, "[tissue.*]"), Pa
      {"E_phloem", "tissue.phloem.youngs_modulus"},
      // Hankinson's exponent of the bond normal strength (docs/stem.md, "Bond families")
      {"n_sigma", "bond.hankinson_exponent.normal_strength"},
      // tied pairs: the primary key here, its follower set by set_factor
      {"k_L", "bond.normal_stiffness"}, {"k_T", "bond.across_grain.normal_stiffness_ratio"}};
  return keys;
}

void set_factor(toml::table& t, const std::string& symbol, double v) {
  set_path(t, factor_keys().at(symbol), v);
  if (symbol == "k_L") {
    // The wood set's rule (docs/parameters.md, "The wood set"): k_s = k_n / (2 (1 + nu)), nu the stem's.
    const auto nu = t["material"]["stem"]["poisson"].value<double>();
    if (!nu) throw sim::UserError("factor k_L needs material.stem.poisson (a plain number) in the base parameters");
    set_path(t, "bond.shear_stiffness", v / (2 * (1 + *nu)));
  } else if (symbol == "k_T") {
    set_path(t, "bond.across_grain.shear_stiffness_ratio", v);  // one T/L ratio for both bond stiffnesses
  }
}

void check_factor_symbol(const std::string& table, const std::string& symbol) {
  if (!factor_keys().count(symbol))
    throw sim::UserError(table + ": factor '" + symbol +
                         "' is not one stemcut can set (x1..x6, kn, ks, sigma_max, tau_max, Rb, kn_T, ks_T, sigma_T, tau_T, Rb_T, "
                         "lambda, c_crush, E_phloem, n_sigma, k_L, k_T)");
}

namespace {
template <class T>
void set_path_value(toml::table& t, const std::string& dotted, T v) {
  toml::table* cur = &t;
  std::stringstream ss(dotted);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  for (size_t k = 0; k + 1 < parts.size(); ++k) {
    if (!cur->contains(parts[k])) cur->insert(parts[k], toml::table{});
    cur = (*cur)[parts[k]].as_table();
  }
  cur->insert_or_assign(parts.back(), v);
}
}  // namespace

void set_path(toml::table& t, const std::string& dotted, double v) { set_path_value(t, dotted, v); }
void set_path(toml::table& t, const std::string& dotted, std::int64_t v) { set_path_value(t, dotted, v); }

void write_parameter_file(const std::string& path, const std::string& base_file, const std::map<std::string, double>& values,
                          const std::string& header) {
  toml::table base;
  try {
    base = toml::parse_file(base_file);
  } catch (const toml::parse_error& e) {
    throw sim::UserError(base_file + ": TOML syntax error: " + std::string(e.description()));
  }
  toml::table p;
  for (const char* t : {"material", "contact", "bond", "tissue"})
    if (base.contains(t)) p.insert(t, *base[t].as_table());
  for (const auto& [sym, v] : values) set_factor(p, sym, v);
  std::ofstream f(path);
  f << header << p << "\n";
  if (!f) throw sim::UserError(path + ": cannot write the parameter file");
}

BendingTarget read_bending_target(scenario::ScenarioReader& r) {
  BendingTarget t;
  t.peak = r.quantity("target.peak_force", sim::Dim::force, std::nullopt, scenario::Range::positive());
  t.modulus = r.quantity("target.elastic_modulus", sim::Dim::pressure, std::nullopt, scenario::Range::positive());
  const double span = r.quantity("target.span", sim::Dim::length, 80e-3, scenario::Range::positive());
  const double D = r.quantity("target.diameter", sim::Dim::length, 6e-3, scenario::Range::positive());
  t.slope = 48 * t.modulus * (sim::kPi * std::pow(D, 4) / 64) / std::pow(span, 3);
  return t;
}

std::string self_exe() {
  // Resolved once: if the file is replaced while a calibration runs (a rebuild),
  // /proc/self/exe then names the old, deleted file.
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

std::optional<std::vector<calibration::JobOutcome>> execute_jobs(const std::vector<calibration::Job>& jobs,
                                                                 const std::function<bool(const calibration::Job&)>& done,
                                                                 int parallel, const std::string& job_list,
                                                                 const std::string& stage, const std::string& what,
                                                                 const std::string& command) {
  if (!job_list.empty()) {
    std::vector<calibration::Job> todo;
    for (const auto& j : jobs)
      if (!done(j)) todo.push_back(j);
    if (!todo.empty()) {
      calibration::write_job_list(job_list, todo);
      std::printf("%s: %zu of %zu %s to do, written to %s (one shell command per line: e.g. `parallel -j N < %s`, or "
                  "line $SLURM_ARRAY_TASK_ID of it in a Slurm array); run stemcut %s again afterwards to collect them "
                  "and go on\n",
                  stage.c_str(), todo.size(), jobs.size(), what.c_str(), job_list.c_str(), job_list.c_str(),
                  command.c_str());
      return std::nullopt;
    }
  } else {
    std::printf("%s: %zu %s, %d at a time\n", stage.c_str(), jobs.size(), what.c_str(), parallel);
    std::fflush(stdout);
  }
  return calibration::run_jobs(jobs, parallel, done, [&](const calibration::JobOutcome& o, int k, int n) {
    std::printf("  [%d/%d] %s %s\n", k, n, o.id.c_str(),
                o.resumed            ? "already done (resumed)"
                : o.exit_code == 0 ? "done"
                                   : ("FAILED, exit " + std::to_string(o.exit_code) + ": see its job.log").c_str());
    std::fflush(stdout);
  });
}

toml::table parse_scenario(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw sim::UserError(path + ": TOML syntax error: " + std::string(e.description()));
  }
}

calibration::Job scenario_job(const std::string& id, const std::string& dir, const toml::table& base,
                              const std::map<std::string, double>& values, const std::string& run_name,
                              const std::string& header, int threads) {
  toml::table t = base;
  for (const auto& [sym, v] : values) set_factor(t, sym, v);
  if (!t.contains("run")) t.insert("run", toml::table{});
  t["run"].as_table()->insert_or_assign("name", run_name);
  fs::create_directories(dir);
  std::ofstream f(dir + "/scenario.toml");
  f << header << t << "\n";
  if (!f) throw sim::UserError(dir + "/scenario.toml: cannot write");
  return {id, dir, {self_exe(), "run", dir + "/scenario.toml", "--out", dir, "--threads", std::to_string(threads)}};
}

std::optional<RunSummary> read_run_summary(const std::string& dir) {
  auto v = read_summary_csv(dir);
  if (v["status"] != "complete") return std::nullopt;
  RunSummary r;
  try {
    r.peak = std::stod(v["peak_force"]);
    r.slope = std::stod(v["linear_slope"]) * 1e3;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged summary counts as not done
  }
  r.fractured = v["fractured"] == "1";
  return r;
}

bool scenario_run_done(const calibration::Job& j) {
  if (!fs::exists(j.dir + "/summary.csv")) return false;
  return resume_run(j.id, j.dir, expected_run_stamp(j.dir + "/scenario.toml", "", {}), {"scenario.toml"});
}

calibration::Job validation_job(const std::string& id, const std::string& dir, const std::string& params,
                                const std::string& scenarios, const std::string& reference, int threads, bool plots) {
  calibration::Job j{id, dir, {self_exe(), "validate", "--parameters", params, "--scenarios", scenarios, "--reference",
                               reference, "--out", dir, "--threads", std::to_string(threads)}};
  if (!plots) j.argv.push_back("--no-plots");
  return j;
}

bool validation_done(const std::string& dir, const std::string& params, const RunStamp& expected) {
  // the same parameters, whatever the comments say (the values, not the file's text)
  if (!fs::exists(dir + "/validation.csv")) return false;
  try {
    if (toml::parse_file(dir + "/validated_parameters.toml") != toml::parse_file(params)) return false;
  } catch (const std::exception&) {
    return false;  // no stamp, or an unreadable one: not validated
  }
  std::string why;
  if (validation_stamp_current(dir, expected, &why)) return true;
  std::printf("  %s: validate again: %s\n", dir.c_str(), why.c_str());
  std::fflush(stdout);
  fs::remove(dir + "/validation.csv");
  return false;
}

void stamp_validation(const std::string& dir, const std::string& params) {
  fs::copy_file(params, dir + "/validated_parameters.toml", fs::copy_options::overwrite_existing);
}

std::map<std::string, ValidatedTest> read_validation(const std::string& dir) {
  const std::string path = dir + "/validation.csv";
  if (!fs::exists(path)) throw sim::UserError(path + ": cannot open (did the validation finish? see " + dir + "/job.log)");
  std::map<std::string, ValidatedTest> out;
  for (auto& v : read_validation_csv(path)) out[v.test] = std::move(v);
  return out;
}

}  // namespace studies
