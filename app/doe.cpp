// stemcut doe fit / doe design: Design-Expert's statistics for any table (docs/calibration.md).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/commands.hpp"
#include "calibration/design.hpp"
#include "calibration/optimise.hpp"
#include "calibration/response_surface.hpp"
#include "sim/types.hpp"

namespace app {

namespace {

std::string p_text(double p) {
  if (!std::isfinite(p)) return "";
  char b[32];
  if (p < 1e-4) return "<0.0001";
  std::snprintf(b, sizeof b, "%.4f", p);
  return b;
}

}  // namespace

int cmd_doe_fit(const DoeFitArgs& a) {
  using namespace calibration;
  if (a.model != "linear" && a.model != "quadratic")
    throw sim::UserError("--model " + a.model + ": allowed: linear, quadratic");
  const Table t = read_design_table(a.table, a.response);
  const Fit fit = fit_response_surface(t.factors, t.X, t.y, a.model == "linear" ? ModelKind::linear : ModelKind::quadratic);
  std::printf("%s model of %s on %zu coded factors, %d runs (%s)\n\n", a.model.c_str(), a.response.c_str(),
              t.factors.size(), fit.n, a.table.c_str());
  std::printf("%-22s %12s %12s %9s\n", "term", "estimate", "std error", "t");
  for (size_t k = 0; k < fit.terms.size(); ++k)
    std::printf("%-22s %12.4f %12.4f %9.3f\n", fit.terms[k].name.c_str(), fit.coef[static_cast<long>(k)],
                fit.std_error[static_cast<long>(k)], fit.t[static_cast<long>(k)]);
  std::printf("\n%-22s %14s %4s %14s %10s %9s\n", "source", "sum of squares", "df", "mean square", "F", "p");
  for (const auto& r : fit.anova) {
    char F[32] = "", ms[32] = "";
    if (std::isfinite(r.F)) std::snprintf(F, sizeof F, "%.4g", r.F);
    if (r.mean_square != 0) std::snprintf(ms, sizeof ms, "%.4f", r.mean_square);
    std::printf("%-22s %14.4f %4.0f %14s %10s %9s\n", r.source.c_str(), r.sum_of_squares, r.df, ms, F, p_text(r.p).c_str());
  }
  std::printf("\nR^2 %.4f   adjusted R^2 %.4f   predicted R^2 %.4f (PRESS %.4g)\n", fit.r2, fit.adj_r2, fit.pred_r2,
              fit.press);
  std::printf("std. dev. %.4g   mean %.4g   C.V. %.2f %%\n", fit.std_dev, fit.mean, fit.cv_percent);
  std::printf("Pareto: |t| of each term against the two-sided 5 %% limit t = %.4f (df %d)\n", fit.t_limit, fit.n - fit.p);
  if (a.target_set) {
    const auto sols = solve_for_target(fit, a.target, a.box);
    std::printf("\n%zu distinct settings in [-%g, %g] give %s = %g (nearest the centre first):\n", sols.size(), a.box,
                a.box, a.response.c_str(), a.target);
    for (size_t k = 0; k < std::min<size_t>(sols.size(), 12); ++k) {
      std::printf("  ");
      for (size_t j = 0; j < t.factors.size(); ++j) std::printf("%s = %+.4f  ", t.factors[j].c_str(), sols[k].coded[j]);
      std::printf("-> %.4f\n", sols[k].predicted);
    }
  }
  if (!a.out.empty()) {
    std::filesystem::create_directories(a.out);
    write_fit_files(fit, a.out + "/");
    std::printf("wrote %s/coefficients.csv, anova.csv, statistics.csv\n", a.out.c_str());
  }
  return 0;
}

int cmd_doe_design(const DoeDesignArgs& a) {
  using namespace calibration;
  const auto table = read_factor_table(a.factors);
  std::vector<Factor> use;
  if (a.only.empty()) {
    use = table;
  } else {
    for (const auto& s : a.only) {
      bool ok = false;
      for (const auto& f : table)
        if (f.symbol == s) { use.push_back(f); ok = true; }
      if (!ok) throw sim::UserError(a.factors + ": no factor '" + s + "' (--only)");
    }
  }
  std::vector<std::string> names;
  for (const auto& f : use) names.push_back(f.symbol);
  Design d;
  if (a.kind == "pb") d = plackett_burman(names, a.centre_points);
  else if (a.kind == "bbd") d = box_behnken(names, a.centre_points);
  else if (a.kind == "ff") d = two_level_factorial(names, a.fraction, a.centre_points);
  else if (a.kind == "ccd") {
    double alpha = 1.0;
    if (a.alpha == "rotatable") alpha = rotatable_alpha(static_cast<int>(names.size()));
    else if (a.alpha != "face") throw sim::UserError("--alpha " + a.alpha + ": allowed: rotatable, face");
    d = central_composite(names, alpha, a.centre_points);
  } else {
    throw sim::UserError("doe design " + a.kind + ": allowed: pb, bbd, ccd, ff");
  }
  std::FILE* out = a.out.empty() ? stdout : std::fopen(a.out.c_str(), "w");
  if (!out) throw sim::UserError(a.out + ": cannot write");
  std::fprintf(out, "run");
  for (const auto& n : names) std::fprintf(out, ",%s", n.c_str());
  for (const auto& f : use) std::fprintf(out, ",%s_value", f.symbol.c_str());
  std::fprintf(out, "\n");
  for (size_t r = 0; r < d.runs.size(); ++r) {
    std::fprintf(out, "%zu", r + 1);
    for (double c : d.runs[r]) std::fprintf(out, ",%.6g", c);
    for (size_t j = 0; j < use.size(); ++j) std::fprintf(out, ",%.6g", use[j].decode(d.runs[r][j]));
    std::fprintf(out, "\n");
  }
  if (out != stdout) {
    std::fclose(out);
    std::printf("wrote %s: %zu runs of %zu factors (coded columns, then physical values)\n", a.out.c_str(),
                d.runs.size(), names.size());
  }
  return 0;
}

}  // namespace app
