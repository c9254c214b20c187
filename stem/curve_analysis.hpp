#pragma once
// Features of a force-displacement curve: the peak, and the slope of the linear phase.
#include <vector>

namespace stem {

struct CurveFeatures {
  double peak_force = 0;        // N
  double disp_at_peak = 0;      // m
  int peak_index = -1;
  double slope = 0;             // N/m, least-squares line over the linear window
  double slope_r2 = 0;          // coefficient of determination of that line
  double fit_lo = 0, fit_hi = 0;  // N, the force window of the fit
  int fit_points = 0;
};

// The linear phase is taken as the rising branch before the peak where the force lies
// between lo_frac and hi_frac of the peak (defaults 20 % and 60 %), which skips the seating
// toe at the start and the softening before the peak.
CurveFeatures analyse_curve(const std::vector<double>& disp, const std::vector<double>& force,
                            double lo_frac = 0.2, double hi_frac = 0.6);

}  // namespace stem
