#pragma once
// Least-squares response surfaces and their analysis of variance, as Design-Expert reports
// them: main-effect (linear) or full quadratic models in coded factors; partial (type III)
// sums of squares per term, F and p values (Boost.Math's F distribution), R^2, adjusted and
// predicted R^2 (PRESS), lack of fit against pure error where runs are replicated, the
// coefficient of variation, and the standardised effects of a Pareto chart.
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace calibration {

// linear: main effects; interaction: main effects and two-factor interactions (what a
// two-level design estimates); quadratic: those and the squares.
enum class ModelKind { linear, interaction, quadratic };
const char* model_kind_name(ModelKind k);

// A term: the product of the listed factor columns (empty = intercept; {i, i} = square), or
// the curvature indicator of a two-level design with centre runs (1 at the centre, else 0).
struct Term {
  std::vector<int> factors;
  std::string name;  // "kn", "kn*ks", "kn^2" (table5's naming), "intercept", "curvature"
  bool curvature = false;
  double value(const std::vector<double>& x) const;
};
std::vector<Term> model_terms(const std::vector<std::string>& factors, ModelKind kind);

struct AnovaRow {
  std::string source;  // a term's name, or model, residual, lack_of_fit, pure_error, total
  double sum_of_squares = 0, df = 0, mean_square = 0;
  double F = std::numeric_limits<double>::quiet_NaN(), p = std::numeric_limits<double>::quiet_NaN();
};

struct Fit {
  std::vector<std::string> factors;
  std::vector<Term> terms;
  Eigen::VectorXd coef, std_error, t;  // per term
  std::vector<AnovaRow> anova;         // model, terms..., residual, [lack_of_fit, pure_error], total
  double r2 = 0, adj_r2 = 0, pred_r2 = 0, press = 0, cv_percent = 0, std_dev = 0, mean = 0;
  double t_limit = 0;  // two-sided 5 % t value at the residual df (Pareto chart limit)
  int n = 0, p = 0;
  double predict(const std::vector<double>& coded) const;
  const AnovaRow& row(const std::string& source) const;
};

// X: runs x factors (coded), y: response. Throws sim::UserError when the model cannot be
// estimated (fewer runs than terms, or a singular design). A linear model of a table with both
// centre runs and other runs gets a `curvature` term, as Design-Expert reports it for
// screening designs: the centre runs' departure from the plane, kept out of the residual.
// `curvature = false` leaves the curvature in the residual (for a deterministic simulator,
// whose repeated centre runs are identical: there the curvature term would leave no residual).
Fit fit_response_surface(const std::vector<std::string>& factors, const std::vector<std::vector<double>>& X,
                         const std::vector<double>& y, ModelKind kind, bool curvature = true);

// Writes <prefix>coefficients.csv (term,estimate,std_error,t), <prefix>anova.csv
// (source,sum_of_squares,df,mean_square,F,p) and <prefix>statistics.csv (quantity,value), e.g.
// prefix "out/" or "out/peak_".
void write_fit_files(const Fit& fit, const std::string& prefix);

// A CSV table of coded factor columns and a response column (a "run" column is ignored).
struct Table {
  std::vector<std::string> factors;
  std::vector<std::vector<double>> X;
  std::vector<double> y;
};
Table read_design_table(const std::string& path, const std::string& response);

}  // namespace calibration
