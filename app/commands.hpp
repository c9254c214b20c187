#pragma once
// The front door's own commands (app/commands.cpp, app/doe.cpp, app/bench_scale.cpp): meshes,
// break maps, the benchmark and the DOE tools. The studies are in studies/studies.hpp.
#include <string>
#include <vector>

#include "sim/bond_kernel.hpp"

namespace app {
struct BenchArgs {
  long steps = 20000;
  long warmup = 200;
  std::vector<int> threads;
  std::vector<int> bond_lanes;  // bond kernel builds to run (1, 4, 8; default: the widest here)
  // Bonds ahead the kernel prefetches, each value a configuration of its own (0 = none, the
  // default: sim/bond_kernel.hpp); --scale interleaves them within its rounds.
  std::vector<long> bond_prefetch;
  // How the kernel writes its outputs ("automatic", "cached", "streamed": sim/bond_kernel.hpp),
  // each a configuration of its own, with every prefetch distance; default: automatic.
  std::vector<std::string> bond_stores;
  // --scale: "on", "off": each stem built with its large arrays on 2 MiB pages or not
  // (sim/large_pages.hpp), both stepped in the same rounds; default: on only.
  std::vector<std::string> large_pages;
  std::string scenario = "scenarios/bending.toml";
  bool scale = false;  // stems of 1.7e3 to 1e6 spheres (app/bench_scale.cpp)
  std::string out;     // --scale: the table as CSV
};
// One configuration of the bond kernel's memory options that the bench runs: the defaults when
// built plain; bond_kernel_settings lists every --bond-prefetch with every --bond-stores.
struct BondKernelSetting {
  long prefetch = 0;
  sim::BondOutputStores stores = sim::BondOutputStores::automatic;
  void apply() const;
};
std::vector<BondKernelSetting> bond_kernel_settings(const BenchArgs& a);
int cmd_bench(const BenchArgs& a);
int cmd_bench_scale(const BenchArgs& a);
struct MeshArgs {
  std::string diameter, length, unit = "mm", out;
  int segments = 72;
};
int cmd_mesh_cylinder(const MeshArgs& a);
struct CutterMeshArgs {
  std::string diameter = "400 mm", thickness = "3 mm", bore = "30 mm", edge_land = "0.05 mm", tooth_depth = "0 mm",
              max_edge = "0.5 mm", unit = "mm", out;
  double bevel_angle = 25;  // degrees
  bool double_bevel = false;
  int teeth = 0;
};
int cmd_mesh_cutter(const CutterMeshArgs& a);
struct BenchMeshArgs {
  std::string unit = "mm", out_dir;
};
int cmd_mesh_bench(const BenchMeshArgs& a);
struct BreakmapArgs {
  std::string file, out;
};
int cmd_breakmap(const BreakmapArgs& a);
struct DoeFitArgs {
  std::string table, response, model = "quadratic", out;
  double target = 0, box = 1.0;
  bool target_set = false;
};
int cmd_doe_fit(const DoeFitArgs& a);
struct DoeDesignArgs {
  std::string kind, factors, out, alpha = "rotatable";
  std::vector<std::string> only;
  int centre_points = 3;
  int fraction = 0;  // ff: p of the 2^(k-p) fraction
};
int cmd_doe_design(const DoeDesignArgs& a);
}  // namespace app
