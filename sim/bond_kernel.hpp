#pragma once
// The bond update of one step over a range of bonds, in three builds of one kernel: scalar, AVX2
// (4 bonds at a time) and AVX-512 (8 at a time), chosen at run time by what the CPU has. Every
// build does the same IEEE operations in the same order (no fused multiply-add: the kernel files
// are compiled with -ffp-contract=off), so the three give the same results bit for bit, and the
// results never depend on the CPU, the lane width or the thread count (tests/test_bond_kernel.cpp).
//
// The kernel files see only plain arrays, not Eigen or the standard library, so that no inline
// function compiled for AVX in one of them can be picked by the linker for the scalar build.
#include <cstdint>
#include <string>

namespace sim {

// The per-bond vectors' block: item k's component c of a bond vector array is at
// (k / kBondVectorBlock) * 3 kBondVectorBlock + c kBondVectorBlock + k % kBondVectorBlock
// (sim/blocked_vec3.hpp). A multiple of every lane width.
constexpr int kBondVectorBlock = 8;

// Raw views of the BondModel (constant) and BondState (changing) arrays and the particles'.
// The particles' vectors are 3 doubles per item (Vec3 is 3 contiguous doubles); the bonds'
// (ft, mt, nv and the three outputs, those in float) are blocked, as above.
struct BondKernelArgs {
  const int* bi;
  const int* bj;
  const float *knA, *ksA, *knI, *ksJ;    // single precision (BondModel)
  const double *inv_area, *rb_I, *rb_J, *inv_smax, *inv_tmax;
  const float *c_n, *c_t, *c_tw, *c_b;   // single precision; null when the bonds are undamped
  const double* inv_scmax;               // 1 / compressive strength; null when no bond crushes
  const double* lambda;                  // null when no bond softens
  double* damage;                        // null when no bond softens
  const double *x, *v, *w;
  double *fn, *mn, *ft, *mt, *nv;
  float *force_j, *torque_i, *torque_j;  // single precision (BondState)
  std::uint8_t* intact;
  const std::uint8_t* held;  // null, or 1 per bond that is passed by (held rigidly: update_bonds)
  double dt;
  double tan_friction;       // BondModel::tan_friction (0: the shear strength ignores compression)
  bool crush_plateau;        // BondModel::crush_plateau (with inv_scmax: cap, do not break)
  // The rate law (BondModel::rate_*): null when off; else the time at the step's end, s.
  double* load_start;
  double time, rate_beta, rate_tref, rate_gmax;
  long prefetch;  // bonds ahead to prefetch (a multiple of kBondVectorBlock), 0 = none
  long count;     // the model's bonds (no prefetch past them)
  bool stream_outputs;  // the outputs written past the caches (non-temporal stores; 32-byte aligned)
};

// Software prefetch of the bond arrays (off unless set). The kernel streams some 25 arrays a
// step (the model's products, the state read and written back, the outputs), more streams at
// once than a hardware prefetcher may follow; with a distance set, each block of 8 bonds asks for
// the lines of the block that many bonds ahead in every array. Prefetches change no result. Off
// by default: on this project's shared machine it shortened the large stems' step by 16-31 % in
// one spell and by about nothing (-13 to +12 %) in another, the same day
// (benchmarks/2026-12-24-bond-prefetch.md); `stemcut bench --bond-prefetch 0 128` measures it.
// The distance in bonds: 0 (none) or a multiple of kBondVectorBlock up to 4096 (else UserError;
// check_bond_prefetch throws the same error without setting anything).
long bond_prefetch_distance();
void check_bond_prefetch(long distance);
void set_bond_prefetch(long distance);

// How the kernel writes its per-step outputs (force on j, torques on i and j, 36 B a bond): into
// the caches (`cached`), or past them with non-temporal stores (`streamed`), which spare the read
// of each output line that an ordinary store makes first. Streamed outputs reach the gather from
// memory, so they pay only where the bond arrays do not fit the caches anyway: `automatic` (the
// default) streams from kStreamedOutputsFromBonds bonds on (some 48 MB of bond arrays, above
// this project's 32 MiB L3). Measured (benchmarks/2026-12-25-bond-output-stores.md, two runs): -4 to
// -15 % on the 1e6-sphere stem, -1.8 to -12.3 % on the 1e5 one in 6 of 8 comparisons, +2.5 to
// +5.8 % on the cached 1,666-sphere one (which automatic does not stream). The scalar build always
// writes cached. No result changes: the same values are stored either way.
enum class BondOutputStores { automatic, cached, streamed };
constexpr long kStreamedOutputsFromBonds = 131072;
BondOutputStores bond_output_stores();
void set_bond_output_stores(BondOutputStores mode);
// Whether a model of this many bonds gets streamed outputs under the current mode.
bool streams_bond_outputs(long bonds);
// "automatic", "cached", "streamed"; and back (UserError naming the allowed values).
const char* bond_output_stores_name(BondOutputStores mode);
BondOutputStores parse_bond_output_stores(const std::string& name);

// What a bond that broke this step reports (stresses at break, Pa; the kernel has set it
// broken and zeroed its forces). The caller turns it into a BondBreakEvent.
struct BondBreak {
  long bond;
  double s_pull, s_bend, t_shear, t_twist;  // the four terms of sigma and tau
  double sigma, tau, rs, rt;                // sigma, tau and their ratios to the strengths
  double rc;                                // the compressive stress over its strength (0: none)
};

struct BondBreakSink {
  void (*report)(void* context, const BondBreak& b);  // called under no lock: it must lock
  void* context;
};

// The bonds [begin, end) for one step. Lanes = 1 (scalar), 4 (AVX2) or 8 (AVX-512).
void bond_range_scalar(const BondKernelArgs& a, long begin, long end, const BondBreakSink& sink);
void bond_range_avx2(const BondKernelArgs& a, long begin, long end, const BondBreakSink& sink);
void bond_range_avx512(const BondKernelArgs& a, long begin, long end, const BondBreakSink& sink);

// The widest build this CPU runs (8, 4 or 1), and the one update_bonds uses: the widest unless
// set_bond_kernel_lanes chose another (benchmarks and the kernel test compare them).
int widest_bond_kernel_lanes();
int bond_kernel_lanes();
void set_bond_kernel_lanes(int lanes);  // 0 = the widest; 1, 4 or 8 (throws if not runnable here)

}  // namespace sim
