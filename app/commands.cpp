// The front door's own commands: the mesh generators, the break maps and the benchmark.
// Every study (run, validate, calibrate, joint, sweep, compare, gap, wood) is in studies/.
#include "app/commands.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "machine/bench_parts.hpp"
#include "machine/cutter_mesh.hpp"
#include "scenario/lab_scenario.hpp"
#include "scenario/reader.hpp"
#include "sim/bond_kernel.hpp"
#include "sim/triangle_mesh.hpp"
#include "sim/units.hpp"
#include "stem/lab_registry.hpp"
#include "studies/plot_script.hpp"

namespace app {

namespace {

// --unit of the mesh generators: the length unit of the file's coordinates
double option_length_unit(const std::string& unit) {
  try {
    return sim::unit_factor(unit, sim::Dim::length);
  } catch (const std::invalid_argument& e) {
    throw sim::UserError("--unit " + unit + ": " + e.what());
  }
}

}  // namespace

int cmd_mesh_cylinder(const MeshArgs& a) {
  auto q = [](const std::string& opt, const std::string& v, sim::Dim d) {
    try {
      return sim::parse_quantity(v, d);
    } catch (const std::invalid_argument& e) {
      throw sim::UserError("--" + opt + " " + v + ": " + e.what());
    }
  };
  const double d = q("diameter", a.diameter, sim::Dim::length), len = q("length", a.length, sim::Dim::length);
  const double unit = option_length_unit(a.unit);
  const auto m = sim::make_cylinder_mesh(0.5 * d, len, a.segments);
  std::ostringstream c;
  c << "stemcut mesh cylinder --diameter \"" << a.diameter << "\" --length \"" << a.length << "\" --segments "
    << a.segments << " --unit " << a.unit << "; axis y, centred at the origin; units: " << a.unit;
  sim::write_obj(*m, a.out, unit, c.str());
  std::printf("wrote %s: %zu vertices, %zu triangles, coordinates in %s\n", a.out.c_str(), m->vertices().size(),
              m->triangles().size(), a.unit.c_str());
  return 0;
}

int cmd_mesh_cutter(const CutterMeshArgs& a) {
  auto q = [](const std::string& opt, const std::string& v) {
    try {
      return sim::parse_quantity(v, sim::Dim::length);
    } catch (const std::invalid_argument& e) {
      throw sim::UserError("--" + opt + " " + v + ": " + e.what());
    }
  };
  const double unit = option_length_unit(a.unit);
  machine::CutterSpec c;
  c.diameter = q("diameter", a.diameter);
  c.thickness = q("thickness", a.thickness);
  c.bore_diameter = q("bore", a.bore);
  c.edge_land = q("edge-land", a.edge_land);
  c.tooth_depth = q("tooth-depth", a.tooth_depth);
  c.max_edge_length = q("max-edge", a.max_edge);
  c.bevel_angle = a.bevel_angle;
  c.double_bevel = a.double_bevel;
  c.teeth = a.teeth;
  const auto m = machine::make_cutter_mesh(c);
  std::ostringstream cmt;
  cmt << "stemcut mesh cutter --diameter \"" << a.diameter << "\" --thickness \"" << a.thickness << "\" --bore \""
      << a.bore << "\" --bevel-angle " << a.bevel_angle << (a.double_bevel ? " --double-bevel" : "") << " --edge-land \""
      << a.edge_land << "\" --teeth " << a.teeth << " --tooth-depth \"" << a.tooth_depth << "\" --max-edge \""
      << a.max_edge << "\" --unit " << a.unit << "; axis z, centred at the origin, flat face at z = -thickness/2"
      << (a.double_bevel ? " (double bevel: both faces ground)" : ", bevel on the +z face") << "; units: " << a.unit;
  sim::write_obj(*m, a.out, unit, cmt.str());
  std::printf("wrote %s: %zu vertices, %zu triangles, bevel width %.3f mm, enclosed volume %.4g m^3, open edges %d; "
              "coordinates in %s\n",
              a.out.c_str(), m->vertices().size(), m->triangles().size(), machine::bevel_width(c) * 1e3,
              sim::enclosed_volume(*m), sim::open_edge_count(*m), a.unit.c_str());
  return 0;
}

int cmd_breakmap(const BreakmapArgs& a) {
  if (!std::filesystem::is_regular_file(a.file)) throw sim::UserError(a.file + ": no such run file (a cutting run's run.h5)");
  std::string args = "\"" + a.file + "\"";
  if (!a.out.empty()) args += " \"" + a.out + "\"";
  return studies::draw_plots("plot_breakmap.py", args, "the break maps") ? 0 : 1;
}

int cmd_mesh_bench(const BenchMeshArgs& a) {
  const double unit = option_length_unit(a.unit);
  std::filesystem::create_directories(a.out_dir);
  const machine::BenchLayout layout;
  for (const auto& p : machine::make_bench_parts(layout)) {
    const std::string path = a.out_dir + "/" + p.name + ".obj";
    sim::write_obj(*p.mesh, path, unit,
                   "stemcut mesh bench --unit " + a.unit + ": " + p.name + ", bench frame (stem along x, feed +y, z up), units: " + a.unit);
    const double kg = 7850 * sim::enclosed_volume(*p.mesh);
    std::printf("wrote %s: %zu triangles, open edges %d, %.4g m^3 (%.3f kg of steel)\n", path.c_str(), p.mesh->triangles().size(),
                sim::open_edge_count(*p.mesh), sim::enclosed_volume(*p.mesh), kg);
  }
  return 0;
}

void BondKernelSetting::apply() const {
  sim::set_bond_prefetch(prefetch);
  sim::set_bond_output_stores(stores);
}

std::vector<BondKernelSetting> bond_kernel_settings(const BenchArgs& a) {
  std::vector<long> prefetches = a.bond_prefetch;
  if (prefetches.empty()) prefetches.push_back(0);
  std::vector<sim::BondOutputStores> stores;
  for (const std::string& m : a.bond_stores) stores.push_back(sim::parse_bond_output_stores(m));
  if (stores.empty()) stores.push_back(sim::BondOutputStores::automatic);
  std::vector<BondKernelSetting> settings;
  for (long d : prefetches)
    for (sim::BondOutputStores m : stores) settings.push_back({d, m});
  return settings;
}

int cmd_bench(const BenchArgs& a) {
  // The fixed workload: the default stem of scenarios/bending.toml (1,666 bonded spheres)
  // with its supports and indenter, stepped a fixed number of times.
  scenario::ScenarioReader reader(a.scenario);
  stem::LabSetup setup = scenario::read_lab_setup(reader);
  reader.check_all_used();
  std::vector<int> threads = a.threads;
  if (threads.empty()) {
    threads.push_back(1);
    if (omp_get_num_procs() > 1) threads.push_back(omp_get_num_procs());
  }
  std::vector<int> lanes = a.bond_lanes;
  if (lanes.empty()) lanes.push_back(sim::widest_bond_kernel_lanes());
  const std::vector<BondKernelSetting> settings = bond_kernel_settings(a);
  for (int l : lanes) {
    for (const BondKernelSetting& k : settings) {
      sim::set_bond_kernel_lanes(l);
      k.apply();
      for (int t : threads) {
        setup.solver.threads = t;
        stem::LabRig rig = stem::build_rig(setup);
        sim::Simulation& s = *rig.sim;
        for (long k = 0; k < a.warmup; ++k) s.step();
        const auto t0 = std::chrono::steady_clock::now();
        for (long k = 0; k < a.steps; ++k) s.step();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double ns = wall / (static_cast<double>(a.steps) * s.model.size()) * 1e9;
        std::printf("%s threads=%d particles=%d bonds=%d steps=%ld wall_s=%.3f ns_per_particle_step=%.1f ns_per_bond_step=%.1f bond_lanes=%d "
                    "bond_prefetch=%ld bond_stores=%s%s\n",
                    // "bending threads=..." as benchmarks/run_peer_comparison.sh parses it
                    setup.kind == stem::LabTest::bending ? "bending" : stem::lab_test_name(setup.kind), t, s.model.size(), s.bond_model.size(), a.steps, wall, ns,
                    wall / (static_cast<double>(a.steps) * s.bond_model.size()) * 1e9, l, sim::bond_prefetch_distance(),
                    sim::bond_output_stores_name(k.stores), sim::streams_bond_outputs(s.bond_model.size()) ? "(streamed)" : "(cached)");
        std::fflush(stdout);
      }
    }
  }
  sim::set_bond_kernel_lanes(0);
  BondKernelSetting{}.apply();
  return 0;
}

}  // namespace app
