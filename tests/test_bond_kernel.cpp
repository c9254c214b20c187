// The bond kernel's builds (sim/bond_kernel.hpp): scalar, AVX2 and AVX-512, each on 1 and 2
// threads and with its software prefetch, step the same bonded block through the same motion and
// must agree bit for bit: every force, moment, stress, damage and break event. The motion is
// strong enough that bonds soften and break, so every branch of the kernel is in the comparison.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <tuple>
#include <utility>
#include <vector>

#include "sim/bond_kernel.hpp"
#include "sim/bonds.hpp"

namespace {
using sim::Vec3;

struct Block {
  sim::ParticleModel pm;
  sim::ParticleState ps;
  sim::BondModel bm;
  sim::BondState bs;
  std::vector<sim::BondBreakEvent> events;
};

// 9 x 9 x 7 spheres of 0.5 mm on a 1 mm grid, bonded to their face and edge neighbours; a third
// of the bonds soften (lambda 2), the rest are brittle; a fifth have a compressive strength;
// bond damping on; tan_phi the bonds' friction (BondModel::tan_friction); plateau: those that
// crush do so at a plateau (BondModel::crush_plateau) instead of breaking; rate: the strengths
// rise with the loading rate (BondModel::rate_*, a reference time of the test's own 0.1 ms).
Block make_block(double tan_phi, bool plateau = false, bool rate = false) {
  Block b;
  const double r = 0.5e-3;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 7; ++k) {
        b.pm.add(b.pm.size(), r, 1000, 0, 0);
        b.ps.x.push_back(Vec3(i, j, k) * 2 * r);
      }
  const int n = b.pm.size();
  b.ps.v.assign(n, Vec3::Zero());
  b.ps.w.assign(n, Vec3::Zero());
  b.ps.f.assign(n, Vec3::Zero());
  b.ps.t.assign(n, Vec3::Zero());
  int count = 0;
  sim::create_bonds(b.bm, b.pm, b.ps, 1.5, [&](int, int) {
    sim::BondParams p{1e13, 4e12, 5e7, 3.5e7, 0.4e-3};
    p.softening = (count % 3 == 0) ? 2.0 : 1.0;
    if (count++ % 5 == 1) p.sigma_c_max = 0.5 * p.sigma_max;  // some bonds crush
    return p;
  });
  b.bm.set_damping(0.1, b.pm);
  b.bm.tan_friction = tan_phi;
  b.bm.crush_plateau = plateau;
  if (rate) {
    b.bm.rate_sensitivity = 0.1;
    b.bm.rate_reference_time = 1e-4;
    b.bm.rate_max_factor = 1.5;
  }
  b.bs.init(b.bm, b.ps);
  return b;
}

// A smooth, deterministic velocity and spin field: a stretch along x growing in time, plus a
// shear wave and a spin wave, so bonds stretch, bend, twist and shear. Played at a pace of
// kPace (v(x, t) -> kPace v(x, kPace t)): the same path, so that the 1,000 steps of the test take
// the block as far as 150 steps at full pace, where a fair share of the bonds has broken.
constexpr double kPace = 0.15;
void impose_motion(Block& b, long step) {
  const double t = kPace * step * 1e-7, s = kPace;
  for (int p = 0; p < b.pm.size(); ++p) {
    const Vec3& x = b.ps.x[p];
    b.ps.v[p] = s * Vec3(8 * x.x() * (1 + 2e4 * t), 0.1 * std::sin(2000 * x.z() + 7e4 * t), 0.2 * std::cos(3000 * x.x()));
    b.ps.w[p] = s * Vec3(300 * std::sin(1500 * x.y()), 200 * std::cos(2500 * x.z() + 5e4 * t), 100);
  }
}

void run(Block& b, int lanes, int threads, long steps, long prefetch = 0,
         sim::BondOutputStores stores = sim::BondOutputStores::automatic) {
  sim::set_bond_kernel_lanes(lanes);
  sim::set_bond_prefetch(prefetch);
  sim::set_bond_output_stores(stores);
  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(threads);
  const double dt = 1e-7;
  for (long k = 1; k <= steps; ++k) {
    impose_motion(b, k);
    for (int p = 0; p < b.pm.size(); ++p) b.ps.x[p] += b.ps.v[p] * dt;
    std::vector<sim::BondBreakEvent> ev;
    sim::update_bonds(b.bm, b.bs, b.ps, dt, k, k * dt, b.pm, ev);
    b.events.insert(b.events.end(), ev.begin(), ev.end());
  }
  sim::set_bond_kernel_lanes(0);
  sim::set_bond_prefetch(0);
  sim::set_bond_output_stores(sim::BondOutputStores::automatic);
  omp_set_num_threads(threads_before);
}

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

template <class T> bool same_bits(const sim::BlockedVec3Of<T>& a, const sim::BlockedVec3Of<T>& b) {
  if (a.size() != b.size()) return false;
  for (long k = 0; k < a.size(); ++k) {
    const sim::Vec3 x = a[k], y = b[k];
    if (std::memcmp(x.data(), y.data(), sizeof(double) * 3) != 0) return false;
  }
  return true;
}

bool same_events(const std::vector<sim::BondBreakEvent>& a, const std::vector<sim::BondBreakEvent>& b) {
  if (a.size() != b.size()) return false;
  for (size_t e = 0; e < a.size(); ++e) {
    const auto &x = a[e], &y = b[e];
    if (x.step != y.step || x.bond != y.bond || x.mode != y.mode || x.dominant != y.dominant ||
        std::memcmp(&x.sigma, &y.sigma, sizeof(double)) || std::memcmp(&x.tau, &y.tau, sizeof(double)) ||
        std::memcmp(&x.tension_term, &y.tension_term, sizeof(double)) ||
        std::memcmp(&x.twist_term, &y.twist_term, sizeof(double)) || x.midpoint != y.midpoint)
      return false;
  }
  return true;
}
}  // namespace

TEST_CASE("Bond kernel: scalar, AVX2 and AVX-512 builds, with and without prefetch and streamed outputs, agree bit for bit on 1 and 2 threads over 1,000 steps", "[bond][kernel]") {
  const long steps = 1000;
  // the plain kernel, with the friction term of the shear strength, and with crushing at a plateau
  // and with strengths that rise with the loading rate
  const auto [tan_phi, plateau, rate] = GENERATE(std::make_tuple(0.0, false, false), std::make_tuple(0.4, false, false),
                                                 std::make_tuple(0.0, true, false), std::make_tuple(0.0, false, true));
  Block ref = make_block(tan_phi, plateau, rate);
  REQUIRE(ref.bm.size() % 8 != 0);  // the ranges end in a scalar tail too
  run(ref, 1, 1, steps);
  // the comparison covers breaks, damage and intact bonds alike
  int damaged = 0, broken = 0;
  for (int k = 0; k < ref.bm.size(); ++k) {
    broken += !ref.bs.intact[k];
    damaged += ref.bs.intact[k] && ref.bs.damage[k] > 0;
  }
  INFO("bonds " << ref.bm.size() << ", broken " << broken << ", damaged " << damaged);
  REQUIRE(broken > 20);
  REQUIRE(broken < ref.bm.size() / 2);
  REQUIRE(damaged > 20);
  REQUIRE(static_cast<int>(ref.events.size()) == broken);
  int crushed = 0;
  for (const auto& e : ref.events) crushed += e.mode == sim::BreakMode::compression;
  INFO("crushed " << crushed);
  if (plateau) {
    REQUIRE(crushed == 0);  // a bond at the plateau is capped, never broken by crushing
  } else {
    REQUIRE(crushed > 5);
  }
  if (tan_phi > 0 || plateau || rate) {  // the term changes which bonds break or soften: the path is exercised
    Block plain = make_block(0.0);
    run(plain, 1, 1, steps);
    REQUIRE_FALSE((same_bits(plain.bs.intact, ref.bs.intact) && same_bits(plain.bs.damage, ref.bs.damage)));
  }
  std::vector<int> lanes = {1, 4, 8};
  for (int l : lanes) {
    if (l > sim::widest_bond_kernel_lanes()) {
      WARN("this CPU has no " << (l == 8 ? "AVX-512" : "AVX2") << ": the " << l << "-lane build is not compared");
      continue;
    }
    for (int t : {1, 2}) {
      for (bool streamed : {false, true}) {
        if (l == 1 && t == 1 && !streamed) continue;
        // with the kernel's software prefetch (sim/bond_kernel.hpp) at two distances, or with its
        // outputs written by non-temporal stores (the scalar build writes them cached whatever
        // the setting); the reference runs with neither (this block is below the automatic
        // setting's threshold)
        REQUIRE_FALSE(sim::streams_bond_outputs(ref.bm.size()));
        const long prefetch = streamed ? 0 : t == 1 ? sim::kBondVectorBlock : 128;
        Block b = make_block(tan_phi, plateau, rate);
        run(b, l, t, steps, prefetch, streamed ? sim::BondOutputStores::streamed : sim::BondOutputStores::cached);
        CHECK(same_bits(b.bs.load_start, ref.bs.load_start));
        INFO("lanes " << l << ", threads " << t << (streamed ? ", streamed outputs" : ", prefetch"));
        CHECK(same_bits(b.bs.fn, ref.bs.fn));
        CHECK(same_bits(b.bs.ft, ref.bs.ft));
        CHECK(same_bits(b.bs.mn, ref.bs.mn));
        CHECK(same_bits(b.bs.mt, ref.bs.mt));
        CHECK(same_bits(b.bs.n, ref.bs.n));
        CHECK(same_bits(b.bs.force_j, ref.bs.force_j));
        CHECK(same_bits(b.bs.torque_i, ref.bs.torque_i));
        CHECK(same_bits(b.bs.torque_j, ref.bs.torque_j));
        CHECK(same_bits(b.bs.damage, ref.bs.damage));
        CHECK(same_bits(b.bs.intact, ref.bs.intact));
        CHECK(same_events(b.events, ref.events));
      }
    }
  }
}

TEST_CASE("Bond kernel: the outputs are streamed from the automatic threshold on or as set, and an unknown setting is one clear error", "[bond][kernel]") {
  CHECK(sim::bond_output_stores() == sim::BondOutputStores::automatic);
  CHECK_FALSE(sim::streams_bond_outputs(sim::kStreamedOutputsFromBonds - 1));
  CHECK(sim::streams_bond_outputs(sim::kStreamedOutputsFromBonds));
  sim::set_bond_output_stores(sim::BondOutputStores::cached);
  CHECK_FALSE(sim::streams_bond_outputs(10 * sim::kStreamedOutputsFromBonds));
  sim::set_bond_output_stores(sim::BondOutputStores::streamed);
  CHECK(sim::streams_bond_outputs(8));
  sim::set_bond_output_stores(sim::BondOutputStores::automatic);
  for (auto m : {sim::BondOutputStores::automatic, sim::BondOutputStores::cached, sim::BondOutputStores::streamed})
    CHECK(sim::parse_bond_output_stores(sim::bond_output_stores_name(m)) == m);
  CHECK_THROWS_WITH(sim::parse_bond_output_stores("nontemporal"), Catch::Contains("allowed: automatic, cached, streamed"));
  // the outputs' storage starts on a line, as the streamed stores need
  sim::BlockedVec3f out;
  out.assign(1000, sim::Vec3::Zero());
  CHECK(reinterpret_cast<std::uintptr_t>(out.data()) % 64 == 0);
}

TEST_CASE("Bond kernel: the prefetch is off unless set, and a bad distance is one clear error", "[bond][kernel]") {
  CHECK(sim::bond_prefetch_distance() == 0);
  CHECK_THROWS_WITH(sim::set_bond_prefetch(12), Catch::Contains("a multiple of 8"));
  CHECK_THROWS_WITH(sim::set_bond_prefetch(8192), Catch::Contains("up to 4096"));
  CHECK_THROWS_WITH(sim::set_bond_prefetch(-8), Catch::Contains("0 = none"));
  sim::set_bond_prefetch(128);
  CHECK(sim::bond_prefetch_distance() == 128);
  sim::set_bond_prefetch(0);
  CHECK(sim::bond_prefetch_distance() == 0);
  // the check alone sets nothing
  CHECK_THROWS_WITH(sim::check_bond_prefetch(12), Catch::Contains("a multiple of 8"));
  CHECK_NOTHROW(sim::check_bond_prefetch(64));
  CHECK(sim::bond_prefetch_distance() == 0);
}

TEST_CASE("Bond kernel: a build the CPU lacks or an unknown width is one clear error", "[bond][kernel]") {
  CHECK_THROWS_WITH(sim::set_bond_kernel_lanes(3), Catch::Contains("allowed: 1, 4, 8"));
  if (sim::widest_bond_kernel_lanes() < 8) CHECK_THROWS_WITH(sim::set_bond_kernel_lanes(8), Catch::Contains("AVX-512"));
  CHECK(sim::bond_kernel_lanes() == sim::widest_bond_kernel_lanes());
}
