// The calibration statistics against the study's own tables (scenarios/reference/): the
// Box-Behnken fit reproduces Equation 6 and table5, the central composite fit Equation 7 and
// table6, the Plackett-Burman screening ranks k_s, R_b, k_n first; the designs are the study's.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "calibration/design.hpp"
#include "calibration/optimise.hpp"
#include "calibration/response_surface.hpp"

using namespace calibration;

namespace {

const std::string ref = "scenarios/reference/";

// table5 / table6 rows: source -> {ss, df, ms, F, p} (p "<0.0001" -> -1; blanks -> NaN)
std::map<std::string, std::vector<double>> read_anova(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  std::map<std::string, std::vector<double>> rows;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string c, name;
    std::getline(ss, name, ',');
    std::vector<double> v;
    while (std::getline(ss, c, ',')) v.push_back(c.empty() ? NAN : c == "<0.0001" ? -1.0 : std::stod(c));
    while (v.size() < 5) v.push_back(NAN);
    rows[name] = v;
  }
  return rows;
}

void check_against(const Fit& fit, const std::map<std::string, std::vector<double>>& table) {
  for (const auto& [source, v] : table) {
    const AnovaRow& r = fit.row(source);
    INFO(source << ": SS " << r.sum_of_squares << " (table " << v[0] << "), df " << r.df << ", F " << r.F << " (" << v[3]
                << "), p " << r.p << " (" << v[4] << ")");
    CHECK(std::abs(r.sum_of_squares - v[0]) <= 0.01 + 1e-9);
    CHECK(r.df == v[1]);
    if (std::isfinite(v[2])) CHECK(std::abs(r.mean_square - v[2]) <= 0.01 + 1e-9);
    if (std::isfinite(v[3])) CHECK(std::abs(r.F - v[3]) <= 0.01 + 1e-9);
    if (v[4] == -1.0) CHECK(r.p < 1e-4);
    else if (std::isfinite(v[4])) CHECK(std::abs(r.p - v[4]) <= 1e-4 + 1e-12);
  }
}

}  // namespace

TEST_CASE("Box-Behnken fit of table3 gives Equation 6 and every row of table5", "[doe]") {
  const Table t = read_design_table(ref + "table3_box_behnken.csv", "FB_N");
  const Fit fit = fit_response_surface(t.factors, t.X, t.y, ModelKind::quadratic);
  // Equation 6: F_B = 176.67 + 7.08 kn + 36.56 ks + 32.96 Rb + 10.98 kn ks + 10.13 kn Rb
  //                  - 18.15 ks Rb + 0.64 kn^2 + 2.97 ks^2 - 24.73 Rb^2
  const std::vector<double> eq6 = {176.67, 7.08, 36.56, 32.96, 10.98, 10.13, -18.15, 0.64, 2.97, -24.73};
  REQUIRE(fit.coef.size() == 10);
  for (int k = 0; k < 10; ++k) {
    INFO(fit.terms[k].name << " = " << fit.coef[k]);
    CHECK(std::abs(fit.coef[k] - eq6[k]) <= 0.01);
  }
  check_against(fit, read_anova(ref + "table5_anova_bbd.csv"));
  CHECK(fit.r2 == Approx(0.9879).margin(1e-4));  // table5's value (the text's 0.9775 is wrong)
  // three centre runs: lack of fit against pure error
  CHECK(fit.row("pure_error").df == 2);
  CHECK(fit.row("lack_of_fit").df == 3);
  CHECK(fit.adj_r2 < fit.r2);
  CHECK(fit.pred_r2 < fit.adj_r2);
}

TEST_CASE("Central composite fit of table4 gives Equation 7 and every row of table6", "[doe]") {
  const Table t = read_design_table(ref + "table4_central_composite.csv", "FB_N");
  const Fit fit = fit_response_surface(t.factors, t.X, t.y, ModelKind::quadratic);
  // Equation 7: F_B = 118.4 + 16.17 s + 15.47 t + 6.55 s t - 1.49 s^2 + 2.60 t^2
  const std::vector<double> eq7 = {118.4, 16.17, 15.47, 6.55, -1.49, 2.60};
  for (int k = 0; k < 6; ++k) {
    INFO(fit.terms[k].name << " = " << fit.coef[k]);
    CHECK(std::abs(fit.coef[k] - eq7[k]) <= 0.01);
  }
  check_against(fit, read_anova(ref + "table6_anova_ccd.csv"));
}

TEST_CASE("Plackett-Burman screening of table2 ranks k_s, R_b, k_n as the largest effects", "[doe]") {
  const Table t = read_design_table(ref + "table2_plackett_burman.csv", "FB_N");
  const Fit fit = fit_response_surface(t.factors, t.X, t.y, ModelKind::linear);
  std::vector<std::pair<double, std::string>> effects;
  for (size_t k = 1; k < fit.terms.size(); ++k)
    if (!fit.terms[k].curvature) effects.push_back({std::abs(fit.t[k]), fit.terms[k].name});
  std::sort(effects.rbegin(), effects.rend());
  INFO(effects[0].second << " " << effects[0].first << ", " << effects[1].second << " " << effects[1].first << ", "
                         << effects[2].second << " " << effects[2].first << ", next " << effects[3].second << " "
                         << effects[3].first << "; t limit " << fit.t_limit);
  CHECK(effects[0].second == "ks");
  CHECK(effects[1].second == "Rb");
  CHECK(effects[2].second == "kn");
  // The centre runs (187 N against a factorial mean of 118 N) are curvature, kept out of the
  // residual as Design-Expert does: its own term, with the factorial and centre means.
  const AnovaRow& c = fit.row("curvature");
  double yf = 0, yc = 0;
  for (int r = 0; r < 12; ++r) yf += t.y[r] / 12;
  for (int r = 12; r < 15; ++r) yc += t.y[r] / 3;
  CHECK(c.sum_of_squares == Approx(12.0 * 3.0 * (yf - yc) * (yf - yc) / 15.0).epsilon(1e-9));
  CHECK(c.p < 0.01);
  CHECK(fit.row("residual").df == 2);
  // k_s and R_b stand above the 5 % t limit (4.30 on 2 df); k_n (t = 4.0) just below it
  CHECK(effects[1].first > fit.t_limit);
  CHECK(effects[2].first < fit.t_limit);
  CHECK(effects[2].first > 3.9);
}

TEST_CASE("The designs are the study's: PB as table2, BBD as table3, rotatable CCD containing table4", "[doe]") {
  const Table t2 = read_design_table(ref + "table2_plackett_burman.csv", "FB_N");
  const Design pb = plackett_burman(t2.factors, 3);
  REQUIRE(pb.runs.size() == t2.X.size());
  for (size_t r = 0; r < pb.runs.size(); ++r) CHECK(pb.runs[r] == t2.X[r]);
  // every factor balanced: six runs high, six low
  for (size_t j = 0; j < 11; ++j) {
    double s = 0;
    for (int r = 0; r < 12; ++r) s += pb.runs[r][j];
    CHECK(s == 0);
  }
  const Table t3 = read_design_table(ref + "table3_box_behnken.csv", "FB_N");
  const Design bbd = box_behnken(t3.factors, 3);
  CHECK(std::multiset<std::vector<double>>(bbd.runs.begin(), bbd.runs.end()) ==
        std::multiset<std::vector<double>>(t3.X.begin(), t3.X.end()));
  const Table t4 = read_design_table(ref + "table4_central_composite.csv", "FB_N");
  CHECK(rotatable_alpha(2) == Approx(1.41421).margin(1e-5));
  const Design ccd = central_composite(t4.factors, 1.41421, 3);
  CHECK(ccd.runs.size() == 4 + 4 + 3);
  for (const auto& x : t4.X) CHECK(std::find(ccd.runs.begin(), ccd.runs.end(), x) != ccd.runs.end());
  const Design face = central_composite(t4.factors, 1.0, 1);
  for (const auto& x : face.runs) CHECK(std::abs(x[0]) <= 1.0);
  // coding against table1
  const auto f = read_factor_table(ref + "table1_parameter_levels.csv");
  REQUIRE(f.size() == 11);
  CHECK(f[6].symbol == "kn");
  CHECK(f[6].decode(1) == Approx(1e10));
  CHECK(f[6].decode(0) == Approx(5.5e9));
  CHECK(f[6].encode(9.68e9) == Approx((9.68 - 5.5) / 4.5));
  CHECK(f[10].decode(-1) == Approx(0.9e-3));
}

TEST_CASE("Optimisation to a target finds the family of settings that give it, inside the box", "[doe]") {
  const Table t = read_design_table(ref + "table3_box_behnken.csv", "FB_N");
  const Fit fit = fit_response_surface(t.factors, t.X, t.y, ModelKind::quadratic);
  const auto sols = solve_for_target(fit, 115.67);
  CHECK(sols.size() > 5);
  for (const auto& s : sols) {
    CHECK(s.predicted == Approx(115.67).margin(1e-5));
    for (double c : s.coded) CHECK(std::abs(c) <= 1.0 + 1e-12);
  }
  // unreachable target: no solution rather than a wrong one
  CHECK(solve_for_target(fit, 1000.0).empty());
}
