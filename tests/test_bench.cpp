// The bench without a stem (issue 5's no-load tests): the motor's Kloss curve at its name-plate
// points; the cutter spins up to 600 rpm and holds it; under a constant braking torque it
// settles where the motor curve and the belt ratio say; past its friction limit the belt
// slips and transmits just that limit; the carriage holds 0.6 m/s and the sensor reads an
// applied resistance within 1 %.
#include <catch2/catch.hpp>
#include <cmath>

#include "machine/bench.hpp"

namespace {
constexpr double kRpm = 2 * 3.14159265358979323846 / 60;

// steady cutter speed under a braking torque Tb: T_m(r w) r = Tb + b w (bisection)
double steady_cutter_omega(const machine::Bench& b, double Tb) {
  const double r = b.belt().ratio(), damp = b.spec().bearing_damping;
  double lo = 0, hi = b.motor().synchronous_omega() / r;
  for (int k = 0; k < 200; ++k) {
    const double w = 0.5 * (lo + hi);
    const double excess = b.motor().torque(r * w) * r - Tb - damp * w;
    (excess > 0 ? lo : hi) = w;
  }
  return 0.5 * (lo + hi);
}
void run(machine::Bench& b, double seconds, const machine::BodyLoad& cutter = {}, const machine::BodyLoad& carriage = {}) {
  const long n = std::lround(seconds / b.spec().step);
  for (long k = 0; k < n; ++k) b.step(cutter, carriage);
}
machine::BodyLoad brake(double T) {
  machine::BodyLoad l;
  l.torque = -T * machine::BenchSpec{}.cutter_axis;
  return l;
}
}  // namespace

TEST_CASE("Induction motor: rated torque at rated speed, none at synchronous speed, the breakdown torque at its slip", "[machine][bench]") {
  const machine::InductionMotor m(machine::InductionMotorSpec{});  // 1.5 kW, 1440 / 1500 rpm, T_b = 2.5 T_r
  const double Tr = 1.5e3 / (1440 * kRpm);
  CHECK(m.rated_torque() == Approx(Tr));
  CHECK(m.torque(1440 * kRpm) == Approx(Tr).epsilon(1e-12));
  CHECK(m.torque(1500 * kRpm) == 0);
  CHECK(m.torque((1 - m.breakdown_slip()) * 1500 * kRpm) == Approx(2.5 * Tr).epsilon(1e-12));
  CHECK(m.torque(1500 * kRpm * 1.01) < 0);  // above synchronous speed it brakes (generates)
  machine::InductionMotorSpec bad;
  bad.rated_speed = 1600;
  CHECK_THROWS_WITH(machine::InductionMotor(bad), Catch::Contains("rated_speed"));
}

TEST_CASE("Bench, no load: the cutter spins up to 600 rpm and holds it", "[machine][bench]") {
  machine::Bench b(machine::BenchSpec{});  // belt 80 / 200 mm: 1500 rpm / 2.5 = 600 rpm
  run(b, 3.0);
  const double w1 = b.signals().cutter_omega;
  run(b, 0.5);
  const double w2 = b.signals().cutter_omega;
  CHECK(w2 / kRpm == Approx(600).epsilon(0.005));
  CHECK(w2 == Approx(steady_cutter_omega(b, 0)).epsilon(1e-4));
  CHECK(std::abs(w2 - w1) / w2 < 1e-4);  // held
  CHECK(b.signals().motor_omega == Approx(2.5 * w2).epsilon(1e-4));  // the belt holds: the ratio is the pulleys'
  CHECK(!b.signals().belt_slipping);
}

TEST_CASE("Bench, braking torque: the cutter settles where the motor curve and the belt ratio say", "[machine][bench]") {
  machine::Bench b(machine::BenchSpec{});
  b.set_cutter_speed(600 * kRpm);
  run(b, 3.0, brake(15.0));  // 15 N m at the cutter: 6 N m at the motor, 150 N in the belt
  const double w = b.signals().cutter_omega, w_expected = steady_cutter_omega(b, 15.0);
  CHECK(w == Approx(w_expected).epsilon(1e-3));
  CHECK(w / kRpm < 597);  // it did slow: the motor needs slip to give torque
  CHECK(b.signals().belt_force == Approx((15.0 + b.spec().bearing_damping * w) / 0.1).epsilon(2e-3));
  CHECK(b.signals().motor_torque == Approx(b.motor().torque(b.signals().motor_omega)));
}

TEST_CASE("Bench, overload: the belt slips and transmits its friction limit", "[machine][bench]") {
  machine::Bench b(machine::BenchSpec{});
  b.set_cutter_speed(600 * kRpm);
  run(b, 0.5);
  const double Fmax = b.belt().max_force();  // 2 T0 (e^(mu phi) - 1) / (e^(mu phi) + 1)
  CHECK(Fmax == Approx(2 * 400 * (std::exp(0.5 * 3.14159265358979) - 1) / (std::exp(0.5 * 3.14159265358979) + 1)));
  const double T = 80.0;  // more than the belt can give the cutter (Fmax r2 = 52 N m)
  run(b, 0.05, brake(T));
  const double w0 = b.signals().cutter_omega;
  run(b, 0.1, brake(T));
  const double w1 = b.signals().cutter_omega;
  CHECK(b.signals().belt_slipping);
  CHECK(std::abs(b.signals().belt_force) == Approx(Fmax));
  // the cutter decelerates at (F_max r2 - T - b w) / I
  const double alpha = (w1 - w0) / 0.1, w_mid = 0.5 * (w0 + w1);
  CHECK(alpha == Approx((Fmax * 0.1 - T - b.spec().bearing_damping * w_mid) / 0.05).epsilon(0.01));
  CHECK(b.belt().slip() > 0);
}

TEST_CASE("Bench, carriage: the drive holds 0.6 m/s and the sensor reads the applied resistance within 1 %", "[machine][bench]") {
  machine::Bench b(machine::BenchSpec{});
  machine::BodyLoad resist;
  resist.force = -250.0 * machine::BenchSpec{}.feed_direction;  // N, against the feed
  run(b, 0.5, {}, resist);
  CHECK(b.signals().carriage_speed == Approx(0.6).epsilon(0.01));
  CHECK(b.signals().sensor_force == Approx(250.0).epsilon(0.01));
  // the carriage's pose for the DEM: moved along the feed by what the drive covered, less the sensor's stretch
  const double travel = b.carriage().origin.x() - machine::BenchSpec{}.carriage_start.x();
  CHECK(travel == Approx(b.signals().carriage_position).margin(1e-12));
  CHECK(b.carriage().origin.y() == Approx(0).margin(1e-9));
  CHECK(b.carriage().velocity.x() == Approx(0.6).epsilon(0.01));
}
