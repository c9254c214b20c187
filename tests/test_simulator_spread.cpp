// The simulator's own spread (calibration/simulator_spread.hpp) and how the misfit counts it
// (calibration/diagnosis.hpp, observations_from_gap_map).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "calibration/diagnosis.hpp"
#include "calibration/gap_power.hpp"
#include "calibration/simulator_spread.hpp"

using namespace calibration;

namespace {
// k N/m up to `peak` N at the 300th of 401 points, then 20 % of it.
Curve brittle(double k, double peak) {
  Curve c;
  for (int i = 0; i <= 400; ++i) {
    c.displacement.push_back(peak / k * i / 300);
    c.force.push_back(i <= 300 ? peak * i / 300 : 0.2 * peak);
  }
  return c;
}
}  // namespace

TEST_CASE("the simulator's spread is each feature's sample sd over its runs", "[diagnosis]") {
  // three runs whose crack went three ways: peaks 1300, 1400, 1350 N on the same slope
  std::vector<std::map<std::string, Curve>> runs;
  for (double peak : {1300.0, 1400.0, 1350.0}) runs.push_back({{"radial_compression", brittle(4e6, peak)}});
  const FeatureSpread s = simulator_spread(runs, {});
  REQUIRE(s.count("radial_compression"));
  const auto& f = s.at("radial_compression");
  CHECK(f.at("peak") == Approx(50.0).epsilon(1e-9));                      // sd of 1300, 1400, 1350
  CHECK(f.at("residual") == Approx(0.2 * 50.0).epsilon(1e-9));            // 20 % of each peak
  CHECK(f.at("linear_slope") == Approx(0.0).margin(1e-9 * 4e3));         // N/mm, the same in each
  CHECK(f.at("displacement_at_peak") == Approx(0.0125).epsilon(1e-6));    // mm, peak / k: 0.325 to 0.35
  // one run has no spread
  CHECK(simulator_spread({runs.front()}, {}).empty());
}

TEST_CASE("the simulator's spread widens a feature's scale in quadrature, carried to the data as a CV", "[diagnosis]") {
  // the mean of 10 specimens known to 4 N
  auto row = [](const char* feature, double simulated, double simulated_sd) {
    GapRow r;
    r.test = "radial_compression";
    r.feature = feature;
    r.unit = std::string("N");  // not = "N": g++ 12 warns falsely (-Wrestrict) on a one-character assign
    r.measured = 400;
    r.measured_sd = 4 * std::sqrt(10.0);
    r.n = 10;
    r.simulated = simulated;
    r.simulated_sd = simulated_sd;
    return r;
  };
  // a base twice the data's size spreads 6 N there, 3 N (the same 0.75 %) at the data
  const GapRow rough = row("peak", 800, 6), smooth = row("residual", 420, NAN), near_zero = row("energy_to_peak", 5, 3),
               toe = row("toe", 800, 6);
  const auto obs = observations_from_gap_map({rough, smooth, near_zero, toe}, 0.1);
  REQUIRE(obs.size() == 4);
  CHECK(obs[0].measured_scale == Approx(4.0));
  CHECK(obs[0].simulator_sd == Approx(3.0));
  CHECK(obs[0].scale == Approx(5.0));
  CHECK(obs[1].scale == Approx(4.0));  // its spread not measured
  CHECK(obs[1].simulator_sd == 0.0);
  CHECK(obs[2].simulator_sd == Approx(3.0));  // the base's value not resolved from zero: as measured
  CHECK(obs[3].simulator_sd == Approx(6.0));  // the toe is not a size: as measured
  // the misfit of a 20 N residual: (20 / 5)^2 on the rough feature, not (20 / 4)^2
  const Prediction p{{"radial_compression", {{"peak", 420.0}}}};
  CHECK(misfit(p, {obs[0]}) == Approx(16.0));
}

TEST_CASE("the model's specimen scatter is its runs' peak CV", "[diagnosis]") {
  // peaks 90, 100, 110 N: sd 10, mean 100
  const double cv = peak_cv({brittle(1e5, 90), brittle(1e5, 100), brittle(1e5, 110)});
  CHECK(cv == Approx(0.1).epsilon(1e-12));
  CHECK(std::isnan(peak_cv({brittle(1e5, 90)})));
}

TEST_CASE("the model's mean over its draws, and the step from the base's draw to it", "[diagnosis]") {
  // three draws of a scattered model: peaks 1300 (the base run), 1400, 1450 N: mean 1383.3
  std::vector<std::map<std::string, Curve>> draws;
  for (double peak : {1300.0, 1400.0, 1450.0}) draws.push_back({{"radial_compression", brittle(4e6, peak)}});
  const FeatureMean m = simulator_mean(draws, {});
  CHECK(m.at("radial_compression").at("peak") == Approx(4150.0 / 3).epsilon(1e-12));
  CHECK(m.at("radial_compression").at("residual") == Approx(0.2 * 4150.0 / 3).epsilon(1e-12));

  // the gap map's simulated value is then the mean, the base run's kept beside it
  GapRow peak, toe;
  for (GapRow* r : {&peak, &toe}) {
    r->test = "radial_compression";
    r->unit = std::string("N");
    r->n = 10;
    r->measured_sd = 4 * std::sqrt(10.0);
  }
  peak.feature = "peak";
  peak.measured = 1400;
  peak.simulated = 1380;
  peak.base_draw = 1300;
  peak.simulated_sd = NAN;
  toe.feature = "toe";
  toe.measured = 0.05;
  toe.simulated = 0.03;
  toe.base_draw = 0.01;
  toe.simulated_sd = NAN;
  const auto obs = observations_from_gap_map({peak, toe}, 0.1);
  REQUIRE(obs.size() == 2);
  CHECK(obs[0].draw_factor == Approx(1380.0 / 1300));  // a size: as a factor
  CHECK(obs[0].draw_offset == 0.0);
  CHECK(obs[1].draw_factor == 1.0);                     // the toe: as an offset
  CHECK(obs[1].draw_offset == Approx(0.02));
  // a prediction of the base's draw (1300 N) is the model's mean, 1380 N: 20 N below the data
  CHECK(misfit({{"radial_compression", {{"peak", 1300.0}}}}, {obs[0]}) == Approx(25.0));  // (20 / 4)^2
  // an effect's level at the same seed, 10 % up on the base's draw: 10 % up on the mean too
  CHECK(misfit({{"radial_compression", {{"peak", 1430.0}}}}, {obs[0]}) == Approx(std::pow((1518.0 - 1400) / 4, 2)));
}

TEST_CASE("the gap test's power: its false-alarm rate at no signal, a normal tail's at a known one", "[diagnosis]") {
  // one feature known to 1 N, the base on the truth or 3 N off it; chi-square 95 % of 1: 3.841
  Observation o;
  o.test = "axial_tension";
  o.feature = "peak";
  o.measured = 100;
  o.scale = o.measured_scale = 1;
  const double threshold = 3.841;
  CHECK(gap_test_power({{"axial_tension", {{"peak", 100.0}}}}, {o}, threshold, 20000, 1) == Approx(0.05).margin(0.006));
  // P(|3 + e| > 1.96) = Phi(-1.04) + Phi(-4.96) = 0.1492 + 0.0000
  CHECK(gap_test_power({{"axial_tension", {{"peak", 103.0}}}}, {o}, threshold, 20000, 2) == Approx(0.8508).margin(0.008));
}

TEST_CASE("the gap test's power counts the smooth-effect route: a noncentral chi-square of one degree", "[diagnosis]") {
  // 32 independent features known to 1 each; a one-parameter transform moves them all by a, on a
  // fine grid. The truth is a = delta = sqrt(22 / 32) off the base (a signal J of 22, inside
  // chi-square 95 % of 32, 46.19, more often than not). The best grid point lowers J by
  // (sum z)^2 / 32 = (N(delta sqrt 32, 1))^2, and the route fires where that reaches
  // 6 + ln 32 = 9.466: P(|N(4.690, 1)| >= 3.077) = Phi(1.613) = 0.9466. With nothing to see
  // (delta = 0), P(chi-square_1 >= 9.466) = 0.00209.
  const int n = 32;
  const double delta = std::sqrt(22.0 / n);
  auto observations = [&](double shift) {
    std::vector<Observation> obs;
    for (int i = 0; i < n; ++i) {
      Observation o;
      o.test = i < 16 ? "axial_tension" : "shear_fracture";
      o.feature = "f" + std::to_string(i);
      o.measured = 100 + shift;
      o.scale = o.measured_scale = 1;
      obs.push_back(o);
    }
    return obs;
  };
  auto prediction = [&](double a) {
    Prediction p;
    for (int i = 0; i < n; ++i) p[i < 16 ? "axial_tension" : "shear_fracture"]["f" + std::to_string(i)] = 100 + a;
    return p;
  };
  TransformProfile tp;
  tp.effect = "shift";
  for (int g = 0; g <= 800; ++g) tp.points.push_back(prediction(-2 + 4.0 * g / 800));
  const double never = 1e300;  // the chi-square route off
  CHECK(gap_test_power(prediction(0), observations(delta), never, {tp}, 20000, 3) == Approx(0.9466).margin(0.006));
  CHECK(gap_test_power(prediction(0), observations(0), never, {tp}, 40000, 4) == Approx(0.00209).margin(0.0008));
  // the chi-square route alone sees the same signal less often: a noncentral chi-square of 32
  // degrees and lambda 22 beyond 46.19, 0.723 (by sampling, 200,000 draws)
  const double chi2_95 = 46.194;
  CHECK(gap_test_power(prediction(0), observations(delta), chi2_95, 20000, 3) == Approx(0.723).margin(0.012));
  // a per-test transform: each test at its own best point, k = 2
  tp.per_test = true;
  tp.fitted = 2;
  // each test's fall (N(delta 4, 1))^2, their sum against 6 + 2 ln 32 = 12.93: a noncentral
  // chi-square of 2 degrees and lambda 22; P = 0.888 (by sampling, 2e6 draws)
  CHECK(gap_test_power(prediction(0), observations(delta), never, {tp}, 20000, 5) == Approx(0.888).margin(0.008));
}
