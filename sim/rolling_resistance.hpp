#pragma once
// Rolling resistance at a contact (docs/physics.md, "Contact laws"), two models:
//  - constant_torque: EDEM's "standard rolling friction" (the study's), a torque against each
//    sphere's own spin. Capped at I |w| / dt, so it is, wherever the cap binds, a viscous drag
//    on the absolute spin with the coefficient I / dt: a force that depends on the step, and
//    that also brakes the rigid rotation of a bonded piece (docs/machine.md, "The DEM's step
//    in a cut").
//  - elastic_plastic: a rolling spring on the relative rotation of the two bodies, held at the
//    same limit torque (Ai, Chen, Rotter and Ooi 2011, model type C without its dashpot;
//    LIGGGHTS's epsd2). The same limit, free of the step, and zero for bodies that turn together.
#include <algorithm>
#include <cmath>

#include "sim/types.hpp"

namespace sim {

enum class RollingModel { constant_torque, elastic_plastic };

// constant_torque: T_r = -mu_r |F_n| R_i w_i / |w_i|, on each sphere, capped at I |w_i| / dt
// (one step may stop a spin but never reverse it; without the cap a resting sphere chatters
// about w = 0).
inline Vec3 rolling_torque(double mu_r, double fn_abs, double radius, const Vec3& w,
                           double inertia, double dt) {
  const double wn = w.norm();
  if (wn < 1e-300 || mu_r == 0.0) return Vec3::Zero();
  const double t = std::min(mu_r * fn_abs * radius, inertia * wn / dt);
  return (-t / wn) * w;
}

// elastic_plastic, the torque on "self" (the other body gets its negative):
//   M_r <- M_r - k_r w_rel,t dt,   |M_r| <= mu_r |F_n| R_r,
//   k_r = 2.25 mu_r^2 R_r^2 k_n    (Iwashita and Oda 1998; Wensrich and Katterfeld 2012)
// with w_rel = w_self - w_other, its part in the contact plane (rolling; the twist about n is
// not resisted), k_n = |F_n,el| / delta the Hertz secant stiffness, and R_r the rolling radius:
// the sphere's for a wall, 2 R_i R_j / (R_i + R_j) for two spheres, so that for equal spheres
// the limit torque is EDEM's mu_r |F_n| R_i. `m` is the spring's torque, N m, kept between steps
// and turned with the contact plane as the tangential spring is.
inline Vec3 rolling_spring_torque(double mu_r, double fn_abs, double kn_secant, double r_roll, const Vec3& n,
                                  const Vec3& w_rel, double dt, Vec3& m) {
  if (mu_r == 0.0) return Vec3::Zero();
  m -= m.dot(n) * n;  // into the current plane (a turn per step of ~1e-5 rad: no renormalisation)
  const Vec3 w_roll = w_rel - w_rel.dot(n) * n;
  m -= (2.25 * mu_r * mu_r * r_roll * r_roll * kn_secant * dt) * w_roll;
  const double m_max = mu_r * fn_abs * r_roll, m_abs = m.norm();
  if (m_abs > m_max) m *= m_max / m_abs;
  return m;
}

}  // namespace sim
