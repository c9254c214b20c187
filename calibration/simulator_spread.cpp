#include "calibration/simulator_spread.hpp"

#include <algorithm>
#include <cmath>

#include "calibration/diagnosis.hpp"
#include "calibration/sample_correlation.hpp"

namespace calibration {

namespace {

// test -> feature -> the sample over the runs that give the feature.
std::map<std::string, std::map<std::string, Sample>> feature_samples(const std::vector<std::map<std::string, Curve>>& runs,
                                                                     const CurveFeatureSettings& settings) {
  std::map<std::string, std::map<std::string, std::vector<double>>> values;
  for (const auto& run : runs)
    for (const auto& [test, curve] : run)
      for (const auto& [feature, v] : curve_feature_values(curve, settings))
        if (std::isfinite(v)) values[test][feature].push_back(v);
  std::map<std::string, std::map<std::string, Sample>> out;
  for (const auto& [test, features] : values)
    for (const auto& [feature, v] : features) out[test][feature] = sample(v);
  return out;
}

}  // namespace

FeatureSpread simulator_spread(const std::vector<std::map<std::string, Curve>>& runs, const CurveFeatureSettings& settings) {
  FeatureSpread out;
  for (const auto& [test, features] : feature_samples(runs, settings))
    for (const auto& [feature, s] : features)
      if (s.n >= 2) out[test][feature] = s.sd;
  return out;
}

FeatureMean simulator_mean(const std::vector<std::map<std::string, Curve>>& runs, const CurveFeatureSettings& settings) {
  FeatureMean out;
  for (const auto& [test, features] : feature_samples(runs, settings))
    for (const auto& [feature, s] : features)
      if (s.n >= 1) out[test][feature] = s.mean;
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
