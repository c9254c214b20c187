#include "stem/curve_analysis.hpp"

#include <cmath>

namespace stem {

CurveFeatures analyse_curve(const std::vector<double>& d, const std::vector<double>& f,
                            double lo_frac, double hi_frac) {
  CurveFeatures c;
  for (size_t k = 0; k < f.size(); ++k)
    if (c.peak_index < 0 || f[k] > c.peak_force) {
      c.peak_force = f[k];
      c.peak_index = static_cast<int>(k);
    }
  if (c.peak_index < 0) return c;
  c.disp_at_peak = d[c.peak_index];
  c.fit_lo = lo_frac * c.peak_force;
  c.fit_hi = hi_frac * c.peak_force;
  // The window starts where the force first exceeds fit_lo and ends where it first exceeds
  // fit_hi: a contiguous stretch of the rising branch.
  int a = -1, b = -1;
  for (int k = 0; k <= c.peak_index; ++k) {
    if (a < 0 && f[k] >= c.fit_lo) a = k;
    if (f[k] >= c.fit_hi) { b = k; break; }
  }
  if (a < 0 || b <= a) return c;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  const int n = b - a + 1;
  for (int k = a; k <= b; ++k) {
    sx += d[k]; sy += f[k]; sxx += d[k] * d[k]; sxy += d[k] * f[k]; syy += f[k] * f[k];
  }
  const double den = n * sxx - sx * sx;
  if (den <= 0) return c;
  c.slope = (n * sxy - sx * sy) / den;
  const double cov = sxy - sx * sy / n, vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
  c.slope_r2 = vy > 0 ? cov * cov / (vx * vy) : 1.0;
  c.fit_points = n;
  return c;
}

}  // namespace stem
