// The bond update of one step (update_bonds): the kernel's scalar build, the choice of build by
// what the CPU has, and the break events.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <string>

#include "sim/bond_kernel_impl.hpp"
#include "sim/bonds.hpp"
#include "sim/parallel.hpp"

namespace sim {

void bond_range_scalar(const BondKernelArgs& a, long begin, long end, const BondBreakSink& sink) {
  bond_range<double>(a, begin, end, sink);
}

int widest_bond_kernel_lanes() {
  static const int lanes = __builtin_cpu_supports("avx512f") ? 8 : __builtin_cpu_supports("avx2") ? 4 : 1;
  return lanes;
}

namespace {
std::atomic<int> g_lanes{0};  // 0 = the widest
}

int bond_kernel_lanes() {
  const int l = g_lanes.load(std::memory_order_relaxed);
  return l ? l : widest_bond_kernel_lanes();
}

void set_bond_kernel_lanes(int lanes) {
  if (lanes != 0 && lanes != 1 && lanes != 4 && lanes != 8)
    throw UserError("bond kernel lanes: " + std::to_string(lanes) + " (allowed: 1, 4, 8, or 0 for the widest)");
  if (lanes > widest_bond_kernel_lanes())
    throw UserError("bond kernel lanes: " + std::to_string(lanes) + " needs " + (lanes == 8 ? "AVX-512" : "AVX2") +
                    ", which this CPU lacks (widest here: " + std::to_string(widest_bond_kernel_lanes()) + ")");
  g_lanes.store(lanes, std::memory_order_relaxed);
}

namespace {
std::atomic<long> g_prefetch{0};
std::atomic<BondOutputStores> g_output_stores{BondOutputStores::automatic};
}

long bond_prefetch_distance() { return g_prefetch.load(std::memory_order_relaxed); }

void check_bond_prefetch(long distance) {
  if (distance < 0 || distance > 4096 || distance % kBondVectorBlock != 0)
    throw UserError("bond prefetch distance: " + std::to_string(distance) + " bonds (allowed: 0 = none, or a multiple of " +
                    std::to_string(kBondVectorBlock) + " up to 4096)");
}

BondOutputStores bond_output_stores() { return g_output_stores.load(std::memory_order_relaxed); }
void set_bond_output_stores(BondOutputStores mode) { g_output_stores.store(mode, std::memory_order_relaxed); }

bool streams_bond_outputs(long bonds) {
  switch (bond_output_stores()) {
    case BondOutputStores::cached: return false;
    case BondOutputStores::streamed: return true;
    case BondOutputStores::automatic: break;
  }
  return bonds >= kStreamedOutputsFromBonds;
}

const char* bond_output_stores_name(BondOutputStores mode) {
  switch (mode) {
    case BondOutputStores::cached: return "cached";
    case BondOutputStores::streamed: return "streamed";
    case BondOutputStores::automatic: break;
  }
  return "automatic";
}

BondOutputStores parse_bond_output_stores(const std::string& name) {
  for (BondOutputStores m : {BondOutputStores::automatic, BondOutputStores::cached, BondOutputStores::streamed})
    if (name == bond_output_stores_name(m)) return m;
  throw UserError("bond output stores: \"" + name + "\" (allowed: automatic, cached, streamed)");
}

void set_bond_prefetch(long distance) {
  check_bond_prefetch(distance);
  g_prefetch.store(distance, std::memory_order_relaxed);
}

namespace {

struct BreakContext {
  const BondModel* m;
  const ParticleState* s;
  const ParticleModel* pm;
  std::int64_t step;
  double time;
  std::vector<BondBreakEvent>* events;
};

void report_break(void* context, const BondBreak& b) {
  const auto& c = *static_cast<const BreakContext*>(context);
  const BondModel& m = *c.m;
  const long k = b.bond;
  const int i = m.i[k], j = m.j[k];
  // the dominant term, each as a fraction of the strength it counts toward
  const double terms[4] = {b.s_pull * m.inv_sigma_max[k], b.t_shear * m.inv_tau_max[k],
                           b.s_bend * m.inv_sigma_max[k], b.t_twist * m.inv_tau_max[k]};
  int dom = 0;
  for (int q = 1; q < 4; ++q)
    if (terms[q] > terms[dom]) dom = q;
  BreakTerm dominant = static_cast<BreakTerm>(dom + 1);
  const bool crushed = b.rc > std::max(b.rs, b.rt);
  if (crushed) dominant = -b.s_pull >= b.s_bend ? BreakTerm::push : BreakTerm::bending;
  const BondBreakEvent e{c.step, c.time, static_cast<std::int32_t>(k), c.pm->id[i], c.pm->id[j],
                         0.5 * (c.s->x[i] + c.s->x[j]),
                         crushed ? BreakMode::compression : b.rs >= b.rt ? BreakMode::tension : BreakMode::shear,
                         b.sigma, b.tau, dominant, b.s_pull, b.s_bend, b.t_shear, b.t_twist, m.grain_angle[k]};
#pragma omp critical(bond_events)
  c.events->push_back(e);
}

}  // namespace

void update_bonds(const BondModel& m, BondState& b, const ParticleState& s, double dt,
                  std::int64_t step, double time, const ParticleModel& pm,
                  std::vector<BondBreakEvent>& events, const std::uint8_t* held) {
  if (m.size() == 0) return;
  const bool damped = !m.c_n.empty();
  BondKernelArgs a{m.i.data(), m.j.data(),
                   m.knA.data(), m.ksA.data(), m.knI.data(), m.ksJ.data(), m.inv_area.data(),
                   m.rb_over_I.data(), m.rb_over_J.data(), m.inv_sigma_max.data(), m.inv_tau_max.data(),
                   damped ? m.c_n.data() : nullptr, damped ? m.c_t.data() : nullptr,
                   damped ? m.c_tw.data() : nullptr, damped ? m.c_b.data() : nullptr,
                   m.crushes ? m.inv_sigma_c_max.data() : nullptr,
                   m.softens ? m.softening.data() : nullptr, m.softens ? b.damage.data() : nullptr,
                   s.x.data()->data(), s.v.data()->data(), s.w.data()->data(),
                   b.fn.data(), b.mn.data(), b.ft.data(), b.mt.data(), b.n.data(),
                   b.force_j.data(), b.torque_i.data(), b.torque_j.data(),
                   b.intact.data(), held, dt, m.tan_friction, m.crush_plateau,
                   nullptr, time, m.rate_sensitivity, m.rate_reference_time, m.rate_max_factor,
                   bond_prefetch_distance(), m.size(), streams_bond_outputs(m.size())};
  if (a.stream_outputs && (reinterpret_cast<std::uintptr_t>(a.force_j) | reinterpret_cast<std::uintptr_t>(a.torque_i) |
                           reinterpret_cast<std::uintptr_t>(a.torque_j)) % 32 != 0)
    throw std::logic_error("update_bonds: the bond outputs are not 32-byte aligned for streamed stores");
  if (m.rate_dependent()) {
    // BondState::init sizes it; a model given the law after init must size it too (no
    // allocation while stepping)
    if (b.load_start.size() != static_cast<size_t>(m.size()))
      throw std::logic_error("update_bonds: the rate law is on but BondState::load_start is not sized (init after setting it)");
    a.load_start = b.load_start.data();
  }
  BreakContext context{&m, &s, &pm, step, time, &events};
  const BondBreakSink sink{report_break, &context};
  const int lanes = bond_kernel_lanes();
  auto* range = lanes == 8 ? bond_range_avx512 : lanes == 4 ? bond_range_avx2 : bond_range_scalar;
  // One range per thread, its ends on the bond vectors' blocks (a multiple of every lane width).
  parallel_for_split(m.size(), kBondVectorBlock, [&](long begin, long end) { range(a, begin, end, sink); });
  // Events from threads arrive in any order: sort so output is identical for any thread count.
  if (!events.empty())
    std::sort(events.begin(), events.end(), [](const BondBreakEvent& x, const BondBreakEvent& y) {
      return x.step != y.step ? x.step < y.step : x.bond < y.bond;
    });
}

}  // namespace sim
