#pragma once
// The bench's drive motor: a three-phase induction motor by its name-plate values, its torque
// at shaft speed omega from Kloss's formula (the steady-state equivalent circuit with the
// stator resistance neglected):
//     T(s) = 2 T_b / (s / s_b + s_b / s),   s = (omega_s - omega) / omega_s,
// with the breakdown torque T_b = k_b T_r and the breakdown slip from the rated point,
// s_b = s_r (k_b + sqrt(k_b^2 - 1)), T_r = P_r / omega_r, s_r = 1 - omega_r / omega_s.
// Fitzgerald & Kingsley, Electric Machinery, the induction machine's torque-slip curve.
namespace machine {

struct InductionMotorSpec {
  double rated_power = 1.5e3;       // W
  double rated_speed = 1440;        // rpm, at rated power
  double synchronous_speed = 1500;  // rpm (4 poles, 50 Hz)
  double breakdown_ratio = 2.5;     // T_b / T_r
  double rotor_inertia = 4e-3;      // kg m^2, with its pulley
};

class InductionMotor {
 public:
  explicit InductionMotor(const InductionMotorSpec& s);  // throws sim::UserError on a bad spec
  double torque(double omega) const;  // N m at shaft speed omega (rad/s)
  double rated_torque() const { return t_rated_; }
  double breakdown_torque() const { return t_break_; }
  double breakdown_slip() const { return s_break_; }
  double synchronous_omega() const { return w_sync_; }  // rad/s
  const InductionMotorSpec& spec() const { return spec_; }

 private:
  InductionMotorSpec spec_;
  double w_sync_, t_rated_, t_break_, s_break_;
};

}  // namespace machine
