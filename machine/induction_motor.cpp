#include "machine/induction_motor.hpp"

#include <cmath>
#include <string>

#include "sim/types.hpp"

namespace machine {

InductionMotor::InductionMotor(const InductionMotorSpec& s) : spec_(s) {
  if (!(s.rated_power > 0)) throw sim::UserError("motor: rated_power must be > 0");
  if (!(s.synchronous_speed > 0)) throw sim::UserError("motor: synchronous_speed must be > 0");
  if (!(s.rated_speed > 0 && s.rated_speed < s.synchronous_speed))
    throw sim::UserError("motor: rated_speed must be between 0 and the synchronous speed (" +
                         std::to_string(s.synchronous_speed) + " rpm)");
  if (!(s.breakdown_ratio > 1)) throw sim::UserError("motor: breakdown_ratio (T_b / T_r) must be > 1");
  if (!(s.rotor_inertia > 0)) throw sim::UserError("motor: rotor_inertia must be > 0");
  const double rpm = 2 * sim::kPi / 60;
  w_sync_ = s.synchronous_speed * rpm;
  const double w_r = s.rated_speed * rpm;
  t_rated_ = s.rated_power / w_r;
  t_break_ = s.breakdown_ratio * t_rated_;
  const double s_r = 1 - w_r / w_sync_;
  s_break_ = s_r * (s.breakdown_ratio + std::sqrt(s.breakdown_ratio * s.breakdown_ratio - 1));
}

double InductionMotor::torque(double omega) const {
  const double s = (w_sync_ - omega) / w_sync_;
  if (s == 0) return 0;
  return 2 * t_break_ / (s / s_break_ + s_break_ / s);
}

}  // namespace machine
