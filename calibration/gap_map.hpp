#pragma once
// Where the gap lies (docs/gap.md, "1. Where the gap lies"): each test's curve features,
// measured against simulated, as a relative error and as z = (simulated - measured) / the
// measured specimen scatter. Pure: measured data and simulated curves in, rows out.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "calibration/curve_features.hpp"
#include "calibration/measured_data.hpp"

namespace calibration {

// What the base model gives for one test.
struct SimulatedTest {
  std::vector<double> displacement, force;  // m, N: the nominal specimen's curve
  // The exponent n of F ~ D^n across specimens of other diameters, and where it comes from.
  double diameter_exponent = 0;
  std::string exponent_source;
  // The coefficient of variation of the peak over simulated specimens (NaN: not simulated).
  double peak_cv = 0;
  // The simulator's own sd of each feature over runs that differ only in the crack's path
  // (calibration/simulator_spread.hpp); empty: not measured.
  std::map<std::string, double> feature_sd;
  // The model's mean of each feature over draws of its own strength scatter (the base among
  // them; calibration/simulator_spread.hpp); empty: the nominal curve's values are the model's.
  std::map<std::string, double> feature_mean;
};

struct GapRow {
  std::string test, feature, unit;  // unit of measured, measured_sd and simulated
  double measured = 0, measured_sd = 0;  // NaN when not measured / no scatter known
  int n = 0;                        // specimens behind the measured value
  double simulated = 0;             // NaN when not simulated
  double simulated_sd = 0;          // the simulator's own spread of the feature (NaN: not measured)
  double base_draw = NAN;           // where `simulated` is the model's mean over draws: the base run's own value (else NaN)
  double rel_error_pct = 0;         // 100 (simulated - measured) / measured
  double z = 0;                     // (simulated - measured) / measured_sd
  std::string note;                 // why a value is missing, or where it comes from
  // Pearson's r with the test's other features, over the specimens that give both (at least
  // 3): one thicker or stronger specimen raises its peak, slope and energy together.
  std::map<std::string, double> correlation;
};

// The features, in the order of the map's columns: name and unit.
const std::vector<std::pair<std::string, std::string>>& gap_features();

// One row per (test, feature) for every test that has both measured rows and a simulation.
std::vector<GapRow> gap_map(const MeasuredData& measured, const std::map<std::string, SimulatedTest>& simulated,
                            const CurveFeatureSettings& settings = {});

// Least-squares exponent of y ~ x^n (ln y on ln x) and its standard error; NaN when fewer than
// 3 points or the x do not vary.
struct PowerFit {
  double exponent = 0, standard_error = 0;
};
PowerFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace calibration
