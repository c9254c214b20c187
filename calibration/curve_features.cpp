#include "calibration/curve_features.hpp"

#include <cmath>

#include "sim/types.hpp"

namespace calibration {

std::map<std::string, double> feature_values(const CurveFeatures& f) {
  return {{"toe", f.toe * 1e3},
          {"initial_slope", f.initial_slope * 1e-3},
          {"linear_slope", f.linear_slope * 1e-3},
          {"peak", f.peak},
          {"displacement_at_peak", f.displacement_at_peak * 1e3},
          {"drops", static_cast<double>(f.drops)},
          {"residual", f.residual},
          {"energy_to_peak", f.energy_to_peak * 1e3}};
}

CurveFeatures curve_features(const std::vector<double>& d, const std::vector<double>& f, const CurveFeatureSettings& s) {
  if (d.size() != f.size() || d.size() < 2) throw sim::UserError("a curve needs displacement and force of equal length >= 2");
  CurveFeatures c;
  const int n = static_cast<int>(f.size());
  int ip = 0;
  for (int k = 1; k < n; ++k)
    if (f[k] > f[ip]) ip = k;
  c.peak = f[ip];
  c.displacement_at_peak = d[ip] - d[0];
  // The linear phase, as stem::analyse_curve takes it: the rising branch from where the force
  // first reaches linear_lo x peak to where it first reaches linear_hi x peak.
  int a = -1, b = -1;
  for (int k = 0; k <= ip; ++k) {
    if (a < 0 && f[k] >= s.linear_lo * c.peak) a = k;
    if (f[k] >= s.linear_hi * c.peak) {
      b = k;
      break;
    }
  }
  c.linear_slope = c.initial_slope = c.toe = NAN;
  if (a >= 0 && b > a) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const int m = b - a + 1;
    for (int k = a; k <= b; ++k) {
      sx += d[k];
      sy += f[k];
      sxx += d[k] * d[k];
      sxy += d[k] * f[k];
    }
    const double den = m * sxx - sx * sx;
    if (den > 0) {
      c.linear_slope = (m * sxy - sx * sy) / den;
      const double intercept = (sy - c.linear_slope * sx) / m;
      if (c.linear_slope > 0) c.toe = std::max(0.0, -intercept / c.linear_slope - d[0]);
    }
    if (d[a] > d[0]) c.initial_slope = (f[a] - f[0]) / (d[a] - d[0]);
  }
  for (int k = 1; k <= ip; ++k) c.energy_to_peak += 0.5 * (f[k] + f[k - 1]) * (d[k] - d[k - 1]);
  // A drop: the force falls more than drop_fraction x peak below a local maximum. One descent
  // counts once, however long; a new one can start only after the force has risen again by a
  // quarter of that (hysteresis, so that noise on a falling branch is not a staircase).
  const double fall = s.drop_fraction * c.peak, rebound = 0.25 * fall;
  bool falling = false;
  double top = f[0], bottom = f[0];
  for (int k = 1; k < n; ++k) {
    if (!falling) {
      top = std::max(top, f[k]);
      if (f[k] < top - fall) {
        ++c.drops;
        falling = true;
        bottom = f[k];
      }
    } else {
      bottom = std::min(bottom, f[k]);
      if (f[k] > bottom + rebound) {
        falling = false;
        top = f[k];
      }
    }
  }
  c.residual = f[n - 1];
  return c;
}

}  // namespace calibration
