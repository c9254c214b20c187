#pragma once
// The features of a force-displacement curve that the gap diagnosis compares (docs/gap.md,
// "Where the gap lies"), computed the same way on a measured and on a simulated curve.
#include <map>
#include <string>
#include <vector>

namespace calibration {

struct CurveFeatureSettings {
  double linear_lo = 0.2, linear_hi = 0.6;  // the linear phase: force from 20 % to 60 % of the peak
  double drop_fraction = 0.1;              // a drop counts when the force falls by > 10 % of the peak
};

struct CurveFeatures {
  double peak = 0;                  // N
  double displacement_at_peak = 0;  // m, from the curve's first point
  double linear_slope = 0;          // N/m: least-squares line over the linear phase (NaN: none)
  double initial_slope = 0;         // N/m: secant from the first point to where the linear phase begins
  double toe = 0;                   // m: where the linear phase's line crosses F = 0, from the first point (>= 0)
  double energy_to_peak = 0;        // J: trapezoid integral of F dx up to the peak
  int drops = 0;                    // descents of more than drop_fraction x peak from a local maximum
  double residual = 0;              // N: the force at the curve's last point
};

// The features by name in the gap map's units (mm, N/mm, N, mJ, -): gap_map.hpp's gap_features()
// less the two that need more than one curve (scatter_cv, diameter_exponent).
std::map<std::string, double> feature_values(const CurveFeatures& f);

// `displacement` (m) non-decreasing, `force` (N), the same length >= 2.
CurveFeatures curve_features(const std::vector<double>& displacement, const std::vector<double>& force,
                             const CurveFeatureSettings& settings = {});

}  // namespace calibration
