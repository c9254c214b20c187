#include "studies/gap_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "studies/calibration_runs.hpp"
#include "sim/types.hpp"

namespace studies {

namespace fs = std::filesystem;

namespace {

// A value as the reports print it: "" when there is none (NaN), "inf" for no Weibull scatter.
std::string num(double v, const char* f = "%.4g") { return std::isinf(v) ? "inf" : std::isfinite(v) ? sim::fmt(f, v) : ""; }

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string point_text(const std::vector<calibration::ParameterEstimate>& at) {
  std::string s;
  for (const auto& p : at)
    s += (s.empty() ? "" : "; ") + p.name + (p.test.empty() ? "" : "[" + p.test + "]") + " = " + num(p.value) +
         (p.unit == "-" ? "" : " " + p.unit);
  return s;
}

std::string parameters_text(const calibration::EffectFit& f) { return point_text(f.parameters); }

std::string interval_text(const calibration::EffectFit& f) {
  std::string s;
  for (const auto& p : f.parameters)
    if (std::isfinite(p.lo))
      s += (s.empty() ? "" : "; ") + p.name + (p.test.empty() ? "" : "[" + p.test + "]") + " " + num(p.lo) + " to " +
           num(p.hi) + (p.unit == "-" ? "" : " " + p.unit);
  return s;
}

double fall_pct(double before, double after) { return before > 0 ? 100 * (before - after) / before : NAN; }

}  // namespace

std::string write_gap_map(const std::string& out, const std::vector<calibration::GapRow>& rows, const std::string& header,
                          const std::vector<std::string>& skipped) {
  fs::create_directories(out);
  {
    std::ofstream csv(out + "/gap_map.csv");
    csv << "test,feature,unit,measured,measured_sd,n,simulated,simulated_sd,rel_error_pct,z,note\n";
    for (const auto& g : rows)
      csv << g.test << "," << g.feature << "," << g.unit << "," << num(g.measured, "%.6g") << ","
          << num(g.measured_sd, "%.6g") << "," << g.n << "," << num(g.simulated, "%.6g") << "," << num(g.simulated_sd, "%.4g") << ","
          << num(g.rel_error_pct, "%.4g") << "," << num(g.z, "%.4g") << "," << quoted(g.note) << "\n";
    if (!csv) throw sim::UserError(out + "/gap_map.csv: cannot write");
  }
  std::ostringstream md;
  md << "# stemcut gap: where the gap lies\n\n" << header
     << " z = (simulated - measured) / measured sd (the specimens' sample sd; for the scatter, the sd of a normal "
        "sample's CV; for the exponent, the fit's standard error); sim sd: the simulator's own spread of the feature "
        "(its runs that differ only in the crack's path), which the diagnosis adds to the measured mean's uncertainty.\n\n";
  std::vector<const calibration::GapRow*> with_z, without_z;
  for (const auto& g : rows) {
    if (std::isfinite(g.z)) with_z.push_back(&g);
    else if (std::isfinite(g.rel_error_pct)) without_z.push_back(&g);
  }
  std::sort(with_z.begin(), with_z.end(), [](auto* x, auto* y) { return std::abs(x->z) > std::abs(y->z); });
  std::sort(without_z.begin(), without_z.end(),
            [](auto* x, auto* y) { return std::abs(x->rel_error_pct) > std::abs(y->rel_error_pct); });
  md << "## The largest gaps\n\n";
  for (size_t k = 0; k < std::min<size_t>(5, with_z.size()); ++k) {
    const auto& g = *with_z[k];
    md << "- " << g.test << ", " << g.feature << ": simulated " << num(g.simulated) << " " << g.unit << " against "
       << num(g.measured) << " +- " << num(g.measured_sd) << " " << g.unit << " measured (" << sim::fmt("%+.1f", g.rel_error_pct)
       << " %, z = " << sim::fmt("%+.2f", g.z) << ")\n";
  }
  for (const auto* g : without_z)
    md << "- " << g->test << ", " << g->feature << " (no measured scatter): simulated " << num(g->simulated) << " "
       << g->unit << " against " << num(g->measured) << " " << g->unit << " (" << sim::fmt("%+.1f", g->rel_error_pct) << " %)\n";
  for (const auto& s : skipped) md << "- left out: " << s << "\n";
  std::vector<std::string> tests;
  for (const auto& g : rows)
    if (std::find(tests.begin(), tests.end(), g.test) == tests.end()) tests.push_back(g.test);
  for (const auto& test : tests) {
    md << "\n## " << test
       << "\n\n| feature | measured | sd | n | simulated | sim sd | error | z | note |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& g : rows)
      if (g.test == test)
        md << "| " << g.feature << " (" << g.unit << ") | " << num(g.measured) << " | " << num(g.measured_sd) << " | "
           << g.n << " | " << num(g.simulated) << " | " << num(g.simulated_sd) << " | "
           << (std::isfinite(g.rel_error_pct) ? sim::fmt("%+.1f %%", g.rel_error_pct) : "") << " | "
           << (std::isfinite(g.z) ? sim::fmt("%+.2f", g.z) : "") << " | " << g.note << " |\n";
  }
  std::ofstream(out + "/gap_map.md") << md.str();
  return md.str();
}

const calibration::EffectFit* answer_fit(const calibration::Diagnosis& d) {
  if (d.answer_members.empty()) return nullptr;
  for (const auto& r : d.ranked)
    if (r.name == d.answer_members.front()) return &r;
  return nullptr;
}

namespace {

// The simulator's checks at the material optima (checks.csv, and a section of diagnosis.md): what
// the surrogate's misfit was there and what the simulator gave. Where the answer's own last check
// is rough, its magnitude is the surrogate's reading of a misfit that is not smooth at that scale.
void write_checks(const std::string& out, const calibration::Diagnosis& d, const calibration::EffectFit* chosen,
                  std::ostringstream& md) {
  std::ofstream csv(out + "/checks.csv");
  csv << "round,effect,point,surrogate_misfit,simulated_misfit,rough\n";
  for (const auto& c : d.checks)
    csv << c.round << "," << c.effect << "," << quoted(point_text(c.at)) << "," << num(c.surrogate_misfit) << ","
        << num(c.simulated_misfit) << "," << (calibration::check_is_rough(c, d.threshold) ? 1 : 0) << "\n";
  if (!csv) throw sim::UserError(out + "/checks.csv: cannot write");
  if (d.checks.empty()) return;
  md << "\nThe simulator's checks at the material optima (checks.csv): the misfit the surrogate gave at each "
        "fitted optimum, and the simulator's own there. Rough: the simulator's more than twice the surrogate's and "
        "beyond it by more than the chi-square threshold.\n\n"
        "| round | effect | checked at | J, surrogate | J, simulator | rough |\n|---|---|---|---|---|---|\n";
  for (const auto& c : d.checks)
    md << "| " << c.round << " | " << c.effect << " | " << point_text(c.at) << " | " << num(c.surrogate_misfit) << " | "
       << num(c.simulated_misfit) << " | " << (calibration::check_is_rough(c, d.threshold) ? "yes" : "no") << " |\n";
  const calibration::SimulatorCheck* last = nullptr;
  if (chosen)
    for (const auto& c : d.checks)
      if (c.effect == chosen->name) last = &c;
  if (last && calibration::check_is_rough(*last, d.threshold))
    md << "\n**The misfit is rough where " << chosen->name << " was fitted**: at its last check the simulator gave J "
       << num(last->simulated_misfit) << " where the surrogate gave " << num(last->surrogate_misfit)
       << ". Between simulated points a few per cent apart the crack takes another path, so the fitted "
          "magnitude and its interval are the surrogate's reading: the effect is named with confidence, its "
          "size less so than the interval says.\n";
}

}  // namespace

std::string write_diagnosis(const std::string& out, const calibration::DiagnosisInput& in, const calibration::Diagnosis& d,
                            const std::string& header) {
  fs::create_directories(out);
  const calibration::EffectFit* chosen = answer_fit(d);
  {
    std::ofstream csv(out + "/effects.csv");
    csv << "rank,effect,parameters,interval,misfit_before,misfit_after,heldout_before,heldout_after,evidence,verdict\n";
    // The first row: the answer.
    if (chosen && d.answer_members.size() == 1) {
      const auto& f = *chosen;
      csv << "answer," << f.name << "," << quoted(parameters_text(f)) << "," << quoted(interval_text(f)) << ","
          << num(f.misfit_before) << "," << num(f.misfit_after) << "," << num(f.heldout_before) << ","
          << num(f.heldout_after) << "," << num(f.evidence) << "," << quoted("the answer: " + f.verdict) << "\n";
    } else if (chosen) {
      csv << "answer," << d.answer << ",,," << num(d.base_misfit) << ",,,,," << quoted("not separable with these data; " + d.separation)
          << "\n";
    } else {
      const std::string why = d.answer == "none" ? "no significant gap: the base misfit is within chi-square 95 %, no transform of the curve is strongly "
                                                   "better than none, and no feature is far off"
                                                 : "no effect of the library explains the gap";
      csv << "answer," << d.answer << ",,," << num(d.base_misfit) << ",,,,," << quoted(why) << "\n";
    }
    int rank = 1;
    for (const auto& f : d.ranked)
      csv << rank++ << "," << f.name << "," << quoted(parameters_text(f)) << "," << quoted(interval_text(f)) << ","
          << num(f.misfit_before) << "," << num(f.misfit_after) << "," << num(f.heldout_before) << ","
          << num(f.heldout_after) << "," << num(f.evidence) << "," << quoted(f.verdict) << "\n";
    for (const auto& f : d.pairs)
      csv << "pair," << f.name << "," << quoted(parameters_text(f)) << ",," << num(f.misfit_before) << ","
          << num(f.misfit_after) << "," << num(f.heldout_before) << "," << num(f.heldout_after) << "," << num(f.evidence)
          << "," << quoted(f.verdict) << "\n";
    if (!csv) throw sim::UserError(out + "/effects.csv: cannot write");
  }
  {
    // Which test each effect mends and which it spoils: its fit's misfit test by test.
    std::ofstream csv(out + "/effects_by_test.csv");
    csv << "rank,effect,test,misfit_before,misfit_after,heldout_after\n";
    auto rows = [&](const calibration::EffectFit& f, const std::string& rank) {
      for (const auto& [t, v] : f.test_before)
        csv << rank << "," << f.name << "," << t << "," << num(v) << "," << num(f.test_after.at(t)) << ","
            << num(f.test_heldout_after.at(t)) << "\n";
    };
    int rank = 1;
    for (const auto& f : d.ranked) rows(f, std::to_string(rank++));
    for (const auto& f : d.pairs) rows(f, "pair");
    if (!csv) throw sim::UserError(out + "/effects_by_test.csv: cannot write");
  }
  // The curves to draw: base, and base plus the answer (or the best effect when there is none).
  const calibration::EffectFit* drawn = chosen ? chosen : d.ranked.empty() ? nullptr : &d.ranked.front();
  std::string level = "base";
  {
    std::ofstream csv(out + "/effect_curves.csv");
    csv << "test,curve,displacement_mm,force_N\n";
    auto put = [&](const std::map<std::string, calibration::Curve>& curves, const std::string& name) {
      for (const auto& [test, c] : curves)
        for (size_t k = 0; k < c.force.size(); ++k)
          csv << test << "," << name << "," << sim::fmt("%.6g", c.displacement[k] * 1e3) << "," << sim::fmt("%.6g", c.force[k]) << "\n";
    };
    put(in.base, "base");
    if (drawn) put(calibration::fitted_curves(in, *drawn, level), "base+" + drawn->name);
  }
  std::ostringstream md;
  md << "# stemcut gap: the diagnosis\n\n" << header << "\n\n";
  md << "Misfit J = sum of ((simulated - measured) / s)^2 over " << d.n
     << " measured features (s: the standard error of the specimens' mean, sd / sqrt(n), else " << sim::fmt("%.0f", 100 * in.default_cv)
     << " % of the measured value); evidence = the fall of J less k ln n for k fitted parameters (BIC). "
        "Held out: each feature predicted by the fit to the others.\n\n";
  md << "## 1. Where the gap lies\n\nThe base model's misfit is J = " << num(d.base_misfit) << " on " << d.n
     << " features (chi-square 95 %: " << num(d.threshold) << "): "
     << (!d.significant() ? "no significant gap"
         : d.route == calibration::GapRoute::chi_square
             ? "a significant gap"
         : d.route == calibration::GapRoute::smooth_effect
             ? "a significant gap: within chi-square 95 % over all the features, but " + d.smooth_signal +
                   ", a transform of the curve (smooth in its parameters), is strongly better than none (evidence >= 6)"
             : "a significant gap: one feature far off (its z^2 " + num(d.max_z2) + " beyond " + num(d.single_threshold) +
                   ", Student's t squared at 95 %, Bonferroni-corrected for the features) and an effect strongly better than none")
     << "; the feature farthest off against its threshold: z^2 " << num(d.max_z2) << " against " << num(d.single_threshold)
     << ". By test:";
  if (!d.ranked.empty())
    for (const auto& [t, v] : d.ranked.front().test_before) md << " " << t << " " << num(v) << ";";
  md << " (gap_map.md has it feature by feature).\n\n## 2. Which unmodelled effect\n\n";
  if (d.answer == "none") {
    md << "None: the base model is within the measured scatter; no effect is needed.\n\n";
  } else if (d.answer == "unexplained") {
    md << "Unexplained: no effect of the library brings the misfit within the measured scatter.";
    if (!d.ranked.empty())
      md << " The best, " << d.ranked.front().name << " (" << parameters_text(d.ranked.front()) << "), takes J from "
         << num(d.ranked.front().misfit_before) << " to " << num(d.ranked.front().misfit_after) << " ("
         << sim::fmt("%.0f", fall_pct(d.ranked.front().misfit_before, d.ranked.front().misfit_after)) << " % of it), evidence "
         << num(d.ranked.front().evidence) << ".";
    md << "\n\n";
  } else if (d.answer_members.size() >= 2) {
    md << "Not separable with these data: " << d.answer << " explain the gap equally well (evidence within 2 of each other); "
       << d.separation << ".\n\n";
  } else {
    md << "**" << chosen->name << "**, " << parameters_text(*chosen) << " (interval " << interval_text(*chosen)
       << "): J from " << num(chosen->misfit_before) << " to " << num(chosen->misfit_after) << ", evidence "
       << num(chosen->evidence) << ", the next best " << (d.ranked.size() > 1 ? d.ranked[1].name + " at " + num(d.ranked[1].evidence) : "none")
       << ".\n\n";
  }
  md << "| rank | effect | fitted | interval | J before | J after | held out before | held out after | evidence | verdict |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  int rank = 1;
  for (const auto& f : d.ranked)
    md << "| " << rank++ << " | " << f.name << " | " << parameters_text(f) << " | " << interval_text(f) << " | "
       << num(f.misfit_before) << " | " << num(f.misfit_after) << " | " << num(f.heldout_before) << " | "
       << num(f.heldout_after) << " | " << num(f.evidence) << " | " << f.verdict << " |\n";
  for (const auto& f : d.pairs)
    md << "| pair | " << f.name << " | " << parameters_text(f) << " |  | " << num(f.misfit_before) << " | "
       << num(f.misfit_after) << " | " << num(f.heldout_before) << " | " << num(f.heldout_after) << " | "
       << num(f.evidence) << " | " << f.verdict << " |\n";
  if (!d.ranked.empty() && d.ranked.front().test_before.size() > 1) {
    // The same fits test by test (effects_by_test.csv): where each effect takes the misfit from.
    md << "\nBy test, J after each fit (before: ";
    bool first = true;
    for (const auto& [t, v] : d.ranked.front().test_before) {
      md << (first ? "" : "; ") << t << " " << num(v);
      first = false;
    }
    md << "):\n\n| effect |";
    for (const auto& tv : d.ranked.front().test_before) md << " " << tv.first << " |";
    md << "\n|---|";
    for (size_t k = 0; k < d.ranked.front().test_before.size(); ++k) md << "---|";
    md << "\n";
    for (const auto& f : d.ranked) {
      md << "| " << f.name << " |";
      for (const auto& tv : f.test_before) md << " " << num(f.test_after.at(tv.first)) << " |";
      md << "\n";
    }
  }
  write_checks(out, d, chosen, md);
  md << "\n## 3. How far it shrinks\n\n";
  auto shrink = [&](const calibration::EffectFit& f) {
    md << "With " << f.name << ": the fitted misfit falls by " << sim::fmt("%.0f", fall_pct(f.misfit_before, f.misfit_after))
       << " %, the held-out misfit by " << sim::fmt("%.0f", fall_pct(f.heldout_before, f.heldout_after)) << " %.\n\n"
       << "| test | J before | J after (fitted) | J after (held out) |\n|---|---|---|---|\n";
    for (const auto& [t, v] : f.test_before)
      md << "| " << t << " | " << num(v) << " | " << num(f.test_after.at(t)) << " | " << num(f.test_heldout_after.at(t)) << " |\n";
    md << "\n";
  };
  if (drawn) shrink(*drawn);
  if (!d.pairs.empty() && drawn && d.pairs.front().evidence > drawn->evidence + 2) {
    md << "The pair " << d.pairs.front().name << " is clearly better than any one effect (evidence "
       << num(d.pairs.front().evidence) << " against " << num(drawn->evidence) << "):\n\n";
    shrink(d.pairs.front());
  }
  if (drawn) md << "Curves (effect_curves.csv, effect_curves.png): base and base + " << drawn->name << " (" << level << ").\n";
  std::ofstream(out + "/diagnosis.md") << md.str();
  return md.str();
}

}  // namespace studies
