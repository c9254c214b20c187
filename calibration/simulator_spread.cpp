#include "calibration/simulator_spread.hpp"

#include <algorithm>
#include <cmath>

#include "calibration/diagnosis.hpp"

namespace calibration {

namespace {
// The sample sd of v (n - 1 in the denominator), and its mean; v has at least 2 values.
double sample_sd(const std::vector<double>& v, double& mean) {
  mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}
}  // namespace

FeatureSpread simulator_spread(const std::vector<std::map<std::string, Curve>>& runs, const CurveFeatureSettings& settings) {
  std::map<std::string, std::map<std::string, std::vector<double>>> values;
  for (const auto& run : runs)
    for (const auto& [test, curve] : run)
      for (const auto& [feature, v] : curve_feature_values(curve, settings))
        if (std::isfinite(v)) values[test][feature].push_back(v);
  FeatureSpread out;
  for (const auto& [test, features] : values)
    for (const auto& [feature, v] : features) {
      if (v.size() < 2) continue;
      double mean = 0;
      out[test][feature] = sample_sd(v, mean);
    }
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
  double mean = 0;
  const double sd = sample_sd(peaks, mean);
  return sd / mean;
}

}  // namespace calibration
