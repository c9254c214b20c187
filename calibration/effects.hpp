#pragma once
// The effect library of the gap diagnosis (docs/gap.md, "2. Which unmodelled effect"): each
// effect a named switch with one or two parameters and a physical prior range. Two kinds:
// - transforms of a simulated curve (the measurement chain, the specimen's size, the rate):
//   they cost nothing, and apply_transform below is their law;
// - material effects: parameter-file keys that a simulation of the lab tests must be run with
//   (the caller runs them at a few levels; calibration/diagnosis.hpp interpolates between them).
// SI inside; each parameter states the unit it is printed in.
#include <string>
#include <vector>

namespace calibration {

enum class EffectKind { transform, material };
// shared: one value for every test; per_test: one value per test (each test has its own fixture).
enum class EffectScope { shared, per_test };
// The coordinate a parameter is fitted and interpolated in.
enum class Coordinate { linear, log, inverse };

struct EffectParameter {
  std::string name;
  std::string unit;            // the printed unit
  double to_unit = 1;          // printed value = SI value x to_unit
  double prior_lo = 0, prior_hi = 0;  // SI
  Coordinate coordinate = Coordinate::linear;
  // The value at which a transform is absent (material effects: the base model's own value).
  double none = 0;
  // Material effects: the parameter-file keys the value is written to ("" for transforms);
  // for an inverse coordinate with value +inf (no scatter) the keys are left out.
  std::vector<std::string> keys;
};

struct EffectInfo {
  std::string name;
  std::string what;          // one line: the physics the switch adds
  std::string prior_source;  // where the prior ranges come from
  EffectKind kind;
  EffectScope scope;
  std::vector<EffectParameter> parameters;
};

// The library, in the order docs/gap.md lists it. An entry may be named but not available
// (available = false, why_not says why): naming it is then one clear error.
struct LibraryEntry {
  EffectInfo info;
  bool available;
  std::string why_not;
};
const std::vector<LibraryEntry>& effect_library();
// The effect of that name; throws UserError(where + ...) naming the known ones when unknown or
// not available.
const EffectInfo& require_effect(const std::string& name, const std::string& where);

// What a transform needs to know of the test it acts on.
struct TestContext {
  double rig_speed = 0;       // m/s, the measured test's loading speed (time = displacement / speed)
  double reference_speed = 0; // m/s, the rate the base model's parameters stand for
  double size_exponent = 2;   // n of F ~ D^n as the model scales (stem/lab_registry.hpp)
  // The force is read by the tester's load cell (sensor_lowpass applies); false for the cutting
  // bench, whose sensor the bench model simulates itself.
  bool tester_load_cell = true;
};

struct Curve {
  std::vector<double> displacement, force;  // m, N
};

// A transform effect at `values` (one per parameter, SI) applied to a simulated curve.
Curve apply_transform(const EffectInfo& effect, const std::vector<double>& values, const Curve& c, const TestContext& t);

// The coordinate of a value and back (inverse: 1 / value, with 1 / inf = 0).
double to_coordinate(Coordinate c, double v);
double from_coordinate(Coordinate c, double u);

}  // namespace calibration
