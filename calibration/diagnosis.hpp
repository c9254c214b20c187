#pragma once
// Which unmodelled effect, and how far the gap shrinks (docs/gap.md, parts 2 and 3). Pure: the
// base model's simulated curves, the material effects' simulated levels and the measured
// features in; each effect's fit, its held-out misfit, its evidence and the verdict out.
//
// The misfit of a prediction is J = sum over tests of z^T R^-1 z, z_i = (predicted_i -
// measured_i) / s_i, over the measured features i (s_i: the standard error of the specimens'
// mean, sd / sqrt(n), else default_cv x |measured|; R: the features' correlation over the
// specimens, shrunk): a chi-square when the specimens' scatter is the noise. Each effect's parameters are fitted by minimising J inside
// the prior box (NLopt BOBYQA from several starts). The evidence charges for parameters as the
// Bayesian information criterion does: evidence = (J_base - J_fit) - k ln n. The held-out misfit
// is cross-validated: each feature (or fold of features) predicted by the fit to the others.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "calibration/curve_features.hpp"
#include "calibration/effects.hpp"
#include "calibration/gap_map.hpp"

namespace calibration {

// test -> feature -> value, in the gap map's units (mm, N/mm, N, mJ, -).
using Prediction = std::map<std::string, std::map<std::string, double>>;

// The features of gap_features() a single curve gives (not scatter_cv, diameter_exponent).
std::map<std::string, double> curve_feature_values(const Curve& c, const CurveFeatureSettings& s);

struct Observation {
  std::string test, feature, unit;
  double measured = 0, scale = 0;  // scale: hypot(measured_scale, simulator_sd)
  bool scale_from_sd = false;  // measured_scale is sd / sqrt(n) of the specimens; else default_cv x |measured|
  int n = 0;                   // the specimens behind the measured mean (0: a summary, or none)
  double measured_scale = 0;   // the measured mean's own uncertainty
  double simulator_sd = 0;     // the simulator's own spread of the feature at the measured value (0: not measured)
  // From a prediction (of the base run's draw, or of an effect's level simulated with the same
  // seed) to the model's mean: v * draw_factor + draw_offset (1 and 0 where the base has no
  // scatter of its own). The levels share the base's seed, so an effect's change is measured
  // on one crack path and carried to the mean over the draws.
  double draw_factor = 1, draw_offset = 0;
  std::map<std::string, double> correlation;  // r with the same test's other features (the gap map's)
};
// The shrinkage of the features' correlation towards none: the misfit weighs a test's residuals
// by the inverse of R = (1 - kCorrelationShrinkage) R_specimens + kCorrelationShrinkage I. Ten
// specimens cannot pin eight features' correlations; shrinkage keeps R well conditioned
// (its smallest eigenvalue at least this).
inline constexpr double kCorrelationShrinkage = 0.3;
// A displacement feature is not known better than a testing machine's crosshead resolves it: the
// scale of the toe and the displacement at peak is at least this, mm.
inline constexpr double kDisplacementResolution_mm = 1e-3;
// The gap map's rows with a measured value, except the scatter and the diameter exponent (the
// base runs the nominal specimen only). A row's simulated_sd (the simulator's own spread) adds
// to its scale in quadrature: the base is one draw of the crack's path, the data the mean of
// the specimens' own. A size's spread is carried from the base's value to the measured one as a
// coefficient of variation (where the base's value exceeds twice its spread). Where the gap map's
// `simulated` is the model's mean over draws, the observation carries the step from the base's
// draw to that mean: as a factor for a size, as an offset for the toe and the drops.
std::vector<Observation> observations_from_gap_map(const std::vector<GapRow>& rows, double default_cv);

// A simulation of the lab tests with a material effect at `values` (one per parameter, SI).
struct MaterialLevel {
  std::vector<double> values;
  std::map<std::string, Curve> curves;  // by test name
};

struct DiagnosisInput {
  std::map<std::string, Curve> base;            // by test name
  std::map<std::string, TestContext> context;   // by test name
  std::vector<const EffectInfo*> effects;       // the library to try
  // Material effects: the base model's own value of each parameter, and the simulated levels
  // (one at a time about the base: each level differs from the base in one parameter).
  std::map<std::string, std::vector<double>> base_values;
  std::map<std::string, std::vector<MaterialLevel>> levels;
  std::vector<Observation> observations;
  CurveFeatureSettings features;
  double default_cv = 0.1;
  int pair_candidates = 3;  // pairs are tried among the best this many single effects
};

struct ParameterEstimate {
  std::string effect, name, test;  // test: "" for a shared parameter
  std::string unit;
  double value = 0, lo = 0, hi = 0;  // printed units; [lo, hi]: the profile interval (Delta J = 1 x max(1, J/dof))
};

struct EffectFit {
  std::string name;                  // the effect, or "a+b" for a pair
  std::vector<std::string> members;
  std::vector<ParameterEstimate> parameters;
  int k = 0;                         // fitted parameters
  double misfit_before = 0, misfit_after = 0;    // on every observation (the fit's)
  double heldout_before = 0, heldout_after = 0;  // cross-validated
  double evidence = 0;
  bool explains = false;             // evidence > 2 and the misfit left is within chi-square 95 %
  std::string verdict;
  std::map<std::string, double> test_before, test_after, test_heldout_after;  // per test
  Prediction prediction;             // at the fit, every feature of every simulated test
  std::vector<double> coordinates;   // the fit in the parameters' coordinates (a warm start for pairs)
};

// A simulator check at a material effect's fitted optimum (studies/gap_setup.cpp runs them): the
// misfit the surrogate gave there before the simulation, and the simulator's own there after it.
// Where they differ by much, the misfit is rough between the simulated points (the crack takes
// another path a few per cent away) and the fitted magnitude is the surrogate's reading of it.
struct SimulatorCheck {
  std::string effect;
  int round = 0;
  std::vector<ParameterEstimate> at;  // the checked point, printed units (lo, hi unused)
  double surrogate_misfit = 0, simulated_misfit = 0;
};
// The misfit of simulated curves as they are, with no transform (a material effect's level).
double misfit_of_curves(const std::map<std::string, Curve>& curves, const DiagnosisInput& in);
// A check that says the misfit is rough: the simulator's J more than twice the surrogate's, and
// beyond it by more than `threshold` (the gap test's chi-square 95 %, so that noise-sized
// differences near a good fit do not count).
bool check_is_rough(const SimulatorCheck& c, double threshold);

// Why the gap test calls a gap: J_base beyond chi-square 95 % of n; a transform of the curve (a
// smooth function of its parameters) strongly better than none; or a material effect strongly
// better than none where one feature is far off. `none`: no gap.
enum class GapRoute { none, chi_square, smooth_effect, far_off_feature };

struct Diagnosis {
  int n = 0;                          // observations
  double base_misfit = 0, threshold = 0;  // J_base, chi-square 95 % of n
  // The base's single feature farthest off against its own threshold: its z^2, and the square of
  // Student's t of its specimens' n - 1 degrees of freedom (a normal's without specimens) at
  // 1 - 0.05 / (2 n), two-sided and Bonferroni-corrected for the n features.
  double max_z2 = 0, single_threshold = 0;
  GapRoute route = GapRoute::none;     // why there is a gap, if there is one
  bool significant() const { return route != GapRoute::none; }
  std::string smooth_signal;          // for GapRoute::smooth_effect: the transform's name
  std::vector<EffectFit> ranked;      // single effects, best evidence first
  std::vector<EffectFit> pairs;       // best first
  std::string answer;                 // effect name, "a+b" (not separable), "none" or "unexplained"
  std::vector<std::string> answer_members;
  std::string separation;             // for a tie: which measurement would separate them
  Prediction base_prediction;
  std::vector<SimulatorCheck> checks;  // filled by the study that ran them, in order
};

Diagnosis diagnose(const DiagnosisInput& in);

// Curves to draw for a fit: the transforms at the fitted values on the base curves, or on the
// material effect's simulated level nearest the fit (the surrogate interpolates features, not
// curves); `level` says which ("base", or the level's values).
std::map<std::string, Curve> fitted_curves(const DiagnosisInput& in, const EffectFit& fit, std::string& level);

// A one-parameter transform's predictions along a grid of its prior box (every slot of a
// per-test transform at the same grid value: test t's features depend on its own slot only, so
// the tests can be minimised apart), for the power of the smooth-effect route of the gap test
// (calibration/gap_power.hpp).
struct TransformProfile {
  std::string effect;
  int fitted = 1;                  // k: its fitted parameters (a per-test transform: one per observed test)
  bool per_test = false;
  std::vector<Prediction> points;  // the prediction at each grid value, "absent" among them
};
// Every one-parameter transform of in.effects, `points` grid values each (at least 2), plus the
// "absent" value itself.
std::vector<TransformProfile> transform_profiles(const DiagnosisInput& in, int points);

// The misfit of a prediction on the observations.
double misfit(const Prediction& p, const std::vector<Observation>& obs);

// A prediction of o's feature carried to the model's mean (v x draw_factor + draw_offset); NaN
// where the prediction lacks it.
double carried_prediction(const Prediction& p, const Observation& o);
// (carried - measured) / scale; a feature the prediction lacks (no linear phase found, say) counts
// as 3 sd off: a model that loses a measured feature is penalised, not excused.
inline double standardised_residual(double carried, double measured, double scale) {
  return std::isfinite(carried) ? (carried - measured) / scale : 3.0;
}
// A test's features' correlation from its specimens (the observations' `correlation`, the gap
// map's r; identity where a feature's scale is not the specimens'), each r x `keep` (1 - the
// shrinkage for the misfit's weighting, 1 for the specimens' own), symmetrised; `correlated`: any r.
Eigen::MatrixXd specimen_correlation(const std::vector<Observation>& obs, const std::vector<int>& idx, double keep,
                                     bool* correlated = nullptr);

// One test's share of misfit(), its weighting factored once, for many predictions against many
// draws of the measured values (the gap test's power, calibration/gap_power.cpp); misfit() sums
// these over the tests, so the two agree to the bit. `idx`: the test's observations in `obs`.
class TestMisfit {
 public:
  TestMisfit(const std::vector<Observation>& obs, const std::vector<int>& idx);
  // The prediction's values for these observations, carried to the model's mean (NaN where the
  // prediction lacks the feature).
  Eigen::VectorXd carried(const Prediction& p, const std::vector<Observation>& obs) const;
  // z' R^-1 z for z = (carried - measured) / scale (a missing feature 3 sd off).
  double operator()(const Eigen::VectorXd& carried, const Eigen::VectorXd& measured) const;

 private:
  std::vector<int> idx_;
  std::vector<double> scale_;
  bool correlated_ = false;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace calibration
