#include "calibration/response_surface.hpp"

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "calibration/csv.hpp"
#include "sim/types.hpp"

namespace calibration {

std::vector<Term> model_terms(const std::vector<std::string>& f, ModelKind kind) {
  std::vector<Term> t{{{}, "intercept"}};
  const int k = static_cast<int>(f.size());
  for (int i = 0; i < k; ++i) t.push_back({{i}, f[i]});
  if (kind != ModelKind::linear)
    for (int i = 0; i < k; ++i)
      for (int j = i + 1; j < k; ++j) t.push_back({{i, j}, f[i] + "*" + f[j]});
  if (kind == ModelKind::quadratic)
    for (int i = 0; i < k; ++i) t.push_back({{i, i}, f[i] + "^2"});
  return t;
}

const char* model_kind_name(ModelKind k) {
  return k == ModelKind::linear ? "linear" : k == ModelKind::interaction ? "interaction" : "quadratic";
}

double Term::value(const std::vector<double>& x) const {
  if (curvature) {
    for (double c : x)
      if (c != 0) return 0.0;
    return 1.0;
  }
  double v = 1;
  for (int i : factors) v *= x[i];
  return v;
}

double Fit::predict(const std::vector<double>& x) const {
  double s = 0;
  for (size_t k = 0; k < terms.size(); ++k) s += coef[static_cast<long>(k)] * terms[k].value(x);
  return s;
}

const AnovaRow& Fit::row(const std::string& source) const {
  for (const auto& r : anova)
    if (r.source == source) return r;
  throw sim::UserError("no ANOVA row '" + source + "'");
}

namespace {

Eigen::MatrixXd model_matrix(const std::vector<Term>& terms, const std::vector<std::vector<double>>& X) {
  Eigen::MatrixXd M(static_cast<long>(X.size()), static_cast<long>(terms.size()));
  for (size_t r = 0; r < X.size(); ++r)
    for (size_t k = 0; k < terms.size(); ++k) M(static_cast<long>(r), static_cast<long>(k)) = terms[k].value(X[r]);
  return M;
}

// Residual sum of squares of the least-squares fit of y on M.
double sse_of(const Eigen::MatrixXd& M, const Eigen::VectorXd& y, Eigen::VectorXd* coef = nullptr) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(M);
  if (qr.rank() < M.cols()) throw sim::UserError("the design cannot estimate this model (singular: some terms are aliased)");
  const Eigen::VectorXd b = qr.solve(y);
  if (coef) *coef = b;
  return (y - M * b).squaredNorm();
}

double f_p_value(double F, double d1, double d2) {
  if (!(d1 > 0) || !(d2 > 0) || !std::isfinite(F)) return std::numeric_limits<double>::quiet_NaN();
  if (F <= 0) return 1.0;
  return boost::math::cdf(boost::math::complement(boost::math::fisher_f(d1, d2), F));
}

}  // namespace

Fit fit_response_surface(const std::vector<std::string>& factors, const std::vector<std::vector<double>>& X,
                         const std::vector<double>& yv, ModelKind kind, bool curvature) {
  Fit fit;
  fit.factors = factors;
  fit.terms = model_terms(factors, kind);
  if (kind == ModelKind::linear && curvature) {
    int centre = 0;
    for (const auto& x : X) centre += std::all_of(x.begin(), x.end(), [](double c) { return c == 0; });
    if (centre > 0 && centre < static_cast<int>(X.size())) {
      Term c;
      c.name = "curvature";
      c.curvature = true;
      fit.terms.push_back(c);
    }
  }
  fit.n = static_cast<int>(yv.size());
  fit.p = static_cast<int>(fit.terms.size());
  if (fit.n <= fit.p)
    throw sim::UserError("the table has " + std::to_string(fit.n) + " runs; the " +
                         std::string(model_kind_name(kind)) + " model of " +
                         std::to_string(factors.size()) + " factors needs more than " + std::to_string(fit.p));
  const Eigen::MatrixXd M = model_matrix(fit.terms, X);
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(yv.data(), fit.n);
  const double sse = sse_of(M, y, &fit.coef);
  fit.mean = y.mean();
  const double sst = (y.array() - fit.mean).square().sum();
  const double df_res = fit.n - fit.p, mse = sse / df_res;
  // standard errors: sqrt(mse (M^T M)^-1_kk); hat matrix diagonal for PRESS
  const Eigen::MatrixXd XtXi = (M.transpose() * M).inverse();
  fit.std_error = (mse * XtXi.diagonal().array()).sqrt().matrix();
  fit.t = fit.coef.cwiseQuotient(fit.std_error);
  const Eigen::VectorXd e = y - M * fit.coef;
  fit.press = 0;
  for (int r = 0; r < fit.n; ++r) {
    const double h = M.row(r) * XtXi * M.row(r).transpose();
    fit.press += std::pow(e[r] / (1 - h), 2);
  }
  fit.r2 = 1 - sse / sst;
  fit.adj_r2 = 1 - (sse / df_res) / (sst / (fit.n - 1));
  fit.pred_r2 = 1 - fit.press / sst;
  fit.std_dev = std::sqrt(mse);
  fit.cv_percent = 100 * fit.std_dev / fit.mean;
  fit.t_limit = boost::math::quantile(boost::math::complement(boost::math::students_t(df_res), 0.025));

  AnovaRow model{"model", sst - sse, static_cast<double>(fit.p - 1)};
  model.mean_square = model.sum_of_squares / model.df;
  model.F = model.mean_square / mse;
  model.p = f_p_value(model.F, model.df, df_res);
  fit.anova.push_back(model);
  // Partial (type III) sum of squares of a term: the rise of the residual when it is dropped.
  for (int k = 1; k < fit.p; ++k) {
    Eigen::MatrixXd Mr(fit.n, fit.p - 1);
    Mr << M.leftCols(k), M.rightCols(fit.p - 1 - k);
    // (rounding can leave a term that explains nothing at -1e-13: that is zero)
    double ss = sse_of(Mr, y) - sse;
    if (std::abs(ss) < 1e-12 * sst) ss = 0;
    AnovaRow r{fit.terms[k].name, ss, 1};
    r.mean_square = r.sum_of_squares;
    r.F = r.mean_square / mse;
    r.p = f_p_value(r.F, 1, df_res);
    fit.anova.push_back(r);
  }
  fit.anova.push_back({"residual", sse, df_res, mse});
  // Pure error from runs repeated at identical factor settings; lack of fit is the rest.
  std::map<std::vector<double>, std::vector<double>> groups;
  for (int r = 0; r < fit.n; ++r) groups[X[r]].push_back(yv[r]);
  double sspe = 0, dfpe = 0;
  for (const auto& [x, ys] : groups) {
    if (ys.size() < 2) continue;
    double m = 0;
    for (double v : ys) m += v;
    m /= ys.size();
    for (double v : ys) sspe += (v - m) * (v - m);
    dfpe += ys.size() - 1;
  }
  const double dflof = df_res - dfpe;
  if (dfpe > 0 && dflof > 0) {
    AnovaRow lof{"lack_of_fit", sse - sspe, dflof, (sse - sspe) / dflof};
    AnovaRow pe{"pure_error", sspe, dfpe, sspe / dfpe};
    lof.F = lof.mean_square / pe.mean_square;
    lof.p = f_p_value(lof.F, dflof, dfpe);
    fit.anova.push_back(lof);
    fit.anova.push_back(pe);
  }
  fit.anova.push_back({"total", sst, static_cast<double>(fit.n - 1)});
  return fit;
}

void write_fit_files(const Fit& fit, const std::string& prefix) {
  std::ofstream c(prefix + "coefficients.csv");
  if (!c) throw sim::UserError(prefix + "coefficients.csv: cannot write");
  c.precision(10);
  c << "term,estimate,std_error,t\n";
  for (size_t k = 0; k < fit.terms.size(); ++k) {
    const long i = static_cast<long>(k);
    c << fit.terms[k].name << "," << fit.coef[i] << "," << fit.std_error[i] << "," << fit.t[i] << "\n";
  }
  std::ofstream an(prefix + "anova.csv");
  an.precision(10);
  an << "source,sum_of_squares,df,mean_square,F,p\n";
  for (const auto& r : fit.anova) {
    an << r.source << "," << r.sum_of_squares << "," << r.df << ",";
    if (r.source != "total") an << r.mean_square;
    an << ",";
    if (std::isfinite(r.F)) an << r.F;
    an << ",";
    if (std::isfinite(r.p)) an << r.p;
    an << "\n";
  }
  std::ofstream st(prefix + "statistics.csv");
  st.precision(10);
  st << "quantity,value\nr2," << fit.r2 << "\nadj_r2," << fit.adj_r2 << "\npred_r2," << fit.pred_r2 << "\npress,"
     << fit.press << "\nstd_dev," << fit.std_dev << "\nmean," << fit.mean << "\ncv_percent," << fit.cv_percent
     << "\nt_limit," << fit.t_limit << "\n";
}

Table read_design_table(const std::string& path, const std::string& response) {
  const CsvTable d = read_csv_table(path);
  int ry = -1;
  std::vector<int> fx;
  Table t;
  for (int k = 0; k < static_cast<int>(d.header.size()); ++k) {
    if (d.header[k] == response) ry = k;
    else if (d.header[k] != "run") { fx.push_back(k); t.factors.push_back(d.header[k]); }
  }
  if (ry < 0) throw sim::UserError(path + ": no column '" + response + "' (the --response column)");
  if (t.factors.empty()) throw sim::UserError(path + ": no factor columns besides '" + response + "'");
  for (const auto& r : d.rows) {
    std::vector<double> x;
    for (int k : fx) x.push_back(d.number(r, k, true));
    t.y.push_back(d.number(r, ry, true));
    t.X.push_back(x);
  }
  return t;
}

}  // namespace calibration
