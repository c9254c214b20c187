#pragma once
// The belt between the motor pulley and the cutter's pulley: a compliant coupling, not a gear.
// The belt's span is a spring-damper on the difference of the two rim travels,
//     F = k (r1 theta1 - r2 theta2 - slip) + c (r1 omega1 - r2 omega2),
// and the belt slips when |F| would exceed what friction can transmit (Euler-Eytelwein for a
// flat or V belt with pretension T0, wrap angle phi and friction mu:
//     F_max = 2 T0 (e^(mu phi) - 1) / (e^(mu phi) + 1)),
// the excess stretch then going into `slip`. F acts as the torque -F r1 on the motor and
// +F r2 on the cutter: the speed ratio is r1 / r2 only while the belt holds.
namespace machine {

struct BeltSpec {
  double driver_diameter = 0.080;  // m, on the motor
  double driven_diameter = 0.200;  // m, on the cutter shaft
  double stiffness = 2e5;          // N/m, of the tight span
  double damping = 50;             // N s/m
  double pretension = 400;         // N
  double friction = 0.5;           // belt on pulley (V-belt effective)
  double wrap_angle = 3.14159265358979;  // rad, on the smaller pulley
};

class BeltDrive {
 public:
  explicit BeltDrive(const BeltSpec& s);  // throws sim::UserError on a bad spec
  // Advances the stretch over dt with the shafts' speeds (rad/s) and returns the span force (N).
  double update(double omega_driver, double omega_driven, double dt);
  double force() const { return force_; }
  double max_force() const { return f_max_; }
  double slip() const { return slip_; }      // m of belt slipped in all
  bool slipping() const { return slipping_; }
  double ratio() const { return spec_.driven_diameter / spec_.driver_diameter; }  // driver / driven speed
  const BeltSpec& spec() const { return spec_; }

 private:
  BeltSpec spec_;
  double f_max_, stretch_ = 0, slip_ = 0, force_ = 0;
  bool slipping_ = false;
};

}  // namespace machine
