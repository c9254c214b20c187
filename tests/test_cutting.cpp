// (Hidden from the default run, [.]: a coupled run of some 30 s on this machine's 2 cores, too
// long for a unit test; CI covers the cutting bench with the reduced cutting scenario of
// tests/CMakeLists.txt instead. Run it with: stemcut_tests "[cutting]".)
// A short coupled cutting run on a thin stem: the cutter, driven through the belt and spinning
// at 600 rpm, meets the stem as the carriage feeds it: bonds break, the sensor records a
// resistance, and the cutter slows under load. (Where the bonds break is not checked yet.)
#include <catch2/catch.hpp>
#include <cmath>

#include "machine/cutter_mesh.hpp"
#include "machine/cutting_run.hpp"

TEST_CASE("A coupled cutting run cuts the stem at the cut plane and the sensor reads the resistance", "[.][machine][cutting]") {
  machine::CuttingSetup c;
  c.geometry.diameter = 3e-3;  // one ring of 6 round a centre
  c.geometry.rings = {6};
  c.geometry.length = 30e-3;
  c.cut_position = 0;
  c.clamp_length = 8e-3;
  c.bench.feed_speed = 3.0;  // m/s: faster than the rig, for a test in seconds
  c.bond.kn = 9.233e12;  // the derived set (scenarios/parameters/derived.toml)
  c.bond.ks = 3.298e12;
  c.bond.sigma_max = 1.506e8;
  c.bond.tau_max = 1.145e8;
  c.bond.disk = 0.5e-3;
  c.approach_gap = 0.3e-3;
  machine::CutterSpec small;  // a 100 mm cutter, coarser: the test's cost is the mesh queries
  small.diameter = 0.1;
  small.bore_diameter = 20e-3;
  small.max_edge_length = 1e-3;
  c.cutter_mesh = machine::make_cutter_mesh(small);
  c.bench.cutter_inertia = 0.003;  // kg m^2, a 100 mm disk with its shaft
  const machine::CuttingResult r = machine::run_cutting(c);
  INFO("peak " << r.peak_force << " N, broken " << r.broken_bonds << " of " << r.initial_bonds << ", substeps "
               << r.substeps << ", min rpm " << r.min_cutter_rpm);
  CHECK(r.substeps > 1);
  CHECK(r.broken_bonds > 0);
  CHECK(r.peak_force > 1.0);
  CHECK(r.min_cutter_rpm < 600);
  CHECK(r.samples.back().travel >= c.geometry.diameter + c.approach_gap);
  // before the stem reaches the cutter, the sensor reads nothing (the carriage is at speed)
  CHECK(std::abs(r.samples.front().sensor_force) < 1.0);
}
