#pragma once
// Hertz-Mindlin (no slip) contact with restitution damping and a Coulomb limit, as EDEM
// implements it (docs/physics.md, "Contact laws"; Tsuji et al. 1992 damping; Mindlin 1949 no-slip
// tangential stiffness). Inline: it is the innermost call of the contact loop.
#include <algorithm>
#include <cmath>

#include "sim/material.hpp"
#include "sim/types.hpp"

namespace sim {

// One contact seen from "self" (the body that receives +force):
//   n      unit normal pointing from the other body to self
//   delta  overlap, m (> 0)
//   v_rel  velocity of self relative to the other body at the contact point, m/s
struct ContactInput {
  Vec3 n;
  double delta;
  Vec3 v_rel;
  double r_star;  // R*, m
  double m_star;  // m*, kg
};

struct ContactOutput {
  Vec3 force;       // on self, N
  double fn_abs;    // |normal force|, N (for rolling friction)
  double kn_secant; // F_n,el / delta, N/m (the rolling spring's stiffness scales with it)
};

// Rotates a stored tangential vector into the current tangent plane, keeping its length
// (the history must turn with the contact frame, or it does work from nothing).
inline void rotate_into_plane(Vec3& h, const Vec3& n) {
  const double len = h.norm();
  if (len == 0.0) return;
  h -= h.dot(n) * n;
  const double len2 = h.norm();
  if (len2 > 0.0) h *= len / len2;
}

// history: tangential spring displacement (m), updated in place.
inline ContactOutput hertz_mindlin(const ContactInput& c, const PairProps& p, double dt,
                                   Vec3& history) {
  constexpr double k56 = 1.8257418583505538;  // 2 sqrt(5/6)
  const double sqrt_rd = std::sqrt(c.r_star * c.delta);
  // Normal: F_n = 4/3 E* sqrt(R*) d^(3/2); S_n = 2 E* sqrt(R* d);
  //         damping -2 sqrt(5/6) beta sqrt(S_n m*) v_n  (beta < 0, so this opposes v_n)
  const double s_n = 2.0 * p.e_star * sqrt_rd;
  const double vn = c.v_rel.dot(c.n);
  const double fn_el = 4.0 / 3.0 * p.e_star * sqrt_rd * c.delta;
  const double fn = fn_el + k56 * p.beta * std::sqrt(s_n * c.m_star) * vn;
  // No clamp of fn at zero: the contact ends when the overlap does (EDEM's choice); this is
  // what makes the restitution delivered equal the restitution asked for (tests/test_hertz).
  // Tangential: S_t = 8 G* sqrt(R* d); F_t = -S_t delta_t - 2 sqrt(5/6) beta sqrt(S_t m*) v_t
  const Vec3 vt = c.v_rel - vn * c.n;
  rotate_into_plane(history, c.n);
  history += vt * dt;
  const double s_t = 8.0 * p.g_star * sqrt_rd;
  Vec3 ft = -s_t * history + k56 * p.beta * std::sqrt(s_t * c.m_star) * vt;
  // Coulomb limit |F_t| <= mu_s |F_n|: slide, and keep the spring at the limit.
  const double ft_max = p.mu_s * std::abs(fn);
  const double ft_abs = ft.norm();
  if (ft_abs > ft_max) {
    ft *= ft_max / ft_abs;
    history = -ft / s_t;
  }
  return {fn * c.n + ft, std::abs(fn), fn_el / c.delta};
}

}  // namespace sim
