#include "calibration/gap_map.hpp"

#include <cmath>
#include <cstdio>

#include "calibration/sample_correlation.hpp"

namespace calibration {

const std::vector<std::pair<std::string, std::string>>& gap_features() {
  static const std::vector<std::pair<std::string, std::string>> f = {
      {"toe", "mm"},           {"initial_slope", "N/mm"}, {"linear_slope", "N/mm"}, {"peak", "N"},
      {"displacement_at_peak", "mm"}, {"drops", "-"},     {"residual", "N"},        {"energy_to_peak", "mJ"},
      {"scatter_cv", "%"},     {"diameter_exponent", "-"}};
  return f;
}

PowerFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  PowerFit p{NAN, NAN};
  const int n = static_cast<int>(std::min(x.size(), y.size()));
  if (n < 3) return p;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int k = 0; k < n; ++k) {
    const double lx = std::log(x[k]), ly = std::log(y[k]);
    sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly;
  }
  const double vx = sxx - sx * sx / n;
  if (!(vx > 1e-12)) return p;
  p.exponent = (sxy - sx * sy / n) / vx;
  const double a = (sy - p.exponent * sx) / n;
  double rss = 0;
  for (int k = 0; k < n; ++k) {
    const double r = std::log(y[k]) - a - p.exponent * std::log(x[k]);
    rss += r * r;
  }
  p.standard_error = std::sqrt(rss / (n - 2) / vx);
  return p;
}

std::vector<GapRow> gap_map(const MeasuredData& measured, const std::map<std::string, SimulatedTest>& simulated,
                            const CurveFeatureSettings& settings) {
  std::vector<GapRow> rows;
  for (const auto& [test, specimens] : measured.tests) {
    const auto it = simulated.find(test);
    if (it == simulated.end()) continue;
    const SimulatedTest& st = it->second;
    const CurveFeatures sim = curve_features(st.displacement, st.force, settings);
    // The measured specimens' features: from the columns where given, else from their curves.
    std::map<std::string, std::vector<double>> values;
    std::vector<std::map<std::string, double>> per_specimen;  // of the specimens (not a summary row)
    std::vector<double> diameters, peaks;
    bool summary = false;
    double summary_sd = NAN;
    for (const auto& s : specimens) {
      if (s.summary) {
        summary = true;
        summary_sd = s.peak_sd;
      } else {
        diameters.push_back(s.diameter);
        peaks.push_back(s.peak);
      }
      values["peak"].push_back(s.peak);
      std::map<std::string, double> own;
      if (!s.summary && std::isfinite(s.peak)) own["peak"] = s.peak;
      CurveFeatures c{};
      if (s.has_curve) {
        c = curve_features(s.curve.displacement, s.curve.force, settings);
      }
      auto add = [&](const char* name, double column, double from_curve) {
        const double v = std::isfinite(column) ? column : (s.has_curve ? from_curve : NAN);
        if (std::isfinite(v)) {
          values[name].push_back(v);
          own[name] = v;
        }
      };
      add("linear_slope", s.slope * 1e-3, c.linear_slope * 1e-3);
      add("displacement_at_peak", s.displacement_at_peak * 1e3, c.displacement_at_peak * 1e3);
      if (s.has_curve) {
        add("toe", NAN, c.toe * 1e3);
        add("initial_slope", NAN, c.initial_slope * 1e-3);
        add("drops", NAN, c.drops);
        add("residual", NAN, c.residual);
        add("energy_to_peak", NAN, c.energy_to_peak * 1e3);
      }
      if (!s.summary) per_specimen.push_back(std::move(own));
    }
    std::map<std::string, double> sim_value = feature_values(sim);
    sim_value["scatter_cv"] = 100 * st.peak_cv;
    sim_value["diameter_exponent"] = st.diameter_exponent;
    for (const auto& [feature, unit] : gap_features()) {
      GapRow r;
      r.test = test;
      r.feature = feature;
      r.unit = unit;
      r.measured = r.measured_sd = r.simulated = r.simulated_sd = r.base_draw = r.rel_error_pct = r.z = NAN;
      r.simulated = sim_value.at(feature);
      if (const auto m = st.feature_mean.find(feature); m != st.feature_mean.end() && std::isfinite(r.simulated)) {
        r.base_draw = r.simulated;
        r.simulated = m->second;
      }
      if (const auto sd = st.feature_sd.find(feature); sd != st.feature_sd.end()) r.simulated_sd = sd->second;
      std::string why_not;
      if (feature == "scatter_cv") {
        const Sample p = sample(peaks);
        if (p.n >= 3) {
          r.measured = 100 * p.sd / p.mean;
          r.measured_sd = r.measured / std::sqrt(2.0 * (p.n - 1));  // of a normal sample's CV
          r.n = p.n;
        } else {
          why_not = summary ? "published as a mean only" : "fewer than 3 specimens";
        }
        r.note = std::isfinite(r.simulated)
                     ? "simulated: the peaks' CV over the base and its spread runs (the base's own strength scatter, other seeds)"
                     : "not simulated: the base has no strength scatter of its own, or no spread runs";
      } else if (feature == "diameter_exponent") {
        const PowerFit fit = fit_power_law(diameters, peaks);
        if (std::isfinite(fit.exponent)) {
          r.measured = fit.exponent;
          r.measured_sd = fit.standard_error;  // the fit's standard error
          r.n = static_cast<int>(peaks.size());
        } else {
          why_not = summary ? "published as a mean only" : "fewer than 3 specimens or one diameter";
        }
        r.note = st.exponent_source;
      } else {
        const auto v = values.find(feature);
        const Sample s = v == values.end() ? Sample{} : sample(v->second);
        r.measured = s.mean;
        r.n = summary ? 0 : s.n;
        r.measured_sd = feature == "peak" && summary ? summary_sd : s.sd;
        if (s.n == 0)
          why_not = (feature == "linear_slope" || feature == "displacement_at_peak") ? "not measured (no column, no curves)"
                                                                                     : "not measured (no curves)";
        if (!std::isfinite(r.simulated)) r.note = "not found on the simulated curve";
      }
      if (!why_not.empty()) r.note = why_not + (r.note.empty() ? "" : "; " + r.note);
      if (std::isfinite(r.base_draw)) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "simulated: the model's mean over its strength scatter's draws (the base run: %.4g)",
                      r.base_draw);
        r.note += (r.note.empty() ? "" : "; ") + std::string(buf);
      }
      for (const auto& [other, unit2] : gap_features()) {
        (void)unit2;
        if (other == feature) continue;
        std::vector<double> x, y;
        for (const auto& sp : per_specimen) {
          const auto a = sp.find(feature), b = sp.find(other);
          if (a != sp.end() && b != sp.end()) {
            x.push_back(a->second);
            y.push_back(b->second);
          }
        }
        if (const double rho = correlation(x, y); std::isfinite(rho)) r.correlation[other] = rho;
      }
      if (std::isfinite(r.measured) && std::isfinite(r.simulated)) {
        if (r.measured != 0) r.rel_error_pct = 100 * (r.simulated - r.measured) / std::abs(r.measured);
        if (std::isfinite(r.measured_sd) && r.measured_sd > 0) r.z = (r.simulated - r.measured) / r.measured_sd;
      }
      rows.push_back(r);
    }
  }
  return rows;
}

}  // namespace calibration
