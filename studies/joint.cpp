// stemcut joint: one parameter set for the peaks and slopes of all four lab tests at once
// (docs/calibration.md, "Joint calibration"). A two-level design of validation runs, a
// surrogate per response (a fit of ln(response): power laws in the factors), NLopt on the
// surrogates for the joint optimum and for each leave-one-test-out optimum, and every optimum
// checked by the simulator itself, beside the bending-only route and the study's errors.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/format.hpp"
#include "studies/calibration_runs.hpp"
#include "studies/studies.hpp"
#include "studies/plot_script.hpp"
#include "scenario/reader.hpp"
#include "calibration/csv.hpp"
#include "calibration/design.hpp"
#include "calibration/job_queue.hpp"
#include "calibration/joint_fit.hpp"
#include "calibration/response_surface.hpp"
#include "stem/lab_registry.hpp"

namespace studies {

namespace {

namespace fs = std::filesystem;
using namespace calibration;

// The lab tests as validate names them, and their short labels (stem/lab_registry.cpp).
const std::vector<std::pair<std::string, std::string>>& lab_test_labels() {
  static const auto v = [] {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& t : stem::lab_tests()) out.emplace_back(t.name, t.label);
    return out;
  }();
  return v;
}


struct Settings {
  std::string file, dir, factors_file, base, scenarios, reference, study_targets, bending_route;
  std::vector<Factor> factors;
  int fraction = 0, centre_points = 1, jobs = 2, threads_per_run = 1, iterations = 1;
  ModelKind model = ModelKind::linear;
  std::map<std::string, double> weight;  // "bending peak", ..., "bending slope"
};

// A response of the design: a test's peak (N) or slope (N/mm).
struct Response {
  std::string test, label, quantity;  // three_point_bending, bending, peak|slope
  std::string name() const { return label + " " + quantity; }
  double of(const ValidatedTest& v) const { return quantity == "peak" ? v.simulated : v.slope; }
  Fit fit;
  int used = 0;
};

struct Point {  // a validated parameter set
  std::string id, dir, params;
  std::vector<double> coded;
  std::map<std::string, double> values;
  std::map<std::string, ValidatedTest> result;
  bool ok = false;
};

std::map<std::string, double> decode(const Settings& S, const std::vector<double>& coded) {
  std::map<std::string, double> v;
  for (size_t j = 0; j < S.factors.size(); ++j) v[S.factors[j].symbol] = S.factors[j].decode(coded[j]);
  return v;
}

Point make_point(const Settings& S, const std::string& id, const std::vector<double>& coded, const std::string& why) {
  Point p;
  p.id = id;
  p.dir = S.dir + "/" + id;
  p.coded = coded;
  p.values = decode(S, coded);
  fs::create_directories(p.dir);
  p.params = p.dir + "/parameters.toml";
  write_parameter_file(p.params, S.base, p.values,
                       "# stemcut joint (" + S.file + "): " + why + "; the rest from " + S.base + "\n");
  return p;
}

// Runs the points' validations (resuming finished ones); false when written as a job list.
bool validate_points(const Settings& S, const BatchArgs& a, std::vector<Point>& pts, const std::string& stage) {
  std::vector<Job> jobs;
  for (const auto& p : pts)
    jobs.push_back(validation_job(p.id, p.dir, p.params, S.scenarios, S.reference, S.threads_per_run, false));
  std::vector<RunStamp> stamps;
  for (const auto& p : pts) stamps.push_back(expected_validation_stamp(p.params, S.scenarios, S.reference, {}));
  auto done = [&](const Job& j) {
    for (size_t k = 0; k < pts.size(); ++k)
      if (pts[k].dir == j.dir) return validation_done(pts[k].dir, pts[k].params, stamps[k]);
    return false;
  };
  const auto outcomes = execute_jobs(jobs, done, S.jobs, a.job_list, stage, "validations of the four tests", "joint");
  if (!outcomes) return false;
  for (size_t k = 0; k < pts.size(); ++k)
    if ((*outcomes)[k].exit_code == 0 && !(*outcomes)[k].resumed) stamp_validation(pts[k].dir, pts[k].params);
  for (size_t k = 0; k < pts.size(); ++k) {
    Point& p = pts[k];
    p.ok = validation_done(p.dir, p.params, stamps[k]);
    if (p.ok) p.result = read_validation(p.dir);
  }
  return true;
}

// The study's errors (targets.csv: source_error_pct per test and quantity), in %.
std::map<std::string, double> read_study_errors(const std::string& path) {
  const calibration::CsvTable t = calibration::read_csv_table(path);
  const std::string expected = "test, quantity, source_error_pct";
  const int ct = static_cast<int>(t.require_column("test", expected)), cq = static_cast<int>(t.require_column("quantity", expected)),
            ce = static_cast<int>(t.require_column("source_error_pct", expected));
  std::map<std::string, double> out;
  for (const auto& r : t.rows) {
    const double e = t.number(r, ce, false);
    if (std::isnan(e)) continue;
    const std::string q = t.cell(r, cq);
    out[t.cell(r, ct) + " " + (q == "linear_slope" ? "slope" : q == "peak_force" ? "peak" : q)] = e;
  }
  return out;
}

}  // namespace

int joint_calibration(const BatchArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  scenario::ScenarioReader r(a.file);
  Settings S;
  S.file = a.file;
  const fs::path here = fs::path(a.file).parent_path();
  auto rel = [&](const std::string& p) { return (here / p).lexically_normal().string(); };
  S.factors_file = rel(r.string("joint.factors", std::nullopt));
  S.factors = read_factor_table(S.factors_file);
  for (const auto& f : S.factors) check_factor_symbol(S.factors_file, f.symbol);
  S.fraction = r.integer("joint.fraction", 0, 0, 4);
  S.centre_points = r.integer("joint.centre_points", 1, 0, 10);
  S.iterations = r.integer("joint.iterations", 1, 1, 10);
  const std::string model = r.choice("joint.model", std::string("linear"), {"linear", "interaction"});
  S.model = model == "linear" ? ModelKind::linear : ModelKind::interaction;
  S.base = rel(r.string("joint.base_parameters", std::nullopt));
  S.scenarios = rel(r.string("joint.scenarios", std::string(".")));
  S.reference = rel(r.string("joint.reference", std::string("reference/table7_physical_tests.csv")));
  S.study_targets = rel(r.string("joint.study_targets", std::string("reference/targets.csv")));
  if (r.has("joint.bending_route")) S.bending_route = rel(r.string("joint.bending_route", std::nullopt));
  const int file_jobs = r.integer("joint.jobs", 2, 1, 256);  // read even when --jobs overrides it (else "unknown key")
  S.jobs = a.jobs > 0 ? a.jobs : file_jobs;
  S.threads_per_run = r.integer("joint.threads_per_run", 1, 1, 256);
  std::vector<Response> resp;
  for (const auto& [test, label] : lab_test_labels())
    for (const char* q : {"peak", "slope"}) resp.push_back({test, label, q, {}, 0});
  for (const auto& re : resp)
    S.weight[re.name()] = r.number("weights." + re.label + "_" + re.quantity,
                                   re.quantity == "peak" || re.label == "bending" ? 1.0 : 0.0, scenario::Range::non_negative());
  r.check_all_used();
  for (const auto& [name, w] : S.weight)
    if (w > 0 && name.find("slope") != std::string::npos && name != "bending slope")
      throw sim::UserError(a.file + ": weights." + name.substr(0, name.find(' ')) +
                           "_slope: no physical slope is published for that test (only bending's, from its modulus); "
                           "allowed: 0");
  S.dir = a.out.empty() ? "out/joint" : a.out;
  fs::create_directories(S.dir);
  std::vector<std::string> symbols;
  for (const auto& f : S.factors) symbols.push_back(f.symbol);

  // 1. the design: a validation (all four tests) per row
  const Design d = two_level_factorial(symbols, S.fraction, S.centre_points);
  std::vector<Point> design;
  for (size_t k = 0; k < d.runs.size(); ++k) {
    char id[32];
    std::snprintf(id, sizeof id, "design/%03zu", k + 1);
    design.push_back(make_point(S, id, d.runs[k], "design row " + std::to_string(k + 1)));
  }
  std::printf("joint: %zu factors, 2^(%zu-%d) design + %d centre run(s) = %zu parameter sets; surrogates: %s models of "
              "ln(response)\n",
              symbols.size(), symbols.size(), S.fraction, S.centre_points, d.runs.size(), model.c_str());
  if (!validate_points(S, a, design, "design")) return 0;

  // 2-4, per iteration: the surrogates fitted to every validated set so far (the design, then
  // also the optima already simulated), the optima on them, each simulated.
  struct Route {
    std::string name, left_out;
    std::vector<JointOptimum> optima;
    Point point;
  };
  struct Iteration {
    std::vector<Route> routes;
    std::map<std::string, double> predicted;  // the joint optimum's surrogate responses
    size_t fitted = 0;                         // validated sets the surrogates were fitted to
  };
  std::vector<Iteration> history;
  std::vector<Point> training = design, checked;
  std::ostringstream excluded;
  std::map<std::string, double> target;
  Point bending_only;
  for (int it = 1; it <= S.iterations; ++it) {
    // a run that failed, or a test that did not fracture (its peak is then only the largest
    // force within the travel), is left out of that response's fit
    excluded.str("");
    for (auto& re : resp) {
      std::vector<std::vector<double>> X;
      std::vector<double> y;
      for (const auto& p : training) {
        if (!p.ok) continue;
        const auto f = p.result.find(re.test);
        if (f == p.result.end()) continue;
        if (!f->second.fractured || !(re.of(f->second) > 0)) {
          excluded << "- " << p.id << ": " << re.test << " did not fracture; left out of the " << re.name() << " fit\n";
          continue;
        }
        const double phys = re.quantity == "peak" ? f->second.physical : f->second.physical_slope;
        if (phys > 0) target[re.name()] = phys;
        X.push_back(p.coded);
        y.push_back(std::log(re.of(f->second)));
      }
      re.used = static_cast<int>(y.size());
      if (y.size() <= model_terms(symbols, S.model).size())
        throw sim::UserError("joint: only " + std::to_string(y.size()) + " usable runs for the " + re.name() +
                             " surrogate, too few for the " + model + " model; see the design runs' job.log in " +
                             S.dir + "/design");
      re.fit = fit_response_surface(symbols, X, y, S.model, false);
      fs::create_directories(S.dir + "/surrogates");
      write_fit_files(re.fit, S.dir + "/surrogates/" + re.label + "_" + re.quantity + "_");
    }
    for (const auto& p : training)
      if (!p.ok) excluded << "- " << p.id << ": the validation failed (excluded): " << p.dir << "/job.log\n";
    // the optima: all targets, then each test left out
    auto targets_without = [&](const std::string& left_out) {
      std::vector<JointTarget> t;
      for (const auto& re : resp)
        if (re.label != left_out && S.weight[re.name()] > 0) {
          if (!target.count(re.name()))
            throw sim::UserError("joint: no physical value for " + re.name() + " in the validations' tables");
          t.push_back({re.name(), &re.fit, target[re.name()], S.weight[re.name()]});
        }
      return t;
    };
    Iteration iter;
    iter.fitted = training.size();
    iter.routes.push_back({"joint", "", {}, {}});
    for (const auto& [test, label] : lab_test_labels()) iter.routes.push_back({"without_" + label, label, {}, {}});
    const std::string prefix = it == 1 ? "routes/" : "routes/iteration" + std::to_string(it) + "/";
    std::vector<Point> verify;
    for (auto& ro : iter.routes) {
      ro.optima = minimise_joint_misfit(targets_without(ro.left_out), static_cast<int>(symbols.size()));
      ro.point = make_point(S, prefix + ro.name, ro.optima.front().coded,
                            (ro.left_out.empty() ? "the joint optimum (all four tests)"
                                                 : "the optimum without the " + ro.left_out + " test") +
                                std::string(", iteration ") + std::to_string(it));
      verify.push_back(ro.point);
    }
    for (const auto& re : resp) iter.predicted[re.name()] = std::exp(re.fit.predict(iter.routes[0].point.coded));
    if (it == 1 && !S.bending_route.empty()) {
      bending_only.id = "routes/bending_only";
      bending_only.dir = S.dir + "/" + bending_only.id;
      fs::create_directories(bending_only.dir);
      bending_only.params = bending_only.dir + "/parameters.toml";
      write_parameter_file(bending_only.params, S.bending_route, {},
                           "# stemcut joint (" + S.file + "): the bending-only route, from " + S.bending_route + "\n");
      verify.push_back(bending_only);
    }
    // each optimum checked by the simulator
    if (!validate_points(S, a, verify, "iteration " + std::to_string(it) + ": check of the optima")) return 0;
    for (auto& ro : iter.routes)
      for (const auto& p : verify)
        if (p.id == ro.point.id) ro.point = p;
    for (const auto& p : verify) {
      if (p.id == bending_only.id) {
        bending_only = p;
        continue;
      }
      training.push_back(p);  // the next iteration's surrogates see where this one's optima led
    }
    checked.insert(checked.end(), verify.begin(), verify.end());
    history.push_back(iter);
  }
  const std::vector<Route>& routes = history.back().routes;
  const Point* bending_ptr = bending_only.ok ? &bending_only : nullptr;

  // 5. the report
  const auto study = read_study_errors(S.study_targets);
  std::ostringstream md, csv;
  md << "# stemcut joint calibration\n\nFile: " << S.file << "; factors: " << S.factors_file << "; the rest of the "
     << "parameters: " << S.base << ".\nDesign: 2^(" << symbols.size() << "-" << S.fraction << ") + " << S.centre_points
     << " centre = " << design.size() << " validations; surrogates: " << model
     << " fits of ln(response) in the coded factors; misfit J = sum w [ln(sim/phys)]^2 over";
  for (const auto& re : resp)
    if (S.weight[re.name()] > 0) md << " " << re.name() << " (w " << S.weight[re.name()] << ")";
  md << "; optimiser NLopt BOBYQA from " << static_cast<int>(std::pow(3, symbols.size())) << " starts in the box.\n\n";
  // the comparison table
  auto err_of = [&](const Point& p, const Response& re) -> std::string {
    if (!p.ok || !p.result.count(re.test)) return "failed";
    const auto& v = p.result.at(re.test);
    const double phys = re.quantity == "peak" ? v.physical : v.physical_slope;
    if (!(phys > 0)) return sim::fmt("%.4g N/mm", re.of(v));
    return sim::fmt("%+.1f %%", sim::pct(re.of(v), phys)) + (v.fractured ? "" : " (no fracture)");
  };
  md << "## Errors against the physical tests (simulated by each route's parameter set)\n\n"
     << "| response | physical | study | bending-only route | joint | left out: predicted by the other three |\n"
     << "|---|---|---|---|---|---|\n";
  csv << "response,physical,study_error_pct,bending_only_error_pct,joint_error_pct,left_out_error_pct\n";
  for (const auto& re : resp) {
    if (!target.count(re.name())) continue;
    const std::string sk = re.test + " " + re.quantity;
    const Route* lo = nullptr;
    for (const auto& ro : routes)
      if (ro.left_out == re.label) lo = &ro;
    md << "| " << re.name() << " | " << sim::fmt("%.2f", target[re.name()]) << (re.quantity == "peak" ? " N" : " N/mm")
       << " | " << (study.count(sk) ? sim::fmt("%.2f %%", study.at(sk)) : "") << " | "
       << (bending_ptr ? err_of(*bending_ptr, re) : "not run") << " | " << err_of(routes[0].point, re) << " | "
       << (lo ? err_of(lo->point, re) : "") << " |\n";
    auto num = [&](const Point* p) -> std::string {
      if (!p || !p->ok || !p->result.count(re.test)) return "";
      return sim::fmt("%.3f", sim::pct(re.of(p->result.at(re.test)), target[re.name()]));
    };
    csv << re.name() << "," << target[re.name()] << "," << (study.count(sk) ? sim::fmt("%.2f", study.at(sk)) : "") << ","
        << num(bending_ptr) << "," << num(&routes[0].point) << "," << num(lo ? &lo->point : nullptr) << "\n";
  }
  md << "\nThe study's errors are its own model's on its own specimens (targets.csv), magnitudes only. "
     << "Left out: the optimum fitted without that test, simulated, on the test it did not see.\n\n";
  // the parameter sets
  md << "## Parameter sets\n\n| route | J (surrogate) |";
  for (const auto& s : symbols) md << " " << s << " |";
  md << " at a bound of the box |\n|---|---|";
  for (size_t k = 0; k < symbols.size(); ++k) md << "---|";
  md << "---|\n";
  for (const auto& ro : routes) {
    md << "| " << ro.name << " | " << sim::fmt("%.4g", ro.optima.front().misfit) << " |";
    for (const auto& s : symbols) md << " " << sim::fmt("%.4g", ro.point.values.at(s)) << " |";
    std::string b;
    for (int j : ro.optima.front().on_bound) b += (b.empty() ? "" : ", ") + symbols[j];
    md << " " << (b.empty() ? "none" : b) << " |\n";
  }
  const std::string last = routes[0].point.id.substr(0, routes[0].point.id.rfind('/'));
  md << "\nParameter files: " << last << "/<route>/parameters.toml. Distinct local optima of the joint misfit: "
     << routes[0].optima.size() << " (" << routes[0].point.id << "/optima.csv).\n\n";
  {
    std::ofstream o(S.dir + "/" + routes[0].point.id + "/optima.csv");
    o << "misfit";
    for (const auto& s : symbols) o << "," << s;
    o << "\n";
    for (const auto& op : routes[0].optima) {
      o << op.misfit;
      for (size_t j = 0; j < symbols.size(); ++j) o << "," << S.factors[j].decode(op.coded[j]);
      o << "\n";
    }
  }
  // how the joint optimum moved, iteration by iteration: the surrogate's errors and the simulator's
  md << "## The joint route, iteration by iteration (surrogate / simulated error)\n\n| iteration | sets given to the fits |";
  for (const auto& re : resp)
    if (S.weight[re.name()] > 0) md << " " << re.name() << " |";
  md << " J surrogate / simulated |\n|---|---|";
  for (const auto& re : resp)
    if (S.weight[re.name()] > 0) md << "---|";
  md << "---|\n";
  for (size_t it = 0; it < history.size(); ++it) {
    const Point& jp = history[it].routes[0].point;
    double J_sim = 0;
    bool all = jp.ok;
    for (const auto& re : resp) {
      if (!(S.weight[re.name()] > 0)) continue;
      if (!jp.ok || !jp.result.count(re.test)) { all = false; continue; }
      const double le = std::log(re.of(jp.result.at(re.test)) / target[re.name()]);
      J_sim += S.weight[re.name()] * le * le;
    }
    md << "| " << it + 1 << " | " << history[it].fitted << " |";
    for (const auto& re : resp) {
      if (!(S.weight[re.name()] > 0)) continue;
      const double pred = sim::pct(history[it].predicted.at(re.name()), target[re.name()]);
      md << " " << sim::fmt("%+.1f %%", pred) << " / "
         << (jp.ok && jp.result.count(re.test) ? sim::fmt("%+.1f %%", sim::pct(re.of(jp.result.at(re.test)), target[re.name()]))
                                               : std::string("failed"))
         << " |";
    }
    md << " " << sim::fmt("%.3f", history[it].routes[0].optima.front().misfit) << " / "
       << (all ? sim::fmt("%.3f", J_sim) : std::string("failed")) << " |\n";
  }
  md << "\nEach iteration refits the surrogates to every validated set so far (the design and the optima "
     << "simulated before), so the next optimum is sought where the last ones led.\n\n";
  // surrogate quality and its check at the optima
  md << "## Surrogates\n\n| response | runs | R^2 | adjusted | predicted | at the joint optimum: surrogate / simulated |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& re : resp) {
    std::string chk;
    const Point& jp = routes[0].point;
    if (jp.ok && jp.result.count(re.test))
      chk = sim::fmt("%.4g", std::exp(re.fit.predict(jp.coded))) + " / " + sim::fmt("%.4g", re.of(jp.result.at(re.test)));
    md << "| " << re.name() << " | " << re.used << " | " << sim::fmt("%.4f", re.fit.r2) << " | " << sim::fmt("%.4f", re.fit.adj_r2)
       << " | " << sim::fmt("%.4f", re.fit.pred_r2) << " | " << chk << " |\n";
  }
  md << "\n";
  if (!excluded.str().empty()) md << "Excluded:\n" << excluded.str() << "\n";
  // the ratios no parameter set moved: transverse over axial strength
  md << "## What the parameter sets could not change\n\nPeak ratios over every validated set (design and optima), "
     << "against the physical ratio:\n\n| ratio | physical | simulated min | simulated max |\n|---|---|---|---|\n";
  std::vector<const Point*> all;
  for (const auto& p : design) all.push_back(&p);
  for (const auto& p : checked) all.push_back(&p);
  for (const auto& [test, label] : lab_test_labels()) {
    if (label == "bending") continue;
    double lo = 1e300, hi = -1e300, phys = 0;
    for (const Point* p : all) {
      if (!p->ok) continue;
      const auto& b = p->result.at("three_point_bending");
      const auto& t = p->result.at(test);
      if (!b.fractured || !t.fractured) continue;
      lo = std::min(lo, t.simulated / b.simulated);
      hi = std::max(hi, t.simulated / b.simulated);
      phys = t.physical / b.physical;
    }
    if (hi < lo) continue;
    md << "| " << label << " / bending | " << sim::fmt("%.3g", phys) << " | " << sim::fmt("%.3g", lo) << " | " << sim::fmt("%.3g", hi)
       << " |\n";
  }
  // the ratios move together: the sets that come nearest the physical transverse ratios, with
  // what they do to the others (the sum of the squared log errors of the three ratios, best first)
  std::vector<std::pair<double, const Point*>> nearest;
  std::map<std::string, double> phys_ratio;
  for (const Point* p : all) {
    if (!p->ok) continue;
    const auto& b = p->result.at("three_point_bending");
    double e = 0;
    bool ok = b.fractured;
    for (const auto& [test, label] : lab_test_labels()) {
      if (label == "bending") continue;
      const auto& t = p->result.at(test);
      ok = ok && t.fractured;
      phys_ratio[label] = t.physical / b.physical;
      const double le = std::log((t.simulated / b.simulated) / phys_ratio[label]);
      e += le * le;
    }
    if (ok) nearest.push_back({e, p});
  }
  std::sort(nearest.begin(), nearest.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  md << "\nThe validated sets nearest all three physical ratios at once (sum of squared log errors), best first:\n\n"
     << "| set | compression / bending | tension / bending | shear / bending |\n|---|---|---|---|\n| physical | "
     << sim::fmt("%.3g", phys_ratio["compression"]) << " | " << sim::fmt("%.3g", phys_ratio["tension"]) << " | "
     << sim::fmt("%.3g", phys_ratio["shear"]) << " |\n";
  for (size_t k = 0; k < std::min<size_t>(4, nearest.size()); ++k) {
    const Point* p = nearest[k].second;
    const double b = p->result.at("three_point_bending").simulated;
    md << "| " << p->id << " | " << sim::fmt("%.3g", p->result.at("radial_compression").simulated / b) << " | "
       << sim::fmt("%.3g", p->result.at("axial_tension").simulated / b) << " | "
       << sim::fmt("%.3g", p->result.at("shear_fracture").simulated / b) << " |\n";
  }
  // every validated set, for plots
  {
    std::ofstream o(S.dir + "/runs.csv");
    o << "id";
    for (const auto& s : symbols) o << "," << s;
    for (const auto& re : resp) o << "," << re.label << "_" << re.quantity;
    o << ",status\n";
    for (const Point* p : all) {
      o << p->id;
      for (const auto& s : symbols) o << "," << (p->values.count(s) ? sim::fmt("%.6g", p->values.at(s)) : "");
      for (const auto& re : resp)
        o << "," << (p->ok && p->result.count(re.test) ? sim::fmt("%.6g", re.of(p->result.at(re.test))) : "");
      o << "," << (p->ok ? "complete" : "failed") << "\n";
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  md << "\nWall time of this invocation: " << sim::fmt("%.1f", wall) << " s. Tables: errors.csv, runs.csv, surrogates/; plot: errors.png.\n";
  std::ofstream(S.dir + "/report.md") << md.str();
  std::ofstream(S.dir + "/errors.csv") << csv.str();
  std::printf("\n%s\nwrote %s/report.md, errors.csv, runs.csv\n", md.str().c_str(), S.dir.c_str());
  if (!draw_plots("plot_joint.py", "\"" + S.dir + "\"", "the joint calibration's plots")) return 1;
  bool all_ok = true;
  for (const auto& p : checked) all_ok = all_ok && p.ok;
  return all_ok ? 0 : 1;
}

}  // namespace studies
