#include "calibration/simulator_spread.hpp"

#include <algorithm>
#include <cmath>

#include "calibration/diagnosis.hpp"
#include "calibration/sample_correlation.hpp"

namespace calibration {

FeatureSpread simulator_spread(const std::vector<std::map<std::string, Curve>>& runs, const CurveFeatureSettings& settings) {
  std::map<std::string, std::map<std::string, std::vector<double>>> values;
  for (const auto& run : runs)
    for (const auto& [test, curve] : run)
      for (const auto& [feature, v] : curve_feature_values(curve, settings))
        if (std::isfinite(v)) values[test][feature].push_back(v);
  FeatureSpread out;
  for (const auto& [test, features] : values)
    for (const auto& [feature, v] : features)
      if (v.size() >= 2) out[test][feature] = sample(v).sd;
  return out;
}

double peak_cv(const std::vector<Curve>& curves) {
  std::vector<double> peaks;
  for (const auto& c : curves) {
    double p = -INFINITY;
    for (double f : c.force) p = std::max(p, f);
    if (std::isfinite(p)) peaks.push_back(p);
  }
  if (peaks.size() < 2) return NAN;
  const Sample s = sample(peaks);
  return s.sd / s.mean;
}

}  // namespace calibration
