// (Hidden from the unit tests' default run, [.]: coupled runs of 10 s to 2 min each; ctest runs them
// as slow.cutting_thin_wood_stem, label `slow`: `ctest -L slow`, or `-LE slow` to leave them out.)
// A short coupled cutting run on a thin stem of the wood set: the cutter, driven through the
// belt and spinning at 600 rpm, meets the stem as the carriage feeds it: bonds break, the
// sensor records a resistance, the cutter slows under load, and the free end comes off.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "machine/cutter_mesh.hpp"
#include "machine/cutting_run.hpp"
#include "machine/fixture_clamp.hpp"
#include "stem/packing.hpp"

namespace {
machine::CuttingSetup thin_wood_stem() {
  machine::CuttingSetup c;
  c.geometry.diameter = 3e-3;  // one ring of 6 round a centre
  c.geometry.rings = {6};
  c.geometry.length = 30e-3;
  c.cut_position = 0;
  c.clamp_length = 8e-3;
  c.bench.feed_speed = 3.0;  // m/s: faster than the rig, for a test in seconds
  // the wood set (scenarios/parameters/wood.toml): along the grain, and the across-grain ratios
  c.bond.kn = 1.3718e13;
  c.bond.ks = 4.8994e12;
  c.bond.sigma_max = 2.1173e8;
  c.bond.tau_max = 1.0941e7;
  c.bond.disk = 0.5e-3;
  c.bond.damping_ratio = 0.01;
  c.bond.grain.kn.ratio = c.bond.grain.ks.ratio = 0.04618;
  c.bond.grain.sigma.ratio = 0.05898;
  c.approach_gap = 0.3e-3;
  machine::CutterSpec small;  // a 100 mm cutter, coarser: the test's cost is the mesh queries
  small.diameter = 0.1;
  small.bore_diameter = 20e-3;
  small.max_edge_length = 1e-3;
  c.cutter_mesh = machine::make_cutter_mesh(small);
  c.bench.cutter_inertia = 0.003;  // kg m^2, a 100 mm disk with its shaft
  return c;
}
}  // namespace

TEST_CASE("A coupled cutting run cuts the stem and the sensor reads the resistance", "[.][machine][cutting]") {
  const machine::CuttingSetup c = thin_wood_stem();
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
  CHECK(r.separation_time > 0);  // the free end is off
}

// Where it breaks, which issue 14 ("the cut at the blade") is to fix: at the blade, not at the
// clamp's edge 8 mm away. Measured 2026-12-16: both faces 6.7 mm below the cut plane (the
// stem snaps by the clamp). [!mayfail]: it runs with the slow tests and reports its numbers
// without failing the suite until the cut is at the blade; then drop the tag.
TEST_CASE("The thin wood stem parts at the blade, not at the clamp", "[.][machine][cutting][!mayfail]") {
  const machine::CuttingResult r = machine::run_cutting(thin_wood_stem());
  INFO("stubble face: height " << r.stubble_face.mean_height * 1e3 << " mm, damage max " << r.stubble_face.damage_max * 1e3
       << " mm; free face: height " << r.free_face.mean_height * 1e3 << " mm");
  CHECK(std::abs(r.stubble_face.mean_height) < 2e-3);
  CHECK(std::abs(r.free_face.mean_height) < 2e-3);
  CHECK(r.stubble_face.damage_max < 3e-3);
}

// The same stem with a refined band at the blade (docs/stem.md, "The refined band"), wide enough
// (x -5 to +5 mm, the jaws at -7 mm) that its unbreakable join zone does not bound the breaks: the
// faces should lie within 2 mm of the cut plane, no damage deeper than 3 mm. Measured 2026-12-17
// (night, the crack band rule): the stubble face at -5.0 mm, damage to 5.0 mm, the free face at
// -1.86 mm: this short, thin cantilever (lever 5.5 mm, fed at 3 m/s) snaps in bending where the
// band's breakable part comes nearest the clamp, as the coarse stem snaps at the clamp. A 6 mm band
// passed (-1.93 mm, brittle band bonds) only because its join zone stopped the breaks at -2.4 mm.
// [!mayfail] as the case above, until the cut is at the blade.
TEST_CASE("The thin wood stem with a refined band parts at the blade", "[.][machine][cutting][!mayfail]") {
  machine::CuttingSetup c = thin_wood_stem();
  c.geometry.band.width = 10e-3;
  c.geometry.band.centre = 0;
  c.geometry.band.rings = 4;
  const machine::CuttingResult r = machine::run_cutting(c);
  INFO("stubble face: height " << r.stubble_face.mean_height * 1e3 << " mm, damage max " << r.stubble_face.damage_max * 1e3
       << " mm; free face: height " << r.free_face.mean_height * 1e3 << " mm; broken " << r.broken_bonds);
  CHECK(r.separation_time > 0);
  CHECK(std::abs(r.stubble_face.mean_height) < 2e-3);
  CHECK(std::abs(r.free_face.mean_height) < 2e-3);
  CHECK(r.stubble_face.damage_max < 3e-3);
}

// The band may run into the jaws (docs/machine.md, "The band into the jaws"): rigid jaws hold its
// spheres as they hold the coarse ones, so a tear along the grain ends at the jaws' edge and not
// at the band's join zone. Compliant pads give each sphere its share of the held volume
// (machine/fixture_clamp.hpp): a spring per sphere would make the band's many small spheres
// stiffer than the coarse stem's. (The setup and the fixture only: no stepping.)
TEST_CASE("A band into the jaws: rigid or on pads, whose stiffness stays the held volume's", "[machine][cutting]") {
  machine::CuttingSetup c = thin_wood_stem();  // jaws to x = -7 mm
  c.clamp_stiffness = 1e6;                      // N/m per sphere of the stem's given radius
  // the fixture, and the length of stem its spheres stand for: from the stubble end to the top of
  // the highest held layer (each sphere's layer is its lattice's pitch along the axis)
  double held_length = 0;
  auto fixture = [&held_length](const machine::CuttingSetup& setup) {
    sim::Simulation s;
    const stem::SpecimenInfo info = stem::build_cylinder_specimen(s, setup.geometry, setup.materials, setup.bond);
    const stem::Packing packing = stem::pack_cylinder(setup.geometry);
    machine::FixtureClamp f = machine::make_fixture_clamp(setup, s, info);
    double top = -0.5 * setup.geometry.length;
    for (int p : f.stubble_held) {
      const bool band = s.model.radius[p] < 0.99 * setup.geometry.particle_radius;
      top = std::max(top, s.state.x[p].x() + 0.5 * (band ? packing.band_layer_pitch : packing.layer_thickness));
    }
    held_length = top + 0.5 * setup.geometry.length;
    return f;
  };
  const machine::FixtureClamp uniform = fixture(c);
  const double uniform_length = held_length;
  c.geometry.band.width = 16e-3;  // from x = -8 mm, rounded out to whole coarse layers
  c.geometry.band.centre = 0;
  c.geometry.band.rings = 4;
  CHECK_NOTHROW(machine::check_cutting_setup(c));
  const machine::FixtureClamp banded = fixture(c);
  // the jaws hold many more, smaller spheres, and the pads are as stiff per unit of held length as
  // the uniform stem's
  CHECK(banded.band_spheres_held > 0);
  CHECK(banded.clamp.particles.size() > uniform.clamp.particles.size());
  CHECK(1e6 * banded.clamp.particles.size() > 1.5 * uniform.pad_stiffness);  // what a spring per sphere would give
  CHECK(uniform.pad_stiffness == Approx(1e6 * uniform.clamp.particles.size()));
  CHECK(banded.pad_stiffness / held_length == Approx(uniform.pad_stiffness / uniform_length).epsilon(0.01));
  CHECK(banded.band_pad_stiffness < 0.5 * banded.pad_stiffness);
  c.clamp_stiffness = 0;  // rigid jaws: no springs
  CHECK(fixture(c).clamp.spring_share.empty());
}
