#pragma once
// What `stemcut gap` and `stemcut gap selftest` share: the gap file read and checked, the
// simulations they need (the base model and each material effect's levels, as `stemcut
// validate` children cached by what they simulate) and the curves read back.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calibration/curve_features.hpp"
#include "calibration/diagnosis.hpp"
#include "calibration/effects.hpp"
#include "calibration/gap_map.hpp"
#include "calibration/job_queue.hpp"

namespace studies {

struct GapConfig {
  std::string file;         // the gap .toml
  std::string params;       // the base parameter set
  std::string scenarios;    // the folder of the four lab scenarios
  std::string reference;    // what the validation child reads
  // gap.cutting: a cutting scenario (`stemcut run` FILE), with gap.cutting_set's KEY=VALUE
  // strings laid over it as --set: the cutting bench as a fifth test, its sensor's force
  // against the carriage's travel from first contact (docs/gap.md, "The cutting bench as a
  // test"). Empty: measured cutting rows are listed as not compared.
  std::string cutting;
  std::vector<std::string> cutting_set;
  double cutting_diameter = 0;  // m, the cut stem's, as its runs read it (the sets laid over)
  int threads = 1;
  calibration::CurveFeatureSettings features;
  std::vector<const calibration::EffectInfo*> effects;  // [effects] try (empty: only the gap map)
  int levels = 1;           // simulated levels per material parameter (1: the prior's far end; 2: both ends)
  bool grid = true;         // effects.design: every combination of the levels (else one parameter at a time)
  double default_cv = 0.1;  // the scale of a measured feature without specimen scatter
  int checks = 1;           // rounds of the simulator's check of the material effects' optima
  // [spread]: the simulator's own spread (calibration/simulator_spread.hpp): the base run again
  // `spread_runs` times with other strength-scatter seeds (0: not measured), with the base's own
  // Weibull shape where it has one, else `spread_weibull_shape`.
  int spread_runs = 0;
  double spread_weibull_shape = 20;
  std::map<std::string, double> rig_speed;  // m/s, by test name
  double reference_speed = 0;               // m/s
  // [selftest]
  int specimens = 10;
  double specimen_cv = 0.08, displacement_cv = 0.05, noise = 0.005;
  // Where the base has a strength scatter of its own: the draws of it a case's specimens are
  // (specimen i the draw i mod draws; default: each specimen its own, as real ones are).
  int draws = 0;
};
GapConfig read_gap_config(const std::string& file);
// gap.cutting read as its runs read it (the base's parameters and the --set strings laid over):
// throws the first wrong key or value; returns the cut stem's diameter, m.
double check_cutting_scenario(const GapConfig& c);

// One simulation: a parameter set (as TOML text) on the lab tests, in cache/sim_<key>.
struct GapSimulation {
  std::string id;      // "base", "anisotropy/strength_ratio=0.025", ...
  std::string dir;
  std::string params;  // dir/parameters.toml
  std::string effect;  // "" for the base and the spread runs
  bool spread = false; // one of the runs of the simulator's own spread
  std::vector<double> values;  // the effect's parameter values (SI)
};

// The base model's simulation and, for each material effect, its levels one at a time about the
// base and (c.grid) their other combinations; `base_values` gets each material effect's base value per parameter.
std::vector<GapSimulation> plan_simulations(const GapConfig& c, const std::string& cache, const std::vector<std::string>& labels,
                                            std::map<std::string, std::vector<double>>& base_values);
// The spread runs of `sims` (plan_simulations' last ones), each run's curves by test name.
std::vector<std::map<std::string, calibration::Curve>> spread_curves(const std::vector<GapSimulation>& sims);
// True when the spread runs are the base model's own specimens: the base has a Weibull strength
// scatter of its own, and the runs differ from it only in the seed.
bool spread_is_own_scatter(const GapConfig& c);
// What the spread runs are, in words (for the reports): "4 runs of the base, Weibull m = 20, seeds 2-5".
std::string spread_description(const GapConfig& c);

// The base model's simulated tests as the gap map takes them: the nominal curves, the size
// exponent, and from the spread runs each feature's spread. Where the spread runs are the base's
// own strength scatter (spread_is_own_scatter), the base run is one draw among them: the spread,
// the peak's CV and the model's mean (the gap map's `simulated`) are taken over the base and
// the runs together.
std::map<std::string, calibration::SimulatedTest> simulated_tests(
    const GapConfig& c, const std::map<std::string, calibration::Curve>& base,
    const std::vector<std::map<std::string, calibration::Curve>>& spread_runs);

// One more simulation: a material effect at `values` (a check at a fit).
GapSimulation effect_simulation(const GapConfig& c, const std::string& cache, const std::vector<std::string>& labels,
                                const calibration::EffectInfo& e, const std::vector<double>& values, const std::string& id);

// The self-test's true stems of case `k` (0 for the first): the base with a material effect at
// `values` (or none: effect nullptr or a transform). Where the base has a strength scatter of its
// own, `selftest.draws` draws of it that no diagnosis simulation is (seeds after the last spread
// run's): a real stem is not the simulator's own seed, and a truth that is makes the misfit's
// minimum a point that only a simulation at the true values finds. A base without scatter has no
// other draw: its truth is the base model itself, one simulation. (Not the spread runs' Weibull
// m = 20: that is another model, whose weakest-link peaks lie 20-25 % below the base's.)
std::vector<GapSimulation> truth_simulations(const GapConfig& c, const std::string& cache, const std::vector<std::string>& labels,
                                             const calibration::EffectInfo* e, const std::vector<double>& values, int k,
                                             const std::string& id);
// In words, for the reports.
std::string truth_description(const GapConfig& c);

// Runs (or, with a job list, lists) the simulations not yet in the cache. False: a job list was
// written. Throws when one fails.
bool run_simulations(const GapConfig& c, const std::vector<GapSimulation>& sims, const std::vector<std::string>& labels, int jobs,
                     const std::string& job_list, const std::string& command);

// The nominal curves of a finished simulation, by test name (the cut's, where it has one).
std::map<std::string, calibration::Curve> read_simulated_curves(const std::string& dir);
// A finished cut's sensor force against the carriage's travel from first contact (the record
// before it, at rest, first). Throws when the run did not finish or never touched the stem.
calibration::Curve cutting_curve(const std::string& run_dir);

// The diagnosis's input from finished simulations (sims.front() the base); observations left empty.
calibration::DiagnosisInput diagnosis_input(const GapConfig& c, const std::vector<GapSimulation>& sims,
                                            const std::map<std::string, std::vector<double>>& base_values);

// The diagnosis with the simulator's check (docs/gap.md, "The simulator's check"): after each
// fit, every material effect that lowers the misfit is simulated at its fitted values (unless
// within 1 % of a simulated point) and the simulation joins its surrogate's points; then
// refitted, `c.checks` rounds at most. Returns
// nullopt when a job list was written instead.
std::optional<calibration::Diagnosis> diagnose_with_checks(const GapConfig& c, calibration::DiagnosisInput& in,
                                                           const std::string& cache, const std::vector<std::string>& labels,
                                                           int jobs, const std::string& job_list, const std::string& command,
                                                           const std::string& tag);

// The cutting bench's test name and label ("cutting" both: its runs' folder sim_<key>/cutting).
inline constexpr const char* kCuttingTest = "cutting";
// The peak's F ~ D^n of a cut as the diameter effect scales it, and why.
inline constexpr double kCuttingSizeExponent = 2;
inline constexpr const char* kCuttingSizeExponentWhy =
    "similarity: the lattice scaled whole, the cut parts its section (stress x section ~ D^2); not simulated";

// The labels (scenario file names) of the tests in `names`, the lab tests in the registry's
// order, then the cutting bench's ("cutting") when it is among them.
std::vector<std::string> labels_of(const std::vector<std::string>& names);
// The tests a gap file can compare: the lab tests whose scenario is in gap.scenarios, and the
// cutting bench when gap.cutting names one.
std::vector<std::string> available_tests(const GapConfig& c);
// "scenarios DIR" and, with_cut, "; the cut: FILE --set KEY=VALUE ..." (for the reports).
std::string scenarios_description(const GapConfig& c, bool with_cut);
// A test's size exponent (the registry's, or the cut's), and its reason.
double size_exponent(const std::string& test);
std::string size_exponent_why(const std::string& test);

// Each test's context (its rig speed, the reference speed, its size exponent).
std::map<std::string, calibration::TestContext> test_contexts(const GapConfig& c);

}  // namespace studies
