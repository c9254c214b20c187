// stemcut bench --scale: the engine's cost against the number of spheres. Stems of the default
// scenario's packing (cells of ~1.66 mm^2, layers 1.02 mm apart, spheres of 0.5 mm) grown
// by a factor c in diameter and length, about 1.7e3, 1.3e4, 1e5 and 1e6 spheres; each stepped
// free (no rig: a rig sized for the 6 mm stem would not fit the others) on 1 and all threads, the
// four sizes' steps interleaved in rounds (below).
// Prints ns per particle-step, memory per sphere (the anonymous resident set, the heap in use, and
// apart the code paged in), and a forced neighbour rebuild's cost
// and its share at one rebuild every 100 steps.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>
#include <malloc.h>
#include <unistd.h>

#include "app/commands.hpp"
#include "sim/bond_kernel.hpp"
#include "sim/large_pages.hpp"
#include "scenario/lab_scenario.hpp"
#include "scenario/reader.hpp"
#include "stem/lab_test.hpp"

namespace app {

namespace {

// Resident set of this process, bytes (/proc/self/statm: pages): all of it, and its file-backed
// part (the program's and the libraries' code and read-only data paged in, and shared memory).
struct Resident {
  double total = 0, file = 0;
  double anonymous() const { return total - file; }
};
Resident resident_bytes() {
  std::ifstream f("/proc/self/statm");
  long pages_total = 0, pages_resident = 0, pages_shared = 0;
  f >> pages_total >> pages_resident >> pages_shared;
  const double page = static_cast<double>(sysconf(_SC_PAGESIZE));
  return {static_cast<double>(pages_resident) * page, static_cast<double>(pages_shared) * page};
}

// Bytes the allocator has handed out and not yet had back (small blocks and mmapped ones): what
// the simulation holds, without the allocator's slack, the process's fixed pages and the pages
// an earlier configuration freed and this one reuses, which the resident set counts.
double heap_in_use_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

struct Size {
  int rings;     // an O-grid of rings of 6, 12, ... 6K cells round the centre (0: the default 6, 10)
  double scale;  // c: diameter and length x c (the diameter then set by the cells' area)
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int cmd_bench_scale(const BenchArgs& a) {
  scenario::ScenarioReader reader(a.scenario);
  stem::LabSetup base = scenario::read_lab_setup(reader);
  reader.check_all_used();
  const int default_cells = 1 + 6 + 10;
  const double cell_area = M_PI * base.geometry.diameter * base.geometry.diameter / 4 / default_cells;  // m^2
  // c = 1, 2, 3.9, 8.4: 17 c^2 cells per layer (1 + 3K(K+1) with K rings of 6k), 98 c layers
  const Size sizes[] = {{0, 1.0}, {4, 2.0}, {9, 3.9}, {20, 8.4}};
  const std::vector<BondKernelSetting> settings = bond_kernel_settings(a);
  std::vector<int> threads = a.threads;
  if (threads.empty()) {
    threads.push_back(1);
    if (omp_get_num_procs() > 1) threads.push_back(omp_get_num_procs());
  }
  std::FILE* csv = nullptr;
  if (!a.out.empty()) {
    csv = std::fopen(a.out.c_str(), "w");
    if (!csv) throw sim::UserError("--out " + a.out + ": cannot write");
    std::fprintf(csv, "particles,bonds,threads,steps,wall_s,ns_per_particle_step,bytes_per_sphere,heap_bytes_per_sphere,rebuild_ns_per_particle,"
                      "rebuild_share_at_1_per_100_steps,code_bytes_per_sphere,bond_prefetch,bond_stores,bond_outputs_streamed,large_pages\n");
  }
  std::printf("stemcut bench --scale: free stems of the packing of %s, grown in diameter and length\n", a.scenario.c_str());
  std::printf("%10s %9s %7s %6s %9s %14s %14s %12s %14s %14s %12s %9s %20s %12s\n", "spheres", "bonds", "threads", "steps", "wall (s)",
              "ns/particle-step", "anon RSS B/sph", "heap B/sph", "rebuild ns/p", "rebuild share", "code B/sph", "prefetch",
              "output stores", "large pages");
  const bool large_pages_before = sim::large_pages();
  std::vector<bool> large_pages;
  for (const auto& v : a.large_pages) large_pages.push_back(v == "on");
  if (large_pages.empty()) large_pages.push_back(large_pages_before);
  // Per thread count, the four stems are built (and their memory measured) one after the other,
  // then stepped in kRounds rounds, each round a share of every stem's steps in turn: a machine
  // whose speed drifts during the bench (another tenant's load on a shared host) then slows every
  // size alike, and the ratio between sizes, the linear cost, is measured within each round
  // rather than minutes apart. A stem's first steps of a round start from caches the others
  // filled: a refill of at most the cache's 32 MiB, against some 1e6 particle-steps a round each.
  constexpr int kRounds = 20;
  const int n_sizes = static_cast<int>(sizeof(sizes) / sizeof(sizes[0]));
  for (int t : threads) {
    struct Stem {
      stem::LabRig rig;
      int n = 0;
      long steps = 0;
      double bytes = 0, heap = 0, code = 0;
      bool large_pages = true;   // its arrays of 2 MiB or more on large pages (sim/large_pages.hpp)
      std::vector<double> wall;  // s, per prefetch setting
    };
    // each size once per --large-pages setting, the copies built one after the other
    const int n_pages = static_cast<int>(large_pages.size());
    std::vector<Stem> stems(n_sizes * n_pages);
    for (int q = 0; q < n_sizes * n_pages; ++q) {
      const Size& z = sizes[q / n_pages];
      sim::set_large_pages(large_pages[q % n_pages]);
      stem::LabSetup setup = base;
      if (z.rings > 0) {
        setup.geometry.rings.clear();
        int cells = 1;
        for (int k = 1; k <= z.rings; ++k) {
          setup.geometry.rings.push_back(6 * k);
          cells += 6 * k;
        }
        setup.geometry.diameter = 2 * std::sqrt(cells * cell_area / M_PI);
        setup.geometry.length = base.geometry.length * z.scale;
      }
      setup.solver.threads = t;
      malloc_trim(0);  // what the last thread count's stems freed goes back first
      const Resident rss0 = resident_bytes();
      const double heap0 = heap_in_use_bytes();
      Stem& st = stems[q];
      st.large_pages = large_pages[q % n_pages];
      st.rig = stem::start_stem_rig(setup);
      sim::Simulation& s = *st.rig.sim;
      s.prepare();
      st.n = s.model.size();
      // some 2e7 particle-steps per configuration, at least 20 steps, in whole rounds
      st.steps = std::max(20L, std::lround(2e7 / st.n)) / kRounds * kRounds;
      for (long k = 0; k < std::max(2L, st.steps / 10); ++k) s.step();
      // the memory the stem holds: the anonymous resident set's growth (heap, stacks, the
      // allocator's slack); the file-backed growth apart (code paged in on first use: not per sphere)
      const Resident rss1 = resident_bytes();
      st.bytes = (rss1.anonymous() - rss0.anonymous()) / st.n;
      st.heap = (heap_in_use_bytes() - heap0) / st.n;
      st.code = (rss1.file - rss0.file) / st.n;
    }
    sim::set_large_pages(large_pages_before);
    // Several kernel settings (--bond-prefetch x --bond-stores) take turns within each round,
    // their order turned by one each round: the same drift again, so that settings compare as
    // sizes do.
    const int n_settings = static_cast<int>(settings.size());
    for (Stem& st : stems) st.wall.assign(n_settings, 0.0);
    for (int r = 0; r < kRounds; ++r)
      for (Stem& st : stems)
        for (int v = 0; v < n_settings; ++v) {
          const int d = (v + r) % n_settings;
          settings[d].apply();
          sim::Simulation& s = *st.rig.sim;
          const auto t0 = std::chrono::steady_clock::now();
          for (long k = 0; k < st.steps / kRounds; ++k) s.step();
          st.wall[d] += seconds_since(t0);
        }
    for (Stem& st : stems)
      for (int d = 0; d < n_settings; ++d) {
        settings[d].apply();
        sim::Simulation& s = *st.rig.sim;
        const int n = st.n;
        const double ns = st.wall[d] / (static_cast<double>(st.steps) * n) * 1e9;
        const auto t1 = std::chrono::steady_clock::now();
        const int rebuilds = 3;
        for (int k = 0; k < rebuilds; ++k) s.force_rebuild();
        const double rebuild_ns = seconds_since(t1) / rebuilds / n * 1e9;
        const double share = rebuild_ns / (rebuild_ns + 100 * ns);
        const long prefetch = sim::bond_prefetch_distance();  // bonds ahead (0: none)
        const char* stores = sim::bond_output_stores_name(settings[d].stores);
        const bool streamed = sim::streams_bond_outputs(s.bond_model.size());
        const std::string stores_col = std::string(stores) + (streamed ? " (streamed)" : " (cached)");
        const char* pages = st.large_pages ? "on" : "off";
        std::printf("%10d %9d %7d %6ld %9.2f %14.1f %14.0f %12.0f %14.1f %13.1f %% %12.0f %9ld %20s %12s\n", n, s.bond_model.size(), t,
                    st.steps, st.wall[d], ns, st.bytes, st.heap, rebuild_ns, 100 * share, st.code, prefetch, stores_col.c_str(), pages);
        std::fflush(stdout);
        if (csv)
          std::fprintf(csv, "%d,%d,%d,%ld,%.4f,%.2f,%.1f,%.1f,%.2f,%.5f,%.1f,%ld,%s,%d,%s\n", n, s.bond_model.size(), t, st.steps,
                       st.wall[d], ns, st.bytes, st.heap, rebuild_ns, share, st.code, prefetch, stores, streamed ? 1 : 0, pages);
      }
  }
  BondKernelSetting{}.apply();
  if (csv) {
    std::fclose(csv);
    std::printf("wrote %s\n", a.out.c_str());
  }
  return 0;
}

}  // namespace app
