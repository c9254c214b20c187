#include "machine/belt_drive.hpp"

#include <cmath>

#include "sim/types.hpp"

namespace machine {

BeltDrive::BeltDrive(const BeltSpec& s) : spec_(s) {
  if (!(s.driver_diameter > 0) || !(s.driven_diameter > 0)) throw sim::UserError("belt: pulley diameters must be > 0");
  if (!(s.stiffness > 0) || !(s.damping >= 0)) throw sim::UserError("belt: stiffness must be > 0 and damping >= 0");
  if (!(s.pretension > 0) || !(s.friction > 0) || !(s.wrap_angle > 0))
    throw sim::UserError("belt: pretension, friction and wrap_angle must be > 0");
  const double e = std::exp(s.friction * s.wrap_angle);
  f_max_ = 2 * s.pretension * (e - 1) / (e + 1);
}

double BeltDrive::update(double w1, double w2, double dt) {
  const double v_rel = 0.5 * spec_.driver_diameter * w1 - 0.5 * spec_.driven_diameter * w2;  // m/s
  stretch_ += v_rel * dt;
  double f = spec_.stiffness * stretch_ + spec_.damping * v_rel;
  slipping_ = std::abs(f) > f_max_;
  if (slipping_) {
    // the belt slides on its pulley: it transmits its friction limit, and the stretch
    // relaxes to what that limit holds (the rest is slip)
    const double lim = std::copysign(f_max_, f);
    const double held = (lim - spec_.damping * v_rel) / spec_.stiffness;
    slip_ += std::abs(stretch_ - held);
    stretch_ = held;
    f = lim;
  }
  force_ = f;
  return f;
}

}  // namespace machine
