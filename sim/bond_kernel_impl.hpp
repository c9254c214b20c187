#pragma once
// The bond kernel itself, included by sim/bond_kernel.cpp (scalar), bond_kernel_avx2.cpp and
// bond_kernel_avx512.cpp. One template over the lane type V: double (one bond) or a GCC vector of
// 4 or 8 doubles (that many consecutive bonds at once, one lane each). The laws are those of
// docs/physics.md ("Parallel bonds", "Bond softening"), as sim/bonds.hpp states them; the order of
// every operation is that of the Eigen expressions it replaced (Eigen's dot and norm sum x, y, z
// left to right; its cross is (a1 b2 - a2 b1, a2 b0 - a0 b2, a0 b1 - a1 b0)), so the results did
// not move by a bit.
//
// Internal linkage throughout (anonymous namespace), and no Eigen or standard library: each
// kernel file gets its own copy built for its own instruction set.
#include "sim/bond_kernel.hpp"

#if defined(__AVX2__) || defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace sim {
namespace {

using V4 = double __attribute__((vector_size(32)));
using V8 = double __attribute__((vector_size(64)));

template <class V> constexpr int kLanes = sizeof(V) / sizeof(double);

inline double vsqrt(double a) { return __builtin_sqrt(a); }
inline double vabs(double a) { return __builtin_fabs(a); }
#if defined(__AVX2__)
inline V4 vsqrt(V4 a) { return _mm256_sqrt_pd(a); }
inline V4 vabs(V4 a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
#endif
#if defined(__AVX512F__)
inline V8 vsqrt(V8 a) { return _mm512_sqrt_pd(a); }
inline V8 vabs(V8 a) { return _mm512_abs_pd(a); }
#endif

// Lane masks: bool for one bond, an integer vector of 0 / -1 for several.
inline bool m_and(bool a, bool b) { return a && b; }
inline bool m_or(bool a, bool b) { return a || b; }
inline bool m_not(bool a) { return !a; }
inline bool m_lane(bool a, int) { return a; }
template <class M> inline M m_and(M a, M b) { return a & b; }
template <class M> inline M m_or(M a, M b) { return a | b; }
template <class M> inline M m_not(M a) { return ~a; }
template <class M> inline bool m_lane(const M& a, int l) { return a[l] != 0; }

inline double lane(double a, int) { return a; }
template <class V> inline double lane(const V& a, int l) { return a[l]; }
inline void set_lane(double& a, int, double v) { a = v; }
template <class V> inline void set_lane(V& a, int l, double v) { a[l] = v; }

template <class V> inline V splat(double s) {
  if constexpr (kLanes<V> == 1) {
    return s;
  } else {
    V r = {};
    return r + s;
  }
}

// Consecutive items k0 .. k0 + lanes - 1 of a per-bond array.
template <class V> inline V load(const double* p, long k0) {
  if constexpr (kLanes<V> == 1) {
    return p[k0];
  } else {
    V r;
    __builtin_memcpy(&r, p + k0, sizeof(V));
    return r;
  }
}

template <class V> struct V3 {
  V x, y, z;
};
template <class V> inline V3<V> operator+(const V3<V>& a, const V3<V>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class V> inline V3<V> operator-(const V3<V>& a, const V3<V>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class V> inline V3<V> operator-(const V3<V>& a) { return {-a.x, -a.y, -a.z}; }
template <class V> inline V3<V> operator*(const V& s, const V3<V>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class V> inline V dot(const V3<V>& a, const V3<V>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class V> inline V3<V> cross(const V3<V>& a, const V3<V>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class V> inline V norm(const V3<V>& a) { return vsqrt(dot(a, a)); }
template <class V, class M> inline V3<V> select(const M& m, const V3<V>& a, const V3<V>& b) {
  return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}

// Item idx[l] of a 3-per-item array in lane l (the particles of a block's bonds).
template <class V> inline V3<V> gather3(const double* p, const int* idx) {
  if constexpr (kLanes<V> == 1) {
    const double* q = p + 3 * static_cast<long>(idx[0]);
    return {q[0], q[1], q[2]};
  } else {
    V3<V> r;
    for (int l = 0; l < kLanes<V>; ++l) {
      const double* q = p + 3 * static_cast<long>(idx[l]);
      r.x[l] = q[0];
      r.y[l] = q[1];
      r.z[l] = q[2];
    }
    return r;
  }
}
// Items k0 .. k0 + lanes - 1 of a blocked per-bond vector array (sim/blocked_vec3.hpp): one
// whole-vector load or store per component (k0 is a multiple of the lane width, which divides
// the block).
inline long blocked(long k, int c) {
  constexpr long B = kBondVectorBlock;
  return (k / B) * (3 * B) + c * B + k % B;
}
template <class V> inline V3<V> load3b(const double* p, long k0) {
  return {load<V>(p + blocked(k0, 0), 0), load<V>(p + blocked(k0, 1), 0), load<V>(p + blocked(k0, 2), 0)};
}
template <class V> inline void store(double* p, const V& a) {
  if constexpr (kLanes<V> == 1) {
    *p = a;
  } else {
    __builtin_memcpy(p, &a, sizeof(V));
  }
}
template <class V> inline void store3b(double* p, long k0, const V3<V>& a) {
  store<V>(p + blocked(k0, 0), a.x);
  store<V>(p + blocked(k0, 1), a.y);
  store<V>(p + blocked(k0, 2), a.z);
}

template <int W> struct FloatLanes;
template <> struct FloatLanes<4> { using type = float __attribute__((vector_size(16))); };
template <> struct FloatLanes<8> { using type = float __attribute__((vector_size(32))); };

// Consecutive items k0 .. k0 + lanes - 1 of a per-bond array of floats (the stiffness and damper
// products, sim/bonds.hpp), each widened to double exactly.
template <class V> inline V load(const float* p, long k0) {
  if constexpr (kLanes<V> == 1) {
    return static_cast<double>(p[k0]);
  } else {
    using F = typename FloatLanes<kLanes<V>>::type;
    F f;
    __builtin_memcpy(&f, p + k0, sizeof(F));
    return __builtin_convertvector(f, V);
  }
}

// Items k0 .. k0 + lanes - 1 of a blocked per-bond vector array of floats (the outputs), each
// component rounded to the nearest float; with `stream`, by non-temporal stores (the vector
// builds; BondOutputStores in sim/bond_kernel.hpp).
template <class V> inline void store3b_float(float* p, long k0, const V3<V>& a, [[maybe_unused]] bool stream) {
  if constexpr (kLanes<V> == 1) {
    p[blocked(k0, 0)] = static_cast<float>(a.x);
    p[blocked(k0, 1)] = static_cast<float>(a.y);
    p[blocked(k0, 2)] = static_cast<float>(a.z);
  } else {
    using F = typename FloatLanes<kLanes<V>>::type;
    const F fx = __builtin_convertvector(a.x, F), fy = __builtin_convertvector(a.y, F), fz = __builtin_convertvector(a.z, F);
#if defined(__AVX2__) || defined(__AVX512F__)
    if (stream) {
      if constexpr (kLanes<V> == 8) {
        _mm256_stream_ps(p + blocked(k0, 0), reinterpret_cast<__m256>(fx));
        _mm256_stream_ps(p + blocked(k0, 1), reinterpret_cast<__m256>(fy));
        _mm256_stream_ps(p + blocked(k0, 2), reinterpret_cast<__m256>(fz));
      } else {
        _mm_stream_ps(p + blocked(k0, 0), reinterpret_cast<__m128>(fx));
        _mm_stream_ps(p + blocked(k0, 1), reinterpret_cast<__m128>(fy));
        _mm_stream_ps(p + blocked(k0, 2), reinterpret_cast<__m128>(fz));
      }
      return;
    }
#endif
    __builtin_memcpy(p + blocked(k0, 0), &fx, sizeof(F));
    __builtin_memcpy(p + blocked(k0, 1), &fy, sizeof(F));
    __builtin_memcpy(p + blocked(k0, 2), &fz, sizeof(F));
  }
}

// The lanes whose bit is set in `bits`, as a lane mask.
template <class V> inline auto lane_mask(unsigned bits) {
  if constexpr (kLanes<V> == 1) {
    return bits != 0;
  } else {
    using M = decltype(V{} > V{});
    M m = {};
    for (int l = 0; l < kLanes<V>; ++l) m[l] = ((bits >> l) & 1u) ? -1 : 0;
    return m;
  }
}

// Turns a vector stored in the old bond frame with the bond, by the small rotation theta (the
// one that carries the old normal onto the new one, plus the mean spin of the two spheres about
// the normal; Potyondy & Cundall 2004, sec. 2.3). Second order in theta, so the length is kept
// to O(theta^3) per step without a renormalisation; then projected onto the new plane.
template <class V> inline V3<V> turn_with_bond(V3<V> h, const V3<V>& theta, const V3<V>& n_new) {
  const V3<V> th = cross(theta, h);
  h = h + (th + splat<V>(0.5) * cross(theta, th));
  return h - dot(h, n_new) * n_new;
}

// The cache lines of the block of bonds a.prefetch ahead of k0 (a block's first bond), of every
// array the kernel reads or writes (sim/bond_kernel.hpp, set_bond_prefetch). The blocked
// vectors of that block start at 3 f and span three runs of 8 items.
inline void prefetch_block(const BondKernelArgs& a, long k0) {
  const long f = k0 + a.prefetch;
  if (f >= a.count) return;
  const auto read = [](const void* p) { __builtin_prefetch(p, 0); };
  const auto write = [](const void* p) { __builtin_prefetch(p, 1); };
  read(a.bi + f); read(a.bj + f); write(a.intact + f);
  if (a.held) read(a.held + f);
  read(a.knA + f); read(a.ksA + f); read(a.knI + f); read(a.ksJ + f);
  read(a.inv_area + f); read(a.rb_I + f); read(a.rb_J + f); read(a.inv_smax + f); read(a.inv_tmax + f);
  if (a.c_n) { read(a.c_n + f); read(a.c_t + f); read(a.c_tw + f); read(a.c_b + f); }
  if (a.inv_scmax) read(a.inv_scmax + f);
  if (a.lambda) { read(a.lambda + f); write(a.damage + f); }
  if (a.load_start) write(a.load_start + f);
  write(a.fn + f); write(a.mn + f);
  for (long c = 0; c < 3 * kBondVectorBlock; c += kBondVectorBlock) {
    write(a.ft + 3 * f + c); write(a.mt + 3 * f + c); write(a.nv + 3 * f + c);
  }
  for (long c = 0; c < 3 * kBondVectorBlock; c += 2 * kBondVectorBlock) {  // floats: 16 to a line
    write(a.force_j + 3 * f + c); write(a.torque_i + 3 * f + c); write(a.torque_j + 3 * f + c);
  }
}

// The bonds k0 .. k0 + lanes - 1 for one step (docs/physics.md, "Parallel bonds").
template <class V> inline void bond_block(const BondKernelArgs& a, long k0, const BondBreakSink& sink) {
  constexpr int W = kLanes<V>;
  if (a.prefetch && k0 % kBondVectorBlock == 0) prefetch_block(a, k0);
  unsigned live = 0;
  for (int l = 0; l < W; ++l)
    live |= static_cast<unsigned>(a.intact[k0 + l] != 0 && !(a.held && a.held[k0 + l])) << l;
  if (!live) return;
  const double dt = a.dt;
  const V3<V> xi = gather3<V>(a.x, a.bi + k0), xj = gather3<V>(a.x, a.bj + k0);
  const V3<V> vi = gather3<V>(a.v, a.bi + k0), vj = gather3<V>(a.v, a.bj + k0);
  const V3<V> wi = gather3<V>(a.w, a.bi + k0), wj = gather3<V>(a.w, a.bj + k0);
  const V3<V> d = xj - xi;
  const V len = norm(d);
  const V3<V> n = (splat<V>(1.0) / len) * d;
  const V3<V> n_old = load3b<V>(a.nv, k0);
  // The velocities are mid-step ones, so the kinematics are split along the mid-step normal
  // (second-order accurate: a rigidly turning pair then shows no relative motion). Its length
  // is cos(phi/2) for a turn phi per step (~1e-5 rad): 1 to within 1e-11.
  const V3<V> nm = splat<V>(0.5) * (n_old + n);
  const V half = splat<V>(0.5) * len;  // the bond's contact point is the midpoint
  // Relative velocity of j with respect to i at the midpoint, and relative spin.
  const V3<V> wsum = wi + wj;
  const V3<V> vrel = (vj - vi) - cross(half * wsum, nm);
  const V vn = dot(vrel, nm);
  const V3<V> vt = vrel - vn * nm;
  const V3<V> wrel = wj - wi;
  const V wn = dot(wrel, nm);
  const V3<V> wt = wrel - wn * nm;
  const V3<V> theta = cross(n_old, n) + ((splat<V>(0.5 * dt)) * dot(wsum, n)) * n;
  const V3<V> ft_old = load3b<V>(a.ft, k0), mt_old = load3b<V>(a.mt, k0);
  V3<V> f_t = turn_with_bond(ft_old, theta, n);
  V3<V> m_t = turn_with_bond(mt_old, theta, n);
  // dF_n = -k_n A v_n dt ; dF_t = -k_s A v_t dt ; dM_n = -k_s J w_n dt ; dM_t = -k_n I w_t dt
  // (tangential increments projected onto the new plane, where the stored vectors live)
  const V fn_old = load<V>(a.fn, k0), mn_old = load<V>(a.mn, k0);
  V f_n = fn_old - (load<V>(a.knA, k0) * dt) * vn;
  f_t = f_t - (load<V>(a.ksA, k0) * dt) * (vt - dot(vt, n) * n);
  const V m_n = mn_old - (load<V>(a.ksJ, k0) * dt) * wn;
  m_t = m_t - (load<V>(a.knI, k0) * dt) * (wt - dot(wt, n) * n);
  const V inv_area = load<V>(a.inv_area, k0);
  V rc = {};
  if (a.inv_scmax && a.crush_plateau) {
    // Crushing at a plateau (docs/physics.md, "Crushing at a plateau"): the axial compression F_n / A is
    // capped at sigma_c,max (return mapping of a perfectly plastic spring: the stored force is the
    // capped one, so an unloading starts from the cap and the excess shortening stays).
    rc = (f_n * inv_area) * load<V>(a.inv_scmax, k0);
    const auto capped = rc > splat<V>(1.0);
    f_n = capped ? f_n / rc : f_n;
    rc = capped ? splat<V>(1.0) : rc;  // the stress carried: at most the strength (no crushing break)
  }
  // sigma = -F_n/A + |M_t| R_B / I ; tau = |F_t|/A + |M_n| R_B / J  (tension positive)
  const V s_pull = -f_n * inv_area, s_bend = norm(m_t) * load<V>(a.rb_I, k0);
  const V t_shear = norm(f_t) * inv_area, t_twist = vabs(m_n) * load<V>(a.rb_J, k0);
  const V sigma = s_pull + s_bend;
  const V tau = t_shear + t_twist;
  V rs = sigma * load<V>(a.inv_smax, k0);
  V rt = tau * load<V>(a.inv_tmax, k0);
  if (a.tan_friction > 0) {
    // Mohr-Coulomb (docs/physics.md, "Bond friction"): a compressed bond holds more shear,
    // tau_c = tau_max + tan phi_b max(0, F_n / A), so
    // tau / tau_c = rt / (1 + tan phi_b max(0, F_n / A) / tau_max).
    const V push = f_n > splat<V>(0.0) ? f_n * inv_area : splat<V>(0.0);
    rt = rt / (splat<V>(1.0) + (splat<V>(a.tan_friction) * push) * load<V>(a.inv_tmax, k0));
  }
  if (a.load_start) {
    // Rate of loading (docs/physics.md, "Rate of loading"; the duration-of-load effect of wood,
    // USDA Wood Handbook FPL-GTR-190 ch. 5): the strengths x g = 1 + beta log10(t_ref / t_L),
    // within [1, g_max], t_L the time since the ratio r rose past 1/2 (a load that falls below
    // 1/4 is over: the next rise starts a new one). Lane by lane: few bonds are loaded at a time.
    const V r = rs < rt ? rt : rs;
    V g = splat<V>(1.0);
    for (int l = 0; l < W; ++l) {
      if (!((live >> l) & 1u)) continue;
      double& t0 = a.load_start[k0 + l];
      const double rl = lane(r, l);
      if (rl < 0.25) t0 = -1.0;
      else if (rl >= 0.5 && t0 < 0) t0 = a.time;
      if (t0 < 0) continue;
      const double tl = a.time - t0;
      double gl = tl > 0 ? 1.0 + a.rate_beta * __builtin_log10(a.rate_tref / tl) : a.rate_gmax;
      gl = gl < 1.0 ? 1.0 : gl > a.rate_gmax ? a.rate_gmax : gl;
      set_lane(g, l, gl);
    }
    rs = rs / g;
    rt = rt / g;
  }
  // Brittle: broken once sigma > sigma_max or tau > tau_max. Softening (docs/physics.md, "Bond
  // softening"): with r = max(sigma / sigma_max, tau / tau_max) on the elastic (undamaged)
  // stresses, the carried stress follows the strength down a line to zero at r = lambda:
  // (1 - D) r = (lambda - r) / (lambda - 1), so D = 1 - (lambda - r) / ((lambda - 1) r); D only
  // grows (unloading and reloading go along the secant), the bond breaks at r >= lambda.
  const V one = splat<V>(1.0);
  auto breaks = m_or(rs > one, rt > one);
  V keep = one, damage = {}, damage_old = {};
  if (a.lambda) {
    const V lam = load<V>(a.lambda, k0), old = load<V>(a.damage, k0);
    damage_old = old;
    const auto soft = lam > one;
    const V r = rs < rt ? rt : rs;
    const auto soft_breaks = r >= lam;
    const V d_new = one - (lam - r) / ((lam - one) * r);
    const auto grows = m_and(m_and(soft, m_not(soft_breaks)), m_and(r > one, old < d_new));
    damage = grows ? d_new : old;
    keep = soft ? one - damage : one;
    breaks = soft ? soft_breaks : breaks;
  }
  // Crushing (docs/physics.md, "Bond crushing"): the compressive extreme-fibre stress
  // F_n / A + |M_t| R_B / I over the compressive strength; brittle, softening or not.
  if (a.inv_scmax && !a.crush_plateau) {
    rc = (f_n * inv_area + s_bend) * load<V>(a.inv_scmax, k0);
    breaks = m_or(breaks, rc > one);
  }
  V3<V> F = f_n * n + f_t;  // on j; -F on i
  V3<V> M = m_n * n + m_t;  // on j; -M on i
  if (a.c_n) {  // viscous parts: in the force, not in the stored (elastic) state
    F = F - ((load<V>(a.c_n, k0) * vn) * nm + load<V>(a.c_t, k0) * vt);
    M = M - ((load<V>(a.c_tw, k0) * wn) * nm + load<V>(a.c_b, k0) * wt);
  }
  if (a.lambda) {
    // A damaged bond carries (1 - D) of its springs and dashpots, except an elastic normal
    // compression: a crack closes and passes compression on (unilateral damage).
    const auto damaged = keep != one;
    const V closed = f_n > splat<V>(0.0) ? f_n : splat<V>(0.0);
    F = select(damaged, keep * (F - closed * n) + closed * n, F);
    M = select(damaged, keep * M, M);
  }
  const V3<V> arm = half * cross(n, F);
  const V3<V> torque_j = M - arm;   // (-half n) x F
  const V3<V> torque_i = -M - arm;  // (half n) x (-F)
  // The vectors, whole: a lane that is not live (broken, or held by a clamp) keeps its state,
  // and carries no force, nor does one that breaks now (the gather adds every bond's outputs).
  const auto live_m = lane_mask<V>(live);
  const auto carries = m_and(live_m, m_not(breaks));
  const V3<V> zero = {};
  store3b(a.nv, k0, select(live_m, n, n_old));
  store3b(a.ft, k0, select(live_m, f_t, ft_old));
  store3b(a.mt, k0, select(live_m, m_t, mt_old));
  store3b_float(a.force_j, k0, select(carries, F, zero), a.stream_outputs);
  store3b_float(a.torque_j, k0, select(carries, torque_j, zero), a.stream_outputs);
  store3b_float(a.torque_i, k0, select(carries, torque_i, zero), a.stream_outputs);
  store<V>(a.fn + k0, live_m ? f_n : fn_old);
  store<V>(a.mn + k0, live_m ? m_n : mn_old);
  if (a.lambda) store<V>(a.damage + k0, live_m ? damage : damage_old);
  unsigned breaking = 0;  // the live lanes that break now: their events
  for (int l = 0; l < W; ++l) breaking |= static_cast<unsigned>(m_lane(breaks, l)) << l;
  breaking &= live;
  for (int l = 0; breaking && l < W; ++l) {
    if (!((breaking >> l) & 1u)) continue;
    const long k = k0 + l;
    a.intact[k] = 0;
    const BondBreak b{k, lane(s_pull, l), lane(s_bend, l), lane(t_shear, l), lane(t_twist, l),
                      lane(sigma, l), lane(tau, l), lane(rs, l), lane(rt, l), lane(rc, l)};
    sink.report(sink.context, b);
  }
}

template <class V> inline void bond_range(const BondKernelArgs& a, long begin, long end, const BondBreakSink& sink) {
  constexpr int W = kLanes<V>;
  long k = begin;
  for (; k + W <= end; k += W) bond_block<V>(a, k, sink);
  for (; k < end; ++k) bond_block<double>(a, k, sink);
#if defined(__AVX2__) || defined(__AVX512F__)
  if (a.stream_outputs) _mm_sfence();  // the streamed outputs visible before the gather reads them
#endif
}

}  // namespace
}  // namespace sim
