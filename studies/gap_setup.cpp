#include "studies/result_files.hpp"
#include "studies/gap_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "studies/calibration_runs.hpp"
#include "studies/run_stamp.hpp"
#include "physics_fingerprint.hpp"
#include "scenario/reader.hpp"
#include "calibration/csv.hpp"
#include "calibration/simulator_spread.hpp"
#include "stem/lab_registry.hpp"
#include "stem/lab_test.hpp"
#include "machine/cutting_run.hpp"
#include "scenario/lab_scenario.hpp"

namespace studies {

namespace fs = std::filesystem;

namespace {

// A material effect's optimum this close to a simulated point (a fraction of the prior's span in
// each fitted coordinate) is not simulated again: the check has converged.
constexpr double kCheckTolerance = 0.01;

// The cache key of a simulation: the simulator itself (the physics fingerprint: a hash of every
// source a validation runs and of the compiler, cmake/fingerprint.cmake), the parameter set's
// values (not its comments) and the text of each lab scenario it runs, so that a changed
// simulator or scenario is simulated again, and a change to the diagnosis alone is not.
// With the cutting bench among the labels, its scenario's text and --set strings count too (a
// simulation without it keeps the key it had).
std::string sim_key(const toml::table& params, const GapConfig& c, const std::vector<std::string>& labels) {
  static const std::uint64_t exe = fnv1a(STEMCUT_PHYSICS_FINGERPRINT);
  std::ostringstream canon;
  canon << params;
  std::uint64_t h = fnv1a(canon.str(), exe);
  for (const auto& l : labels) {
    if (l != kCuttingTest) {
      h = fnv1a(file_text(c.scenarios + "/" + l + ".toml"), h);
      continue;
    }
    h = fnv1a(file_text(c.cutting), h);
    for (const auto& kv : c.cutting_set) h = fnv1a(kv + "\n", h);
  }
  return hex16(h);
}

// The parameter tables a validation replaces, from a parameter file.
toml::table parameter_tables(const std::string& file) {
  const toml::table base = parse_scenario(file);
  toml::table p;
  for (const char* t : {"material", "contact", "bond", "tissue"})
    if (base.contains(t)) p.insert(t, *base[t].as_table());
  return p;
}

// A key's value in the base set, or what the scenarios take when it is left out (the
// across-grain ratios and tissue factors 1, no Weibull scatter).
double base_value(const toml::table& p, const calibration::EffectParameter& ep) {
  const auto v = p.at_path(ep.keys.front()).value<double>();
  if (v) return *v;
  return ep.coordinate == calibration::Coordinate::inverse ? INFINITY : 1.0;
}

void set_value(toml::table& p, const calibration::EffectParameter& ep, double v) {
  for (const auto& key : ep.keys) {
    if (std::isinf(v)) {  // no scatter: the key left out
      const auto dot = key.rfind('.');
      if (auto* t = p.at_path(key.substr(0, dot)).as_table()) t->erase(key.substr(dot + 1));
    } else {
      set_path(p, key, v);
    }
  }
}

GapSimulation make_simulation(const GapConfig& c, const std::string& cache, const std::vector<std::string>& labels,
                              toml::table p, const std::string& id, const std::string& effect,
                              const std::vector<double>& values) {
  GapSimulation s;
  s.id = id;
  s.effect = effect;
  s.values = values;
  s.dir = cache + "/sim_" + sim_key(p, c, labels);
  s.params = s.dir + "/parameters.toml";
  fs::create_directories(s.dir);
  if (!fs::exists(s.params)) {
    std::ofstream f(s.params);
    f << "# stemcut gap: " << id << ", from " << c.params << "\n" << p << "\n";
  }
  return s;
}

// The keys of the strength scatter's Weibull shape (the strength_scatter effect's).
const std::vector<std::string>& scatter_keys() {
  return calibration::require_effect("strength_scatter", "the simulator's spread").parameters.front().keys;
}

struct SpreadSeeds {
  bool own_scatter = false;  // the base has a Weibull scatter of its own
  std::int64_t first = 2;    // the first spread run's seed: the one after the base's own
};
SpreadSeeds spread_seeds(const toml::table& base) {
  SpreadSeeds s;
  for (const auto& key : scatter_keys()) s.own_scatter = s.own_scatter || base.at_path(key).is_number();
  s.first = base.at_path("bond.scatter_seed").value<std::int64_t>().value_or(1) + 1;
  return s;
}

// The simulator's own spread about a parameter set: it again with other seeds of its strength
// scatter (with a small one where it has none: without scatter the lattice breaks the same way
// every time, and its one path is all that a single simulation shows).
std::vector<GapSimulation> spread_simulations(const GapConfig& c, const std::string& cache, const std::vector<std::string>& labels,
                                              const toml::table& p, const std::string& id) {
  std::vector<GapSimulation> sims;
  const SpreadSeeds ss = spread_seeds(p);
  for (int k = 0; k < c.spread_runs; ++k) {
    toml::table t = p;
    if (!ss.own_scatter)
      for (const auto& key : scatter_keys()) set_path(t, key, c.spread_weibull_shape);
    set_path(t, "bond.scatter_seed", static_cast<std::int64_t>(ss.first + k));
    GapSimulation s = make_simulation(c, cache, labels, t, id + " " + std::to_string(k + 1), "", {});
    s.spread = true;
    sims.push_back(s);
  }
  return sims;
}

std::string level_id(const calibration::EffectInfo& e, const std::vector<double>& values) {
  std::string id = e.name;
  for (size_t k = 0; k < values.size(); ++k)
    id += (k ? "," : "/") + e.parameters[k].name + "=" + sim::fmt("%.4g", values[k] * e.parameters[k].to_unit);
  return id;
}

}  // namespace

GapConfig read_gap_config(const std::string& file) {
  GapConfig c;
  c.file = file;
  scenario::ScenarioReader r(file);
  const fs::path here = fs::path(file).parent_path();
  auto rel = [&](const std::string& p) { return (here / p).lexically_normal().string(); };
  c.params = rel(r.string("gap.base_parameters", std::nullopt));
  c.scenarios = rel(r.string("gap.scenarios", std::string(".")));
  c.reference = rel(r.string("gap.reference", std::string("reference/table7_physical_tests.csv")));
  if (r.has("gap.cutting")) {
    c.cutting = rel(r.string("gap.cutting", std::nullopt));
    if (!fs::is_regular_file(c.cutting)) r.fail("gap.cutting", c.cutting, "no such cutting scenario");
    if (r.has("gap.cutting_set"))
      for (const auto& kv : r.string_list("gap.cutting_set")) {
        if (kv.find('=') == std::string::npos || kv.front() == '=')
          r.fail("gap.cutting_set", kv, "each entry KEY=VALUE, as `stemcut run --set` takes it");
        c.cutting_set.push_back(kv);
      }
  } else if (r.has("gap.cutting_set")) {
    r.fail("gap.cutting_set", "(set)", "gap.cutting_set without gap.cutting: name the cutting scenario it is laid over");
  }
  c.threads = r.integer("gap.threads_per_run", 1, 1, 256);
  c.features.linear_lo = r.number("features.linear_low", 0.2, scenario::Range::unit_interval());
  c.features.linear_hi = r.number("features.linear_high", 0.6, scenario::Range::unit_interval());
  c.features.drop_fraction = r.number("features.drop_fraction", 0.1, scenario::Range::unit_interval());
  if (r.has("effects.try"))
    for (const auto& name : r.string_list("effects.try")) {
      const auto* e = &calibration::require_effect(name, file + ": effects.try");
      for (const auto* seen : c.effects)
        if (seen == e) throw sim::UserError(file + ": effects.try: '" + name + "' is listed twice");
      c.effects.push_back(e);
    }
  c.levels = r.integer("effects.levels", 1, 1, 2);
  c.default_cv = r.number("effects.default_cv", 0.1, {0, 1, true, false});
  c.checks = r.integer("effects.checks", 1, 0, 5);
  c.grid = r.choice("effects.design", std::string("grid"), {"grid", "one_at_a_time"}) == "grid";
  c.spread_runs = r.integer("spread.runs", 0, 0, 32);
  if (c.spread_runs == 1) throw sim::UserError(file + ": spread.runs = 1: a spread needs at least 2 runs (0: not measured)");
  c.spread_weibull_shape = r.number("spread.weibull_shape", 20, {1, 1e3, false, true});
  for (const auto& t : stem::lab_tests()) {
    const std::string key = std::string("rig.speed.") + t.name;
    c.rig_speed[t.name] = r.quantity(key, sim::Dim::velocity, 15e-3 / 60, scenario::Range::positive());
  }
  // The bench's feed (Cao et al. 2024, "Cutting test": 0.6 m/s), what the rate effect scales a cut by.
  c.rig_speed[kCuttingTest] = r.quantity(std::string("rig.speed.") + kCuttingTest, sim::Dim::velocity, 0.6,
                                         scenario::Range::positive());
  c.reference_speed = r.quantity("rig.reference_speed", sim::Dim::velocity, 15e-3 / 60, scenario::Range::positive());
  c.specimens = r.integer("selftest.specimens", 10, 3, 1000);
  c.specimen_cv = r.number("selftest.specimen_cv", 0.08, {0, 0.5, false, false});
  c.displacement_cv = r.number("selftest.displacement_cv", 0.05, {0, 0.5, false, false});
  c.noise = r.number("selftest.noise", 0.005, {0, 0.2, false, false});
  c.draws = r.integer("selftest.draws", c.specimens, 1, 1000);
  if (c.draws > c.specimens)
    throw sim::UserError(file + ": selftest.draws = " + std::to_string(c.draws) + ": at most selftest.specimens (" +
                         std::to_string(c.specimens) + "): each draw is one or more specimens");
  r.check_all_used();
  if (!(c.features.linear_lo < c.features.linear_hi))
    throw sim::UserError(file + ": features.linear_low must be below features.linear_high");
  if (!fs::exists(c.params)) throw sim::UserError(file + ": gap.base_parameters: " + c.params + ": no such file");
  if (!c.cutting.empty()) c.cutting_diameter = check_cutting_scenario(c);
  return c;
}

double check_cutting_scenario(const GapConfig& c) {
  // Read as its runs will read it (the base's parameters laid over, then the --set strings), so a
  // wrong key or value is one error now, before anything is simulated, not a failed child later.
  scenario::ScenarioReader cut(c.cutting);
  cut.overlay_parameters(c.params);
  for (const auto& kv : c.cutting_set) cut.set(kv);
  if (!cut.has("run.test") || cut.string("run.test", std::nullopt) != kCuttingTest)
    throw sim::UserError(c.file + ": gap.cutting: " + c.cutting + ": not a cutting scenario (run.test = \"cutting\")");
  machine::CuttingSetup setup = scenario::read_cutting_setup(cut);
  cut.string("run.name", std::string("run"));
  cut.quantity("reference.peak_force", sim::Dim::force, 0.0, scenario::Range::non_negative());
  cut.check_all_used();
  machine::check_cutting_setup(setup);
  return setup.geometry.diameter;
}

std::vector<GapSimulation> plan_simulations(const GapConfig& c, const std::string& cache, const std::vector<std::string>& labels,
                                            std::map<std::string, std::vector<double>>& base_values) {
  const toml::table base = parameter_tables(c.params);
  std::vector<GapSimulation> sims = {make_simulation(c, cache, labels, base, "base", "", {})};
  for (const auto* e : c.effects) {
    if (e->kind != calibration::EffectKind::material) continue;
    std::vector<double> bv;
    for (const auto& ep : e->parameters) bv.push_back(base_value(base, ep));
    base_values[e->name] = bv;
    // Each parameter's values: the base's and its levels (the prior's far end, or both ends).
    std::vector<std::vector<double>> axis(e->parameters.size());
    for (size_t p = 0; p < e->parameters.size(); ++p) {
      const auto& ep = e->parameters[p];
      const double ub = calibration::to_coordinate(ep.coordinate, bv[p]);
      const double ulo = calibration::to_coordinate(ep.coordinate, ep.prior_lo),
                   uhi = calibration::to_coordinate(ep.coordinate, ep.prior_hi);
      std::vector<double> ends;
      if (c.levels == 2) {
        ends = {ep.prior_lo, ep.prior_hi};
        // a base at one end of the prior (phloem factors of 1, a brittle bond) would leave a
        // single level: take the prior's middle (in the fitted coordinate) as the second one
        if (bv[p] == ep.prior_lo || bv[p] == ep.prior_hi)
          ends = {calibration::from_coordinate(ep.coordinate, 0.5 * (ulo + uhi)), bv[p] == ep.prior_lo ? ep.prior_hi : ep.prior_lo};
      } else {
        ends = {std::abs(ulo - ub) >= std::abs(uhi - ub) ? ep.prior_lo : ep.prior_hi};
      }
      axis[p].push_back(bv[p]);
      for (double v : ends)
        if (v != bv[p]) axis[p].push_back(v);
    }
    // One parameter at a time about the base, then (`effects.design = "grid"`) every other combination of
    // the levels: a two-parameter effect's interaction (the across-grain strength's effect on a
    // peak depends on the across-grain stiffness) is then sampled, not extrapolated from two lines.
    std::vector<std::vector<double>> points;
    for (size_t p = 0; p < axis.size(); ++p)
      for (size_t l = 1; l < axis[p].size(); ++l) {
        std::vector<double> values = bv;
        values[p] = axis[p][l];
        points.push_back(values);
      }
    if (c.grid && axis.size() >= 2) {
      std::vector<size_t> idx(axis.size(), 0);
      for (;;) {
        size_t moved = 0;
        for (size_t p = 0; p < axis.size(); ++p) moved += idx[p] != 0;
        if (moved >= 2) {
          std::vector<double> values(axis.size());
          for (size_t p = 0; p < axis.size(); ++p) values[p] = axis[p][idx[p]];
          points.push_back(values);
        }
        size_t p = 0;
        while (p < axis.size() && ++idx[p] == axis[p].size()) idx[p++] = 0;
        if (p == axis.size()) break;
      }
    }
    for (const auto& values : points) {
      toml::table t = base;
      for (size_t p = 0; p < values.size(); ++p)
        if (values[p] != bv[p]) set_value(t, e->parameters[p], values[p]);
      sims.push_back(make_simulation(c, cache, labels, t, level_id(*e, values), e->name, values));
    }
  }
  for (auto& s : spread_simulations(c, cache, labels, base, "spread")) sims.push_back(s);
  return sims;
}

std::vector<std::map<std::string, calibration::Curve>> spread_curves(const std::vector<GapSimulation>& sims) {
  std::vector<std::map<std::string, calibration::Curve>> out;
  for (const auto& s : sims)
    if (s.spread) out.push_back(read_simulated_curves(s.dir));
  return out;
}

bool spread_is_own_scatter(const GapConfig& c) {
  return c.spread_runs > 0 && spread_seeds(parameter_tables(c.params)).own_scatter;
}

std::string spread_description(const GapConfig& c) {
  if (c.spread_runs == 0) return "not measured (spread.runs = 0)";
  const SpreadSeeds ss = spread_seeds(parameter_tables(c.params));
  return std::to_string(c.spread_runs) + " runs of the base with the strength-scatter seeds " + std::to_string(ss.first) +
         " to " + std::to_string(ss.first + c.spread_runs - 1) + ", " +
         (ss.own_scatter ? std::string("the base's own Weibull scatter")
                         : sim::fmt("a Weibull strength scatter of shape m = %g (the base has none)", c.spread_weibull_shape));
}

std::map<std::string, calibration::SimulatedTest> simulated_tests(
    const GapConfig& c, const std::map<std::string, calibration::Curve>& base,
    const std::vector<std::map<std::string, calibration::Curve>>& spread_runs) {
  const bool own = spread_is_own_scatter(c);
  std::vector<std::map<std::string, calibration::Curve>> draws = spread_runs;
  if (own) draws.insert(draws.begin(), base);
  const calibration::FeatureSpread spread = calibration::simulator_spread(draws, c.features);
  const calibration::FeatureMean mean = own ? calibration::simulator_mean(draws, c.features) : calibration::FeatureMean{};
  std::map<std::string, calibration::SimulatedTest> out;
  for (const auto& [test, curve] : base) {
    calibration::SimulatedTest s;
    s.displacement = curve.displacement;
    s.force = curve.force;
    s.diameter_exponent = size_exponent(test);
    s.exponent_source = "simulated exponent: " + size_exponent_why(test);
    s.peak_cv = NAN;  // the nominal specimen only, unless the draws are the model's own specimens
    if (own) {
      std::vector<calibration::Curve> specimens;
      for (const auto& d : draws)
        if (d.count(test)) specimens.push_back(d.at(test));
      s.peak_cv = calibration::peak_cv(specimens);
    }
    if (const auto sp = spread.find(test); sp != spread.end()) s.feature_sd = sp->second;
    if (const auto m = mean.find(test); m != mean.end()) s.feature_mean = m->second;
    out[test] = std::move(s);
  }
  return out;
}

GapSimulation effect_simulation(const GapConfig& c, const std::string& cache, const std::vector<std::string>& labels,
                                const calibration::EffectInfo& e, const std::vector<double>& values, const std::string& id) {
  toml::table t = parameter_tables(c.params);
  for (size_t p = 0; p < e.parameters.size(); ++p) set_value(t, e.parameters[p], values[p]);
  return make_simulation(c, cache, labels, t, id, e.name, values);
}

std::vector<GapSimulation> truth_simulations(const GapConfig& c, const std::string& cache, const std::vector<std::string>& labels,
                                             const calibration::EffectInfo* e, const std::vector<double>& values, int k,
                                             const std::string& id) {
  const toml::table base = parameter_tables(c.params);
  const SpreadSeeds ss = spread_seeds(base);
  const bool material = e && e->kind == calibration::EffectKind::material;
  const int n = ss.own_scatter ? c.draws : 1;
  std::vector<GapSimulation> out;
  for (int j = 0; j < n; ++j) {
    toml::table t = base;
    if (ss.own_scatter) set_path(t, "bond.scatter_seed", static_cast<std::int64_t>(ss.first + c.spread_runs + k * n + j));
    if (material)
      for (size_t p = 0; p < e->parameters.size(); ++p) set_value(t, e->parameters[p], values[p]);
    out.push_back(make_simulation(c, cache, labels, t, id + (n > 1 ? " draw " + std::to_string(j + 1) : ""),
                                  material ? e->name : "", material ? values : std::vector<double>{}));
  }
  return out;
}

std::string truth_description(const GapConfig& c) {
  const SpreadSeeds ss = spread_seeds(parameter_tables(c.params));
  if (!ss.own_scatter)
    return "the base model itself (it has no strength scatter, so no other draw of it: a truth simulated at the true "
           "values is reproduced exactly there)";
  return std::to_string(c.draws) + " draw(s) of the base's own strength scatter that no diagnosis simulation is (seeds from " +
         std::to_string(ss.first + c.spread_runs) + "), specimen i the draw i mod " + std::to_string(c.draws);
}

bool run_simulations(const GapConfig& c, const std::vector<GapSimulation>& sims, const std::vector<std::string>& labels,
                     int jobs, const std::string& job_list, const std::string& command) {
  std::vector<calibration::Job> todo;
  std::vector<std::string> lab_labels;
  bool cut = false;
  for (const auto& l : labels) {
    if (l == kCuttingTest)
      cut = true;
    else
      lab_labels.push_back(l);
  }
  std::map<std::string, const GapSimulation*> by_dir;
  for (const auto& s : sims) {
    if (by_dir.count(s.dir)) continue;  // the same parameters twice: simulated once
    by_dir[s.dir] = &s;
    if (!lab_labels.empty()) {
      calibration::Job job = validation_job(s.id, s.dir, s.params, c.scenarios, c.reference, c.threads, false);
      job.argv.push_back("--only");
      for (const auto& l : lab_labels) job.argv.push_back(l);
      todo.push_back(job);
    }
    if (cut) {  // the cut in a folder of its own (its job.log apart from the validation's)
      calibration::Job job{s.id + " cutting", s.dir + "/" + kCuttingTest,
                           {self_exe(), "run", c.cutting, "--parameters", s.params, "--out", s.dir + "/" + kCuttingTest,
                            "--threads", std::to_string(c.threads)}};
      for (const auto& kv : c.cutting_set) {
        job.argv.push_back("--set");
        job.argv.push_back(kv);
      }
      fs::create_directories(job.dir);
      todo.push_back(job);
    }
  }
  auto done = [&](const calibration::Job& j) {
    // the cut: its parameters are the folder's key; done when finished with the stamp it would write now
    if (fs::path(j.dir).filename() == kCuttingTest)
      return resume_run(j.id, j.dir,
                        expected_run_stamp(c.cutting, (fs::path(j.dir).parent_path() / "parameters.toml").string(), c.cutting_set),
                        {});
    const std::string params = j.dir + "/parameters.toml";
    if (!validation_done(j.dir, params, expected_validation_stamp(params, c.scenarios, c.reference, lab_labels))) return false;
    const auto v = read_validation(j.dir);
    for (const auto& t : stem::lab_tests())
      for (const auto& l : labels)
        if (l == t.label && !v.count(t.name)) return false;
    return true;
  };
  const auto outcome = execute_jobs(todo, done, jobs, job_list, "simulations", cut ? "runs (validations and cuts)" : "validations", command);
  if (!outcome) return false;
  for (size_t k = 0; k < outcome->size(); ++k) {
    const auto& o = (*outcome)[k];
    if (o.exit_code != 0)
      throw sim::UserError("simulation " + o.id + " failed: see " + todo[k].dir + "/job.log");
    if (!o.resumed && fs::path(todo[k].dir).filename() != kCuttingTest)
      stamp_validation(todo[k].dir, todo[k].dir + "/parameters.toml");
  }
  return true;
}

std::map<std::string, calibration::Curve> read_simulated_curves(const std::string& dir) {
  std::map<std::string, calibration::Curve> out;
  for (const auto& row : read_validation_csv(dir + "/validation.csv")) {
    const std::string& test = row.test;
    if (!stem::find_lab_test(test)) continue;
    const std::string path = dir + "/" + row.run_dir + "/curve.csv";
    const calibration::CsvTable c = calibration::read_csv_table(path);
    const auto& cols = stem::lab_curve_columns();
    calibration::Curve cu;
    cu.displacement = read_curve_column(c, sim::curve_column(cols, "displacement"));
    cu.force = read_curve_column(c, sim::curve_column(cols, "force"));
    out[test] = std::move(cu);
  }
  if (const std::string cut = dir + "/" + kCuttingTest; fs::exists(cut + "/curve.csv")) out[kCuttingTest] = cutting_curve(cut);
  return out;
}

calibration::Curve cutting_curve(const std::string& run_dir) {
  const auto summary = read_summary_csv(run_dir);
  const auto st = summary.find("status");
  if (st == summary.end() || st->second != "complete")
    throw sim::UserError(run_dir + "/summary.csv: the cut did not run to its end (see " + run_dir + "/job.log)");
  const auto fc = summary.find("first_contact_time");
  const double t0 = fc == summary.end() || fc->second.empty() ? NAN : std::stod(fc->second);
  if (!std::isfinite(t0))
    throw sim::UserError(run_dir + "/summary.csv: first_contact_time: none (the blade never touched the stem)");
  const calibration::CsvTable t = calibration::read_csv_table(run_dir + "/curve.csv");
  const auto& cols = machine::cutting_curve_columns();
  const std::vector<double> time = read_curve_column(t, sim::curve_column(cols, "time"));
  const std::vector<double> travel = read_curve_column(t, sim::curve_column(cols, "travel"));
  const std::vector<double> sensor = read_curve_column(t, sim::curve_column(cols, "sensor_force"));
  // From the last record before first contact (the sensor at rest), the travel counted from there:
  // a measured cut's F-x starts where the blade meets the stem.
  size_t k0 = 0;
  while (k0 + 1 < time.size() && time[k0 + 1] <= t0) ++k0;
  calibration::Curve cu;
  for (size_t k = k0; k < time.size(); ++k) {
    cu.displacement.push_back(travel[k] - travel[k0]);
    cu.force.push_back(sensor[k]);
  }
  return cu;
}

calibration::DiagnosisInput diagnosis_input(const GapConfig& c, const std::vector<GapSimulation>& sims,
                                            const std::map<std::string, std::vector<double>>& base_values) {
  calibration::DiagnosisInput in;
  in.base = read_simulated_curves(sims.front().dir);
  in.context = test_contexts(c);
  in.effects = c.effects;
  in.base_values = base_values;
  in.features = c.features;
  in.default_cv = c.default_cv;
  for (const auto& s : sims)
    if (!s.effect.empty()) in.levels[s.effect].push_back({s.values, read_simulated_curves(s.dir)});
  return in;
}

std::optional<calibration::Diagnosis> diagnose_with_checks(const GapConfig& c, calibration::DiagnosisInput& in,
                                                           const std::string& cache, const std::vector<std::string>& labels,
                                                           int jobs, const std::string& job_list, const std::string& command,
                                                           const std::string& tag) {
  calibration::Diagnosis d = calibration::diagnose(in);
  std::vector<calibration::SimulatorCheck> records;  // every check, what the surrogate said there and what the simulator gave
  for (int round = 1; round <= c.checks; ++round) {
    std::vector<GapSimulation> checks;
    std::vector<calibration::SimulatorCheck> proposed;
    // Every material effect that lowers the misfit at all, not only the best few: a surrogate's
    // error can rank the true effect low (a softening fitted between brittle and its prior's
    // end), and only its check can lift it.
    for (const auto& f : d.ranked) {
      const calibration::EffectInfo& e = calibration::require_effect(f.name, c.file);
      if (e.kind != calibration::EffectKind::material || !(f.evidence > 0)) continue;
      std::vector<double> v;
      for (size_t k = 0; k < e.parameters.size(); ++k) v.push_back(f.parameters[k].value / e.parameters[k].to_unit);
      // the optimum is (within 1 % of the prior's span in every parameter) a simulated point already
      auto near = [&](const std::vector<double>& w) {
        for (size_t k = 0; k < w.size(); ++k) {
          const auto& ep = e.parameters[k];
          const double span = std::abs(calibration::to_coordinate(ep.coordinate, ep.prior_hi) -
                                       calibration::to_coordinate(ep.coordinate, ep.prior_lo));
          const double a = calibration::to_coordinate(ep.coordinate, w[k]), b = calibration::to_coordinate(ep.coordinate, v[k]);
          if (!(a == b) && !(std::abs(a - b) <= kCheckTolerance * span)) return false;
        }
        return true;
      };
      bool known = near(in.base_values.at(e.name));
      for (const auto& lv : in.levels[e.name]) known = known || near(lv.values);
      if (known) continue;
      checks.push_back(effect_simulation(c, cache, labels, e, v, tag + "check " + std::to_string(round) + " " + level_id(e, v)));
      proposed.push_back({e.name, round, f.parameters, f.misfit_after, NAN});
    }
    if (checks.empty()) break;
    if (!run_simulations(c, checks, labels, jobs, job_list, command)) return std::nullopt;
    for (size_t k = 0; k < checks.size(); ++k) {
      const auto& s = checks[k];
      in.levels[s.effect].push_back({s.values, read_simulated_curves(s.dir)});
      proposed[k].simulated_misfit = calibration::misfit_of_curves(in.levels[s.effect].back().curves, in);
      records.push_back(proposed[k]);
    }
    d = calibration::diagnose(in);
  }
  d.checks = records;
  return d;
}

std::vector<std::string> labels_of(const std::vector<std::string>& names) {
  std::vector<std::string> labels;
  for (const auto& t : stem::lab_tests())
    if (std::find(names.begin(), names.end(), t.name) != names.end()) labels.push_back(t.label);
  if (std::find(names.begin(), names.end(), kCuttingTest) != names.end()) labels.push_back(kCuttingTest);
  return labels;
}

std::vector<std::string> available_tests(const GapConfig& c) {
  std::vector<std::string> names;
  for (const auto& t : stem::lab_tests())
    if (fs::exists(c.scenarios + "/" + t.label + ".toml")) names.push_back(t.name);
  if (!c.cutting.empty()) names.push_back(kCuttingTest);
  return names;
}

std::string scenarios_description(const GapConfig& c, bool with_cut) {
  std::string s = "scenarios " + c.scenarios;
  if (!with_cut || c.cutting.empty()) return s;
  s += "; the cut: " + c.cutting;
  for (const auto& kv : c.cutting_set) s += " --set " + kv;
  return s;
}

double size_exponent(const std::string& test) {
  if (test == kCuttingTest) return kCuttingSizeExponent;
  const stem::LabTestInfo* info = stem::find_lab_test(test);
  if (!info) throw std::logic_error("size_exponent: unknown test " + test);
  return info->size_exponent;
}

std::string size_exponent_why(const std::string& test) {
  if (test == kCuttingTest) return kCuttingSizeExponentWhy;
  const stem::LabTestInfo* info = stem::find_lab_test(test);
  if (!info) throw std::logic_error("size_exponent_why: unknown test " + test);
  return info->size_exponent_why;
}

std::map<std::string, calibration::TestContext> test_contexts(const GapConfig& c) {
  std::map<std::string, calibration::TestContext> out;
  for (const auto& t : stem::lab_tests())
    out[t.name] = {c.rig_speed.at(t.name), c.reference_speed, t.size_exponent, true};
  // The bench's sensor is part of the simulated bench (machine/, a spring-damper between drive
  // and carriage): the tester's load-cell lag is not laid over it again.
  out[kCuttingTest] = {c.rig_speed.at(kCuttingTest), c.reference_speed, kCuttingSizeExponent, false};
  return out;
}

}  // namespace studies
