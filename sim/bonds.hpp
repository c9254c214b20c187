#pragma once
// Parallel bonds (Potyondy & Cundall 2004 style, EDEM "Hertz-Mindlin with bonding"), exactly as
// docs/physics.md states them, with the I/J typo of the source paper corrected:
//   A = pi R_B^2, I = pi R_B^4 / 4, J = pi R_B^4 / 2.
// BondModel is constant per run (per-bond parameters); BondState is what the step changes.
#include <functional>
#include <vector>

#include "sim/blocked_vec3.hpp"
#include "sim/particles.hpp"
#include "sim/types.hpp"

namespace sim {

struct BondParams {
  double kn = 0;         // normal stiffness per unit area, N/m^3
  double ks = 0;         // shear stiffness per unit area, N/m^3
  double sigma_max = 0;  // normal (tensile) strength, Pa
  double tau_max = 0;    // shear strength, Pa
  double radius = 0;     // bond disk radius R_B, m
  // The bond's angle to the specimen's grain axis at creation, rad (0 = along the grain,
  // pi/2 = across it). The engine only carries it to the output and the break events; the
  // caller that knows the grain sets the properties above from it (stem/grain.hpp).
  double grain_angle = 0;
  // Softening (docs/physics.md, "Bond softening"): the ratio lambda = delta_u / delta_0 of the
  // opening at which the bond is fully broken to the opening at which it reaches its strength.
  // 1 = brittle (the bond snaps at its strength, Potyondy & Cundall 2004); lambda > 1 = linear
  // softening from the strength down to zero, the fracture energy x lambda.
  double softening = 1;
  // Compressive strength, Pa (docs/physics.md, "Bond crushing"): the bond breaks once its
  // compressive extreme-fibre stress F_n / A + |M_t| R_B / I exceeds it. 0 = none: the bond
  // never fails in compression (Potyondy & Cundall 2004).
  double sigma_c_max = 0;
};

struct BondModel {
  std::vector<int> i, j;                 // particle indices, i < j
  std::vector<double> kn, ks, sigma_max, tau_max, radius;
  std::vector<double> grain_angle;       // rad, BondParams::grain_angle
  std::vector<double> softening;         // lambda, BondParams::softening (>= 1)
  bool softens = false;                  // any bond with lambda > 1 (else the brittle path)
  std::vector<double> inv_sigma_c_max;   // 1 / BondParams::sigma_c_max (0 = no compressive failure)
  bool crushes = false;                  // any bond with a compressive strength
  // How a bond fails in compression (docs/physics.md, "Bond crushing", "Crushing at a plateau"):
  // false = it breaks once its compressive extreme-fibre stress exceeds sigma_c,max (brittle);
  // true = its axial compression is capped at sigma_c,max A and it stays bonded (a plateau:
  // perfectly plastic in compression, the shortening past the cap kept when it unloads; the
  // spheres' contact stiffens it once they touch).
  bool crush_plateau = false;
  // tan phi_b of the bonds' shear strength under compression (docs/physics.md, "Bond friction"):
  // tau_c = tau_max + tan phi_b max(0, F_n / A), F_n / A the mean normal stress, compression
  // positive (Mohr-Coulomb; Itasca PFC's linear parallel bond, its friction angle). 0 = none:
  // the shear strength does not depend on the normal stress (Potyondy & Cundall 2004).
  double tan_friction = 0;
  // Strengths that rise as a load comes on faster (docs/physics.md, "Rate of loading"): a bond's
  // tensile and shear strengths x g = 1 + beta log10(t_ref / t_L), g within [1, g_max], t_L the
  // time since its stress ratio max(sigma / sigma_max, tau / tau_max) last rose past 1/2 (and had
  // not fallen below 1/4 since). beta = 0: off, the brittle laws as they are.
  double rate_sensitivity = 0;     // beta, per decade of t_L
  double rate_reference_time = 0;  // t_ref, s: the load time at which the strengths are the calibrated ones
  double rate_max_factor = 1;      // g_max
  bool rate_dependent() const { return rate_sensitivity > 0; }
  // A, I, J of bond k, from its disk radius by the expressions add() used for the products below
  // (the same operations in the same order: the same bits), so that they need no arrays of their own.
  double area(int k) const { return kPi * (radius[k] * radius[k]); }  // A = pi R_B^2
  double inertia(int k) const {  // I = pi R_B^4 / 4 (bending)
    const double r2 = radius[k] * radius[k];
    return kPi * r2 * r2 / 4;
  }
  double polar(int k) const {  // J = pi R_B^4 / 2 (twist)
    const double r2 = radius[k] * radius[k];
    return kPi * r2 * r2 / 2;
  }
  // products the step uses (k_n A, k_s A, k_n I, k_s J, 1/A, R_B/I, R_B/J, 1/sigma, 1/tau). The
  // four stiffnesses in single precision: read by every bond every step, they are a stream of
  // the kernel's that a large stem draws from memory, and a stiffness is known to far less than
  // 1e-7 of itself; the stress and strength products, which decide a break, stay double
  // (benchmarks/2026-12-24-bond-outputs-float.md).
  std::vector<float> knA, ksA, knI, ksJ;
  std::vector<double> inv_area, rb_over_I, rb_over_J, inv_sigma_max, inv_tau_max;
  int size() const { return static_cast<int>(i.size()); }
  int add(int a, int b, const BondParams& p);
  // Room for n bonds in all (create_bonds counts them first): the arrays are then allocated once,
  // at their final size, instead of doubling (whose spare capacity, up to half of each array,
  // would stay for the whole run).
  void reserve(int n);
  // Viscous bond damping (0 = none): c = 2 zeta sqrt(k m*) on each of the four springs, with
  // m* and I* the reduced mass and inertia of the pair. Internal forces (action = reaction),
  // so unlike local damping they never act on the specimen as a whole. Single precision, as
  // the stiffnesses.
  std::vector<float> c_n, c_t, c_tw, c_b;
  void set_damping(double zeta, const ParticleModel& pm);
  // Per particle, the bonds it belongs to (CSR), for a race-free, deterministic force gather.
  // csr_bond[q] = b where the particle is the bond's i, ~b (negative) where it is its j.
  std::vector<int> csr_start, csr_bond;
  void build_csr(int n_particles);
};

// Which criterion a bond failed by: the normal stress (sigma > sigma_max) or the shear stress
// (tau > tau_max), whichever is the larger fraction of its strength.
// Or the compressive stress (F_n / A + |M_t| R_B / I > sigma_c_max), when it is the larger.
enum class BreakMode : std::uint8_t { tension = 1, shear = 2, compression = 3 };
// Which of the four terms of sigma and tau was the largest fraction of its strength at break:
// axial pull (-F_n/A), bending (|M_t| R/I), shear force (|F_t|/A) or twist (|M_n| R/J). A bond
// that crushed (BreakMode::compression) reports the larger of the two terms of its compressive
// stress: the axial push (F_n/A) or bending.
enum class BreakTerm : std::uint8_t { tension = 1, shear = 2, bending = 3, twist = 4, push = 5 };

struct BondBreakEvent {
  std::int64_t step;
  double time;          // s
  std::int32_t bond;
  std::int64_t id_i, id_j;
  Vec3 midpoint;        // m
  BreakMode mode;
  double sigma, tau;    // Pa, at break
  BreakTerm dominant;
  double tension_term, bending_term, shear_term, twist_term;  // Pa, the four terms of sigma and tau
  double grain_angle;   // rad, the bond's angle to the grain axis (BondParams::grain_angle)
};

struct BondState {
  std::vector<double> fn;   // normal force on j along n (tension < 0), N
  // The vectors are blocked (sim/blocked_vec3.hpp) for the kernel's whole-vector moves.
  BlockedVec3 ft;           // tangential force on j, N
  std::vector<double> mn;   // twisting moment on j about n, N m
  BlockedVec3 mt;           // bending moment on j, N m
  BlockedVec3 n;            // unit normal i -> j at the last step
  std::vector<std::uint8_t> intact;
  // Damage D in [0, 1) of a softening bond (0 while it has never passed its strength): it
  // carries (1 - D) x its elastic forces and moments (but the whole of a normal compression:
  // the crack closes). Never decreases. Empty when no bond softens.
  std::vector<double> damage;
  // When each bond's stress ratio last rose past 1/2, s (-1: below 1/4 since, or never loaded);
  // empty unless the model's strengths depend on the loading rate.
  std::vector<double> load_start;
  // Per-step outputs of the bond stage, gathered per particle afterwards (into double sums).
  // Single precision: they are written once and read once a step, the largest stream of a
  // stem that does not fit the caches (a 24-byte vector is 12), and a bond's force is known to
  // far better than 1e-7 of itself only in the state above, which stays double
  // (benchmarks/2026-12-24-bond-outputs-float.md). -F_j is exactly the force on i either way.
  BlockedVec3f force_j, torque_i, torque_j;
  void init(const BondModel& m, const ParticleState& s);
  int count_intact() const;
};

// Bonds between every pair whose centre distance is below the sum of their contact radii
// (contact radius = factor x particle radius). Returns the number of bonds created.
// `params_for(a, b)` gives each new bond its own parameters.
int create_bonds(BondModel& bonds, const ParticleModel& pm, const ParticleState& ps,
                 double contact_radius_factor,
                 const std::function<BondParams(int, int)>& params_for);

// Updates every intact bond for one step and records breaks (sim/bond_kernel.cpp). Forces are written to the
// per-bond output arrays (force on j, torques on i and j); the caller gathers them per
// particle (Simulation::gather_and_kick, through csr_start / csr_bond).
// `held` (null = none): per bond, 1 where both spheres are held together by one rigid clamp
// (Simulation::prepare); such a bond's relative motion is exactly zero, so it stays at its
// stress-free start and the kernel passes it by (its force outputs stay zero).
void update_bonds(const BondModel& m, BondState& b, const ParticleState& s, double dt,
                  std::int64_t step, double time, const ParticleModel& pm,
                  std::vector<BondBreakEvent>& events, const std::uint8_t* held = nullptr);
// Bond k's stresses after the last step, Pa (for output; the kernel no longer writes them every
// step): sigma = -F_n/A + |M_t| R_B / I (tension positive) and tau = |F_t|/A + |M_n| R_B / J, as
// the kernel's break test has them, x (1 - D) for a damaged bond; from the stored state, in the
// kernel's order of operations.
struct BondStress {
  double sigma, tau;
};
BondStress bond_stress(const BondModel& m, const BondState& b, int k);

// Elastic energy stored in the intact bonds, J (a damaged bond: (1 - D) x its elastic energy,
// but the whole of an elastic normal compression).
double bond_energy(const BondModel& m, const BondState& b);

}  // namespace sim
