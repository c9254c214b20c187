// The gap diagnosis's effect library and fits (calibration/effects.hpp, diagnosis.hpp): each
// transform against its analytic law, and the diagnosis on synthetic data whose effect is known
// (no simulation: the base curves are made here).
#include <catch2/catch.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <algorithm>
#include <cmath>

#include "calibration/diagnosis.hpp"
#include "calibration/effects.hpp"
#include "calibration/gap_map.hpp"
#include "calibration/sample_correlation.hpp"
#include "calibration/synthetic_data.hpp"
#include "sim/types.hpp"

using namespace calibration;

namespace {

// k N/m up to `peak` N, then a drop to 20 % and a short tail; sampled finely.
Curve brittle(double k, double peak) {
  Curve c;
  const double xp = peak / k;
  for (int i = 0; i <= 400; ++i) {  // the peak is the 300th point, exactly
    const double x = xp * i / 300;
    c.displacement.push_back(x);
    c.force.push_back(i <= 300 ? peak * i / 300 : 0.2 * peak);
  }
  return c;
}

const TestContext ctx{15e-3 / 60, 15e-3 / 60, 2};

std::map<std::string, Curve> base_tests() {
  return {{"three_point_bending", brittle(37e3, 115)},
          {"radial_compression", brittle(4e6, 1300)},
          {"axial_tension", brittle(600e3, 75)},
          {"shear_fracture", brittle(2e6, 320)}};
}

// The observations of ten synthetic specimens of `truth`, against the simulated `in.base`.
void observe(DiagnosisInput& in, const std::map<std::string, Curve>& truth, std::uint64_t seed) {
  std::map<std::string, double> d;
  for (const auto& [t, c] : truth) d[t] = 6e-3;
  const MeasuredData m = synthetic_measured({truth}, d, SyntheticSpec{10, 0.05, 0.03, 0.002}, seed);
  std::map<std::string, SimulatedTest> sim;
  for (const auto& [t, c] : in.base) sim[t] = {c.displacement, c.force, 2, "", NAN, {}, {}};
  in.observations = observations_from_gap_map(gap_map(m, sim, in.features), in.default_cv);
}

DiagnosisInput input_for(const std::map<std::string, Curve>& truth, const std::vector<std::string>& effects, std::uint64_t seed) {
  DiagnosisInput in;
  in.base = base_tests();
  for (const auto& [t, c] : in.base) in.context[t] = ctx;
  in.context["axial_tension"].rig_speed = 2e-3 / 60;
  for (const auto& e : effects) in.effects.push_back(&require_effect(e, "test"));
  observe(in, truth, seed);
  return in;
}

// A material effect's stand-in for simulations: the base tests with every peak x `factor`, the
// stiffness kept.
std::map<std::string, Curve> peaks_scaled(double factor) {
  std::map<std::string, Curve> m;
  for (const auto& [t, c] : base_tests()) {
    const double peak = *std::max_element(c.force.begin(), c.force.end());
    const double k = c.force[10] / c.displacement[10];
    m[t] = brittle(k, peak * factor);
  }
  return m;
}

}  // namespace

TEST_CASE("fixture compliance: the series spring's slope and no change of the peak", "[diagnosis]") {
  const Curve c = brittle(100e3, 100);  // 100 N/mm
  const auto& e = require_effect("fixture_compliance", "test");
  const double C = 5e-6;  // 5 mm/kN
  const Curve t = apply_transform(e, {C}, c, ctx);
  const auto f = curve_feature_values(t, {});
  REQUIRE(f.at("linear_slope") == Approx(1e-3 / (1 / 100e3 + C)).epsilon(1e-9));  // N/mm
  REQUIRE(f.at("peak") == Approx(100).epsilon(1e-12));
  REQUIRE(f.at("displacement_at_peak") == Approx(1 + C * 100 * 1e3).epsilon(1e-9));  // 1 mm + C F
  for (size_t k = 1; k < t.displacement.size(); ++k) REQUIRE(t.displacement[k] >= t.displacement[k - 1]);
}

TEST_CASE("sensor lowpass: a ramp lags by tau, the force by k v tau", "[diagnosis]") {
  Curve c;
  for (int i = 0; i <= 2000; ++i) {  // 100 N/mm for 2 mm, at 15 mm/min: 8 s
    c.displacement.push_back(1e-6 * i);
    c.force.push_back(100e3 * 1e-6 * i);
  }
  const double tau = 0.5;
  const Curve t = apply_transform(require_effect("sensor_lowpass", "test"), {tau}, c, ctx);
  // after many tau the first-order lag of a ramp is exactly F - (dF/dt) tau
  const double rate = 100e3 * ctx.rig_speed;  // N/s
  REQUIRE(c.force.back() - t.force.back() == Approx(rate * tau).epsilon(1e-6));
}

TEST_CASE("diameter and rate: the scale laws", "[diagnosis]") {
  const Curve c = brittle(100e3, 100);
  const Curve d = apply_transform(require_effect("diameter", "test"), {1.05}, c, ctx);
  REQUIRE(curve_feature_values(d, {}).at("peak") == Approx(100 * 1.05 * 1.05).epsilon(1e-12));
  REQUIRE(curve_feature_values(d, {}).at("displacement_at_peak") == Approx(1.05).epsilon(1e-12));
  TestContext slow = ctx;
  slow.rig_speed = ctx.reference_speed / 10;  // a decade slower
  const Curve r = apply_transform(require_effect("rate", "test"), {0.08}, c, slow);
  REQUIRE(curve_feature_values(r, {}).at("peak") == Approx(100 * 0.92).epsilon(1e-12));
}

TEST_CASE("the cutting bench: the tester's load-cell lag is not laid over its simulated sensor, the rate is", "[diagnosis]") {
  // A cut (docs/gap.md, "The cutting bench as a test"): 10 ms to a 90 N peak at the bench's 0.6 m/s
  // feed, 3.4 decades above the 15 mm/min the base set stands for.
  const TestContext cut{0.6, 15e-3 / 60, 2, false};
  const Curve c = brittle(90 / 6e-3, 90);
  const Curve lag = apply_transform(require_effect("sensor_lowpass", "test"), {0.01}, c, cut);
  REQUIRE(lag.force == c.force);
  REQUIRE(lag.displacement == c.displacement);
  TestContext tester = cut;
  tester.tester_load_cell = true;  // the same curve read by a tester's load cell with tau = 10 ms: lower
  REQUIRE(curve_feature_values(apply_transform(require_effect("sensor_lowpass", "test"), {0.01}, c, tester), {}).at("peak") <
          0.8 * 90);
  const Curve r = apply_transform(require_effect("rate", "test"), {0.05}, c, cut);
  REQUIRE(curve_feature_values(r, {}).at("peak") == Approx(90 * (1 + 0.05 * std::log10(0.6 / (15e-3 / 60)))).epsilon(1e-12));
}

TEST_CASE("seating toe: the displacement at peak grows by delta0 / 1.05, the peak not at all", "[diagnosis]") {
  const Curve c = brittle(100e3, 100);
  const Curve t = apply_transform(require_effect("seating_toe", "test"), {0.2e-3}, c, ctx);
  const auto f = curve_feature_values(t, {});
  REQUIRE(f.at("displacement_at_peak") == Approx(1 + 0.2 / 1.05).epsilon(1e-9));
  REQUIRE(f.at("peak") == Approx(100));
  REQUIRE(f.at("toe") > 0.05);  // a toe where the base has none
}

TEST_CASE("the effect library: unknown and unavailable effects are one clear error", "[diagnosis]") {
  REQUIRE_THROWS_WITH(require_effect("bark_beetles", "gap.toml: effects.try"),
                      Catch::Contains("gap.toml: effects.try: unknown effect 'bark_beetles'") &&
                          Catch::Contains("anisotropy, phloem"));
  // all nine of the effects are there and available
  for (const char* name : {"anisotropy", "phloem", "strength_scatter", "softening", "diameter", "fixture_compliance",
                           "seating_toe", "sensor_lowpass", "rate"})
    REQUIRE(require_effect(name, "gap.toml").name == name);
  REQUIRE(require_effect("softening", "gap.toml").parameters.at(0).keys.at(0) == "bond.softening_ratio");
  // every available effect has a prior, its source and a parameter
  for (const auto& e : effect_library()) {
    if (!e.available) continue;
    REQUIRE(!e.info.prior_source.empty());
    REQUIRE(!e.info.parameters.empty());
    for (const auto& p : e.info.parameters) REQUIRE(p.prior_lo < p.prior_hi);
  }
}

TEST_CASE("the diagnosis finds a withheld fixture compliance and its magnitude", "[diagnosis]") {
  const auto& fc = require_effect("fixture_compliance", "test");
  std::map<std::string, Curve> truth = base_tests();
  for (auto& [t, c] : truth) c = apply_transform(fc, {3e-6}, c, ctx);  // 3 mm/kN on every fixture
  const DiagnosisInput in =
      input_for(truth, {"fixture_compliance", "seating_toe", "sensor_lowpass", "diameter", "rate"}, 7);
  const Diagnosis d = diagnose(in);
  REQUIRE(d.significant());
  REQUIRE(d.answer == "fixture_compliance");
  const EffectFit& best = d.ranked.front();
  // Within the 25 %: bending's compliance is confounded with the specimens' 3 %
  // displacement scatter (0.35 mm of 3.1 mm at the peak), the other three are within 2 %.
  for (const auto& p : best.parameters) REQUIRE(p.value == Approx(3.0).epsilon(0.25));  // mm/kN
  REQUIRE(best.heldout_after < 0.4 * best.heldout_before);
}

TEST_CASE("the fitted fixture compliance over eight sets of specimens: within 25 %, typically 10 %", "[diagnosis]") {
  const auto& fc = require_effect("fixture_compliance", "test");
  std::map<std::string, Curve> truth = base_tests();
  for (auto& [t, c] : truth) c = apply_transform(fc, {3e-6}, c, ctx);
  std::vector<double> worst;  // per seed, the largest relative error over the four tests
  for (int seed = 1; seed <= 8; ++seed) {
    const Diagnosis d = diagnose(input_for(truth, {"fixture_compliance"}, seed));
    double e = 0;
    for (const auto& p : d.ranked.front().parameters) e = std::max(e, std::abs(p.value / 3.0 - 1));
    worst.push_back(e);
  }
  std::sort(worst.begin(), worst.end());
  CHECK(worst.back() < 0.25);
  CHECK(0.5 * (worst[3] + worst[4]) < 0.10);  // the median
}

TEST_CASE("Pearson's r: +1 and -1 on lines, NaN without spread or pairs", "[diagnosis]") {
  CHECK(correlation({1, 2, 3, 4}, {3, 5, 7, 9}) == Approx(1.0));
  CHECK(correlation({1, 2, 3, 4}, {4, 3, 2, 1}) == Approx(-1.0));
  CHECK(correlation({1, 2, 3, 4}, {1, 3, 2, 4}) == Approx(0.8));  // sum of products 4 over 5
  CHECK(std::isnan(correlation({1, 2, 3}, {5, 5, 5})));
  CHECK(std::isnan(correlation({1, 2}, {1, 2})));
}

TEST_CASE("a feature's noise is the standard error of the specimens' mean", "[diagnosis]") {
  const DiagnosisInput in = input_for(base_tests(), {}, 3);
  int checked = 0;
  for (const auto& o : in.observations) {
    if (o.test != "radial_compression" || o.feature != "peak") continue;
    // 10 specimens with 5 % force scatter: their sd is about 65 N, the mean's error about 21 N
    REQUIRE(o.scale_from_sd);
    CHECK(o.scale > 0.025 * 1300 / std::sqrt(10.0));
    CHECK(o.scale < 0.1 * 1300 / std::sqrt(10.0));
    // one force factor per specimen scales its peak and its energy alike
    REQUIRE(o.correlation.count("energy_to_peak"));
    CHECK(o.correlation.at("energy_to_peak") > 0.8);
    CHECK(o.correlation.at("energy_to_peak") <= 1.0);
    ++checked;
  }
  REQUIRE(checked == 1);
}

TEST_CASE("a diameter 3 % off, inside the specimens' 5 % scatter, is found from their mean", "[diagnosis]") {
  const auto& di = require_effect("diameter", "test");
  std::map<std::string, Curve> truth = base_tests();
  for (auto& [t, c] : truth) c = apply_transform(di, {1.03}, c, ctx);
  const Diagnosis d = diagnose(input_for(truth, {"fixture_compliance", "sensor_lowpass", "diameter", "rate"}, 5));
  REQUIRE(d.answer == "diameter");
  REQUIRE(d.ranked.front().parameters.front().value == Approx(1.03).epsilon(0.01));
}

TEST_CASE("the diagnosis answers none when the data are the base model with noise", "[diagnosis]") {
  const DiagnosisInput in = input_for(base_tests(), {"fixture_compliance", "sensor_lowpass", "diameter", "rate"}, 11);
  const Diagnosis d = diagnose(in);
  REQUIRE(d.answer == "none");
  // the single-feature test behind an effect's evidence: Student's t of the 10 specimens' 9
  // degrees of freedom at 1 - 0.05 / (2 n), squared; the worst feature within it
  const double t = boost::math::quantile(boost::math::students_t(9), 1 - 0.05 / (2.0 * d.n));
  CHECK(d.single_threshold == Approx(t * t).epsilon(1e-12));
  const double z = boost::math::quantile(boost::math::normal(), 1 - 0.05 / (2.0 * d.n));
  CHECK(d.single_threshold > 1.5 * z * z);  // ten specimens' sd is itself uncertain: t's tails, not a normal's
  CHECK(d.max_z2 < d.single_threshold);
}

TEST_CASE("a material effect: the surrogate through simulated levels recovers the truth between them", "[diagnosis]") {
  // A stand-in for simulations: the peak of every test ~ strength_ratio^0.5 (exactly a plane in
  // ln(feature) over ln(ratio), which the surrogate reproduces), the stiffness untouched.
  auto at = [](double ratio) { return peaks_scaled(std::sqrt(ratio / 0.05)); };
  DiagnosisInput in = input_for(at(0.035), {"anisotropy", "diameter", "rate"}, 3);
  in.base = at(0.05);
  in.base_values["anisotropy"] = {0.05, 0.05};
  in.levels["anisotropy"] = {{{0.025, 0.05}, at(0.025)}, {{0.05, 0.008}, at(0.05)}};
  observe(in, at(0.035), 3);  // against this base
  const Diagnosis dg = diagnose(in);
  REQUIRE(dg.answer == "anisotropy");
  REQUIRE(dg.ranked.front().parameters[0].value == Approx(0.035).epsilon(0.1));
}


TEST_CASE("a material effect: the fit searches from every simulated point, not only from the box's starts", "[diagnosis]") {
  // A stand-in for a fracture's failure modes: the peaks fall to 0.9 of the base's at a strength
  // ratio of 0.06 (a local minimum the box's starts all reach) and to 0.8 at 0.027, past a rise
  // to 1.3 at 0.033. The data are the 0.8 point: only a search that starts from the simulated
  // points finds it (the surrogate is exact there).
  const std::map<double, double> peak_factor = {{0.025, 1.3}, {0.027, 0.8}, {0.033, 1.3}, {0.04, 1.2},
                                                {0.05, 1.0},  {0.06, 0.9},  {0.1, 1.3}};
  auto at = [&](double ratio) { return peaks_scaled(peak_factor.at(ratio)); };
  DiagnosisInput in = input_for(at(0.027), {"anisotropy"}, 5);
  in.base = at(0.05);
  in.base_values["anisotropy"] = {0.05, 0.05};
  for (const auto& [r, f] : peak_factor)
    if (r != 0.05) in.levels["anisotropy"].push_back({{r, 0.05}, at(r)});
  in.levels["anisotropy"].push_back({{0.05, 0.008}, at(0.05)});
  observe(in, at(0.027), 5);  // against this base
  const Diagnosis dg = diagnose(in);
  REQUIRE(dg.answer == "anisotropy");
  REQUIRE(dg.ranked.front().parameters[0].value == Approx(0.027).epsilon(0.05));
  // the misfit left is the specimens' noise, not the 0.9 basin's 12 % peaks
  REQUIRE(dg.ranked.front().misfit_after < dg.threshold);
}

TEST_CASE("synthetic specimens are drawn in turn from the true stems given", "[diagnosis]") {
  // two draws of a scattered model: peaks 100 and 120 N; no specimen scatter, no noise
  const std::vector<std::map<std::string, Curve>> draws = {{{"axial_tension", brittle(600e3, 100)}},
                                                           {{"axial_tension", brittle(600e3, 120)}}};
  const MeasuredData m = synthetic_measured(draws, {{"axial_tension", 1.1e-3}}, SyntheticSpec{5, 0, 0, 0}, 7);
  const auto& rows = m.tests.at("axial_tension");
  REQUIRE(rows.size() == 5);
  for (size_t i = 0; i < rows.size(); ++i) CHECK(rows[i].peak == Approx(i % 2 ? 120.0 : 100.0).epsilon(1e-12));
  CHECK_THROWS_AS(synthetic_measured({}, {}, SyntheticSpec{}, 1), sim::UserError);
}

TEST_CASE("a thin gap: a diameter 1.5 % off, within chi-square over all the features, is a gap by the transform's evidence", "[diagnosis]") {
  const auto& di = require_effect("diameter", "test");
  std::map<std::string, Curve> truth = base_tests();
  for (auto& [t, c] : truth) c = apply_transform(di, {1.015}, c, ctx);
  const Diagnosis d = diagnose(input_for(truth, {"fixture_compliance", "sensor_lowpass", "diameter", "rate"}, 5));
  REQUIRE(d.base_misfit < d.threshold);      // the sum over 32 features does not see it (41.5 against 46.2)
  REQUIRE(d.max_z2 < d.single_threshold);    // nor does any one feature: before the smooth route, "none"
  CHECK(d.route == GapRoute::smooth_effect);
  CHECK(d.smooth_signal == "diameter");
  REQUIRE(d.answer == "diameter");
  CHECK(d.ranked.front().parameters.front().value == Approx(1.015).epsilon(0.005));
}

TEST_CASE("a simulator check: its misfit is the curves' own, and rough only when far above the surrogate's", "[diagnosis]") {
  auto at = [](double ratio) { return peaks_scaled(std::sqrt(ratio / 0.05)); };
  DiagnosisInput in = input_for(at(0.035), {"anisotropy"}, 3);
  in.base = at(0.05);
  in.base_values["anisotropy"] = {0.05, 0.05};
  in.levels["anisotropy"] = {{{0.025, 0.05}, at(0.025)}, {{0.05, 0.008}, at(0.05)}};
  observe(in, at(0.035), 3);
  const Diagnosis dg = diagnose(in);
  // the base's curves give the base's misfit; the truth's curves a misfit within the noise
  REQUIRE(misfit_of_curves(in.base, in) == Approx(dg.base_misfit).epsilon(1e-12));
  REQUIRE(misfit_of_curves(at(0.035), in) < dg.threshold);
  REQUIRE(misfit_of_curves(at(0.035), in) < 0.01 * dg.base_misfit);
  SimulatorCheck c{"anisotropy", 1, {}, 10, 15};
  REQUIRE_FALSE(check_is_rough(c, dg.threshold));  // within twice the surrogate's
  c.simulated_misfit = 10 + dg.threshold;           // beyond twice, but only by the threshold
  REQUIRE_FALSE(check_is_rough(c, 2 * dg.threshold));
  c.simulated_misfit = 10 + 3 * dg.threshold;
  REQUIRE(check_is_rough(c, dg.threshold));
  REQUIRE(dg.checks.empty());  // diagnose runs no simulation: the study fills them
}
