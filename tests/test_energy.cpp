// Energy and determinism: a bonded cluster vibrating freely without damping keeps its energy;
// a repeated run, and a run on another number of threads, is bit-identical.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "scenario/lab_scenario.hpp"
#include "sim/bond_kernel.hpp"
#include "helpers.hpp"

namespace {
void cluster(sim::Simulation& s, unsigned seed) {
  testing::two_materials(s, 0.5, 0.3, 0.1);
  const double r = 0.5e-3, a = 1.02e-3;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) testing::add_sphere(s, r, {i * a, j * a, k * a});
  sim::create_bonds(s.bond_model, s.model, s.state, 1.6, [](int, int) {
    return sim::BondParams{1e13, 4e12, 1e12, 1e12, 0.5e-3};
  });
  s.bonds.init(s.bond_model, s.state);
  s.settings.gravity.setZero();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int p = 0; p < s.model.size(); ++p) {
    s.state.v[p] = 1e-3 * sim::Vec3(u(rng), u(rng), u(rng));
    s.state.w[p] = 2.0 * sim::Vec3(u(rng), u(rng), u(rng));
  }
}
}  // namespace

// The energy the cluster holds now: kinetic (translation and spin) plus bond strain energy.
static double total_energy(const sim::Simulation& s) {
  return s.kinetic_energy() + sim::bond_energy(s.bond_model, s.bonds);
}

TEST_CASE("Energy: an undamped bonded cluster keeps its energy within 0.5 % over 1e5 steps", "[energy]") {
  // At half the default step (bond_fraction 0.25): Verlet's bounded energy fluctuation scales
  // as dt^2 and is 0.8 % at the default step on this stiff cluster, 0.2 % here.
  sim::Simulation s;
  cluster(s, 7);
  s.settings.bond_fraction = 0.25;
  s.prepare();
  const double e0 = total_energy(s);
  double worst = 0;
  for (int k = 0; k < 100000; ++k) {
    s.step();
    if (k % 100 == 0) worst = std::max(worst, std::abs(total_energy(s) - e0) / e0);
  }
  INFO("bonds " << s.bond_model.size() << ", worst relative energy error " << worst);
  CHECK(s.bonds.count_intact() == s.bond_model.size());
  CHECK(worst < 0.005);
  CHECK(sim::bond_energy(s.bond_model, s.bonds) > 0.05 * e0);  // energy really moves into the bonds
}

TEST_CASE("Energy: at the default step the energy fluctuates but does not drift", "[energy]") {
  sim::Simulation s;
  cluster(s, 7);
  s.prepare();
  auto mean_over = [&](int steps) {
    double sum = 0;
    for (int k = 0; k < steps; ++k) { s.step(); sum += total_energy(s); }
    return sum / steps;
  };
  const double first = mean_over(5000);
  for (int k = 0; k < 90000; ++k) s.step();
  const double last = mean_over(5000);
  INFO("mean energy, first 5,000 steps " << first << " J, last 5,000 of 1e5 " << last << " J");
  CHECK(std::abs(last - first) / first < 0.001);
}

TEST_CASE("Determinism: repeated runs, 1 vs 2 threads and cached vs streamed bond outputs are bit-identical", "[energy][determinism]") {
  // the full bending rig (1,666 spheres, 6,341 bonds): big enough that every stage runs on
  // both threads
  auto run = [](int threads, sim::BondOutputStores stores = sim::BondOutputStores::automatic) {
    sim::set_bond_output_stores(stores);
    scenario::ScenarioReader r("scenarios/bending.toml");
    auto setup = scenario::read_lab_setup(r);
    setup.solver.threads = threads;
    setup.test.speed = 2.0;  // reach the stem within the run
    setup.test.ramp_time = 0;
    auto rig = stem::build_rig(setup);
    for (int k = 0; k < 1500; ++k) rig.sim->step();
    sim::set_bond_output_stores(sim::BondOutputStores::automatic);
    return std::make_pair(rig.sim->state.x, rig.sim->walls[rig.load_wall].state.force);
  };
  const auto a = run(1), b = run(1), c = run(2);
  // the outputs by non-temporal stores, which the gather then reads (the rig is below the
  // automatic setting's threshold, so a and c wrote them cached)
  const auto d = run(1, sim::BondOutputStores::streamed), e = run(2, sim::BondOutputStores::streamed);
  REQUIRE(a.second.z() > 0);  // the indenter is pressing on the stem
  CHECK(a.first == b.first);
  CHECK(a.first == c.first);
  CHECK(a.second == c.second);
  CHECK(a.first == d.first);
  CHECK(a.second == d.second);
  CHECK(a.first == e.first);
  CHECK(a.second == e.second);
}

TEST_CASE("Blow-up: a time step far above the stable one stops the run with a clear message", "[energy][stability]") {
  sim::Simulation s;
  cluster(s, 5);
  s.prepare();
  const double stable = s.dt;
  sim::Simulation t;
  cluster(t, 5);
  t.settings.dt = 20 * stable;
  t.prepare();
  std::string message;
  try {
    for (int k = 0; k < 20000; ++k) t.step();
  } catch (const sim::UserError& e) {
    message = e.what();
  }
  CHECK_THAT(message, Catch::Contains("blew up at step") && Catch::Contains("time step"));
}
