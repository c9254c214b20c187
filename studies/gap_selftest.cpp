// stemcut gap selftest FILE.toml --cases N --seed S (docs/gap.md, "The blind self-test"): N
// measured sets made by the simulator itself, each with one effect of the file's library (or
// none: the first case) switched on at a magnitude drawn from its prior, with specimen scatter
// and measurement noise; the diagnosis runs on each without being told which. The effect levels
// are simulated once for all cases; each case's true stem is one more simulation (a base with a
// scatter of its own: one per specimen, draws that no diagnosis simulation is; truth_simulations).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <toml++/toml.h>

#include "studies/calibration_runs.hpp"
#include "studies/studies.hpp"
#include "studies/gap_report.hpp"
#include "studies/gap_setup.hpp"
#include "calibration/diagnosis.hpp"
#include "calibration/gap_map.hpp"
#include "calibration/gap_power.hpp"
#include "calibration/simulator_spread.hpp"
#include "calibration/synthetic_data.hpp"
#include "sim/units.hpp"
#include "stem/lab_registry.hpp"

namespace studies {

namespace fs = std::filesystem;

namespace {

struct Case {
  const calibration::EffectInfo* truth = nullptr;  // nullptr: none
  std::vector<double> values;                       // SI, one per parameter (per-test effects: the same for every test)
  std::vector<int> sims;                            // indices of its true stems' simulations (truth_simulations)
};

// The specimen's nominal diameter from its scenario (stem.diameter, or the dog-bone's neck).
double nominal_diameter(const std::string& scenario, bool dogbone) {
  const toml::table t = parse_scenario(scenario);
  const char* key = dogbone ? "dogbone.neck_diameter" : "stem.diameter";
  const auto v = t.at_path(key).value<std::string>();
  if (!v) throw sim::UserError(scenario + ": " + key + " (a quantity such as \"6 mm\") is needed by the self-test");
  return sim::parse_quantity(*v, sim::Dim::length);
}

std::string values_text(const calibration::EffectInfo& e, const std::vector<double>& v) {
  std::string s;
  for (size_t k = 0; k < v.size(); ++k)
    s += (k ? "; " : "") + e.parameters[k].name + " = " + sim::fmt("%.4g", v[k] * e.parameters[k].to_unit) +
         (e.parameters[k].unit == "-" ? "" : " " + e.parameters[k].unit);
  return s;
}

// The case's signal and the gap test's power for it (calibration/gap_power.hpp). The true stems'
// features without specimen scatter or noise (the mean over the draws) stand for the measured
// values; the signal is the base's misfit against them, on the case's own scales (which also
// hold the simulator's spread, so J is not a plain non-central chi-square). The power counts
// the chi-square route and the smooth-effect route (each one-parameter transform on a grid of
// kPowerGridPoints across its prior), not the far-off feature's, so it is a lower bound on the
// answer's chance of seeing a gap.
constexpr int kPowerGridPoints = 41;
struct Signal {
  double J = NAN, power = NAN;
};
Signal case_signal(const std::vector<std::map<std::string, calibration::Curve>>& draws, const calibration::DiagnosisInput& in,
                   const calibration::Prediction& base, const calibration::CurveFeatureSettings& settings,
                   double threshold, std::uint64_t seed) {
  const calibration::FeatureMean mean = calibration::simulator_mean(draws, settings);
  std::vector<calibration::Observation> truth;
  for (calibration::Observation o : in.observations) {
    const auto t = mean.find(o.test);
    if (t == mean.end() || !t->second.count(o.feature)) continue;
    o.measured = t->second.at(o.feature);
    truth.push_back(o);
  }
  return {calibration::misfit(base, truth),
          calibration::gap_test_power(base, truth, threshold, calibration::transform_profiles(in, kPowerGridPoints), 2000, seed)};
}

}  // namespace

int gap_selftest(const GapSelftestArgs& a) {
  const GapConfig c = read_gap_config(a.batch.file);
  if (c.effects.empty()) throw sim::UserError(a.batch.file + ": effects.try: the self-test needs an effect library");
  const std::vector<std::string> names = available_tests(c);
  const std::vector<std::string> labels = labels_of(names);
  if (labels.empty()) throw sim::UserError(a.batch.file + ": gap.scenarios: " + c.scenarios + ": no lab scenario");
  std::map<std::string, double> diameter;
  for (const auto& t : stem::lab_tests())
    if (std::find(names.begin(), names.end(), t.name) != names.end())
      diameter[t.name] = nominal_diameter(c.scenarios + "/" + t.label + ".toml", t.dogbone);
  if (!c.cutting.empty()) diameter[kCuttingTest] = c.cutting_diameter;
  const std::string out = a.batch.out.empty() ? "out/gap_selftest" : a.batch.out;
  const std::string cache = a.cache.empty() ? "out/gap_cache" : a.cache;

  // The cases: the first has no effect, the others go through the library in a seeded order.
  std::mt19937_64 rng(a.seed);
  std::vector<const calibration::EffectInfo*> order = c.effects;
  std::shuffle(order.begin(), order.end(), rng);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::map<std::string, std::vector<double>> base_values;
  auto sims = plan_simulations(c, cache, labels, base_values);
  std::vector<Case> cases(a.cases);
  for (int k = 0; k < a.cases; ++k) {
    Case& cs = cases[k];
    if (k > 0) {
      cs.truth = order[(k - 1) % order.size()];
      for (const auto& ep : cs.truth->parameters) {
        const double lo = calibration::to_coordinate(ep.coordinate, ep.prior_lo),
                     hi = calibration::to_coordinate(ep.coordinate, ep.prior_hi);
        cs.values.push_back(calibration::from_coordinate(ep.coordinate, lo + (hi - lo) * u01(rng)));
      }
    }
    for (auto& s : truth_simulations(c, cache, labels, cs.truth, cs.values, k,
                                     "truth " + std::to_string(k + 1) + " " + (cs.truth ? cs.truth->name : "none"))) {
      cs.sims.push_back(static_cast<int>(sims.size()));
      sims.push_back(std::move(s));
    }
  }
  std::printf("gap selftest: %d case(s), seed %u, base %s, %zu effect(s); %zu simulation(s) in %s\n", a.cases, a.seed,
              c.params.c_str(), c.effects.size(), sims.size(), cache.c_str());
  std::fflush(stdout);
  if (!run_simulations(c, sims, labels, a.batch.jobs > 0 ? a.batch.jobs : 1, a.batch.job_list, "gap selftest " + a.batch.file))
    return 0;
  std::vector<GapSimulation> shared;  // the base and the levels, not the truths
  for (const auto& s : sims)
    if (s.id.rfind("truth ", 0) != 0) shared.push_back(s);
  calibration::DiagnosisInput in = diagnosis_input(c, shared, base_values);
  const std::map<std::string, calibration::SimulatedTest> simulated = simulated_tests(c, in.base, spread_curves(sims));

  fs::create_directories(out);
  std::ofstream csv(out + "/selftest.csv");
  csv << "case,truth,truth_values,answer,right,magnitude_error_pct,heldout_fall_pct,evidence_truth,evidence_best,intervals_holding_truth,"
         "signal_J,threshold_J,detection_power\n";
  std::map<std::string, std::map<std::string, int>> confusion;
  int right = 0, magnitude_ok = 0, magnitude_n = 0, shrink_ok = 0, shrink_n = 0, covered = 0, intervals = 0;
  std::string faint;  // the cases whose effect the gap test sees less often than not
  calibration::SyntheticSpec spec{c.specimens, c.specimen_cv, c.displacement_cv, c.noise};
  for (int k = 0; k < a.cases; ++k) {
    const Case& cs = cases[k];
    const std::string truth = cs.truth ? cs.truth->name : "none";
    // The true curves.
    std::vector<std::map<std::string, calibration::Curve>> draws;
    for (int i : cs.sims) {
      draws.push_back(read_simulated_curves(sims[i].dir));
      for (auto it = draws.back().begin(); it != draws.back().end();)  // the tests the base has
        it = in.base.count(it->first) ? std::next(it) : draws.back().erase(it);
      if (cs.truth && cs.truth->kind == calibration::EffectKind::transform)
        for (auto& [test, cu] : draws.back()) cu = calibration::apply_transform(*cs.truth, cs.values, cu, in.context.at(test));
    }
    const std::string dir = out + "/case_" + std::to_string(k + 1) + "/measured";
    fs::remove_all(dir);
    calibration::write_measured_data(calibration::synthetic_measured(draws, diameter, spec, a.seed * 1000003ull + k), dir,
                                     "stemcut gap selftest, case " + std::to_string(k + 1) + ": synthetic (the truth is in ../truth.txt)");
    std::ofstream(out + "/case_" + std::to_string(k + 1) + "/truth.txt")
        << truth << (cs.truth ? ": " + values_text(*cs.truth, cs.values) : "") << "\n";
    // The diagnosis, blind: the measured set read back as a user's would be.
    const calibration::MeasuredData measured = calibration::read_measured_data(dir, names);
    const auto rows = calibration::gap_map(measured, simulated, c.features);
    calibration::DiagnosisInput ci = in;
    ci.observations = calibration::observations_from_gap_map(rows, c.default_cv);
    const auto checked = diagnose_with_checks(c, ci, cache, labels, a.batch.jobs > 0 ? a.batch.jobs : 1, a.batch.job_list,
                                              "gap selftest " + a.batch.file, "case " + std::to_string(k + 1) + " ");
    if (!checked) return 0;  // a job list of the checks was written
    const calibration::Diagnosis& d = *checked;
    const Signal sg = case_signal(draws, ci, d.base_prediction, c.features, d.threshold, a.seed * 7919ull + k);
    const double signal = sg.J, power = sg.power;
    if (cs.truth && power < 0.5)
      faint += (faint.empty() ? "" : ", ") + std::to_string(k + 1) + " (" + truth + ": signal " + sim::fmt("%.3g", signal) +
               ", power " + sim::fmt("%.2f", power) + ")";
    write_diagnosis(out + "/case_" + std::to_string(k + 1), ci, d, "Self-test case " + std::to_string(k + 1) + " (blind).");
    bool ok = d.answer == truth;
    if (!ok && d.answer_members.size() == 2)
      ok = d.answer_members[0] == truth || d.answer_members[1] == truth;  // a tie of two that names it
    right += ok;
    confusion[truth][d.answer]++;
    // The magnitude recovered and the held-out shrink, of the true effect's own fit.
    double mag = NAN, fall = NAN, ev_truth = NAN;
    int covers = 0, fitted = 0;  // the true effect's parameters, and those whose interval holds the truth
    if (cs.truth)
      for (const auto& f : d.ranked)
        if (f.name == truth) {
          mag = 0;
          for (const auto& p : f.parameters) {
            int idx = 0;
            while (cs.truth->parameters[idx].name != p.name) ++idx;
            const auto& ep = cs.truth->parameters[idx];
            const double t = cs.values[idx] * ep.to_unit;
            // A transform's magnitude is its distance from "absent" (a diameter scale 1.027 is a
            // 2.7 % effect, not 102.7 %); a material parameter's, its value (a ratio, a shape).
            const double size = cs.truth->kind == calibration::EffectKind::transform ? t - ep.none * ep.to_unit : t;
            mag = std::max(mag, 100 * std::abs(p.value - t) / std::abs(size));
            const double slack = 1e-9 * std::abs(t);
            ++fitted;
            covers += std::isfinite(p.lo) && p.lo - slack <= t && t <= p.hi + slack;
          }
          fall = f.heldout_before > 0 ? 100 * (f.heldout_before - f.heldout_after) / f.heldout_before : NAN;
          ev_truth = f.evidence;
        }
    if (std::isfinite(mag)) {
      ++magnitude_n;
      magnitude_ok += mag <= 25;
      covered += covers;
      intervals += fitted;
    }
    if (std::isfinite(fall)) {
      ++shrink_n;
      shrink_ok += fall >= 60;
    }
    csv << k + 1 << "," << truth << ",\"" << (cs.truth ? values_text(*cs.truth, cs.values) : "") << "\"," << d.answer
        << "," << (ok ? 1 : 0) << "," << sim::fmt("%.1f", mag) << "," << sim::fmt("%.1f", fall) << "," << sim::fmt("%.2f", ev_truth)
        << "," << sim::fmt("%.2f", d.ranked.empty() ? NAN : d.ranked.front().evidence) << ","
        << (std::isfinite(mag) ? std::to_string(covers) + " of " + std::to_string(fitted) : "") << ","
        << sim::fmt("%.4g", signal) << "," << sim::fmt("%.4g", d.threshold) << "," << sim::fmt("%.3f", power) << "\n";
    std::printf("  case %d: truth %s%s -> answer %s (%s)%s; signal J %.4g, the gap test %s %.2f\n", k + 1, truth.c_str(),
                cs.truth ? (" (" + values_text(*cs.truth, cs.values) + ")").c_str() : "", d.answer.c_str(),
                ok ? "right" : "WRONG",
                std::isfinite(mag) ? sim::fmt(", magnitude off by %.1f %%", mag).append(sim::fmt(", held-out misfit %+.0f %%", -fall)).c_str() : "",
                signal, cs.truth ? "sees it with power" : "alarms falsely at the rate", power);
    std::fflush(stdout);
  }
  std::ostringstream md;
  md << "# stemcut gap selftest\n\n" << a.cases << " case(s), seed " << a.seed << ", base " << c.params << " ("
     << scenarios_description(c, !c.cutting.empty()) << "); " << c.specimens << " specimens per test, specimen scatter " << sim::fmt("%.0f", 100 * c.specimen_cv)
     << " % (force) and " << sim::fmt("%.0f", 100 * c.displacement_cv) << " % (displacement), force noise "
     << sim::fmt("%.1f", 100 * c.noise) << " % of the peak. The simulator's own spread: " << spread_description(c)
     << ". Each case's true stem: " << truth_description(c) << ".\n\n";
  md << "- right effect first: " << right << " of " << a.cases << " (target: 9 of 10)\n";
  md << "- magnitude within 25 %: " << magnitude_ok << " of " << magnitude_n << "\n";
  md << "- held-out misfit down by >= 60 %: " << shrink_ok << " of " << shrink_n << "\n";
  md << "- the fitted interval holds the truth: " << covered << " of " << intervals
     << " parameters (a profile interval of Delta J = 1: about 68 % expected where the misfit is a chi-square)\n";
  md << "- effects these data show less often than not (the signal: the base's misfit against the true stems without "
        "specimen scatter or noise; the power: the share of 2,000 draws of the measured means about the truth, each by "
        "its standard error and correlated as the specimens' features are, in which the gap test fires: J_base beyond "
        "the gap's threshold, or a transform of the curve with evidence >= 6 on a grid of its prior; for "
        "the no-effect case, its false-alarm rate): "
     << (faint.empty() ? std::string("none") : faint) << "\n\n";
  md << "Confusion (rows: truth; columns: answer):\n\n| truth | answers |\n|---|---|\n";
  for (const auto& [t, row] : confusion) {
    md << "| " << t << " |";
    for (const auto& [ans, n] : row) md << " " << ans << " x" << n << ";";
    md << " |\n";
  }
  md << "\nPer case: selftest.csv; each case's data, truth and diagnosis in case_<k>/.\n";
  std::ofstream(out + "/selftest.md") << md.str();
  std::printf("\n%s\nwrote %s/selftest.csv, selftest.md\n", md.str().c_str(), out.c_str());
  return 0;
}

}  // namespace studies
