#pragma once
// The simulator's own spread (docs/gap.md, "The simulator's own spread"): a bonded lattice's
// fracture features (the peak of a crushing, the residual force, the energy to peak) jump when
// the crack takes another path, and a 4 % change of one bond strength can move a peak by 11 %.
// One simulation is then one draw of the crack's path, not the model's mean, and the misfit has
// to count that as noise. Its size is measured, not assumed: the base model run again with
// other seeds of a small Weibull strength scatter (or of the base's own), each feature's sample
// sd over those runs. Pure: curves in, standard deviations out.
#include <map>
#include <string>
#include <vector>

#include "calibration/curve_features.hpp"
#include "calibration/effects.hpp"

namespace calibration {

// test -> feature -> the sample sd over the runs (the gap map's units); a feature is left out
// where fewer than two runs give it.
using FeatureSpread = std::map<std::string, std::map<std::string, double>>;

// `runs`: each run's curves by test name (at least two runs for any spread).
FeatureSpread simulator_spread(const std::vector<std::map<std::string, Curve>>& runs, const CurveFeatureSettings& settings);

// test -> feature -> the mean over the runs. Where the runs are draws of the base model's own
// strength scatter (the base among them), this is the model's mean, which the measured mean of
// real specimens (each its own draw) estimates; the base run alone is one draw of it.
using FeatureMean = std::map<std::string, std::map<std::string, double>>;
FeatureMean simulator_mean(const std::vector<std::map<std::string, Curve>>& runs, const CurveFeatureSettings& settings);

// The coefficient of variation of the curves' peaks (sample sd / mean); NaN for fewer than 2.
// Where the runs are the base model's own specimens (its own Weibull scatter, other seeds), this
// is the model's specimen scatter, the gap map's simulated scatter_cv.
double peak_cv(const std::vector<Curve>& curves);

}  // namespace calibration
