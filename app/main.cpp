// stemcut: the command-line program. Subcommands in the spirit of git (README.md lists them with
// their options; `stemcut SUBCOMMAND --help` prints each one's):
//   run, validate                       a scenario; the four lab tests with one parameter set
//   wood                                derive the stem-as-wood bond set on virtual lattice tests
//   calibrate, sweep, joint             the study's calibration; a factor sweep; joint calibration
//   gap, gap selftest                   the sim-to-real gap diagnosis; its blind self-test
//   compare, breakmap                   cutting runs side by side; maps of a cut's broken bonds
//   doe fit, doe design                 Design-Expert's statistics for any table
//   bench                               engine speed, ns per particle-step
//   mesh cylinder, mesh cutter, mesh bench   fixture, tool and bench meshes (OBJ)
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "studies/studies.hpp"
#include "sim/bond_kernel.hpp"
#include "sim/types.hpp"

int main(int argc, char** argv) {
  CLI::App cli{"stemcut: a DEM simulator of stem-cutting machines (bonded-particle stem, virtual lab tests)"};
  cli.require_subcommand(1);
  studies::RunArgs run;
  auto* c_run = cli.add_subcommand("run", "run a scenario file (TOML) and report its results");
  c_run->add_option("file", run.file, "scenario file")->required();
  c_run->add_option("--out", run.out, "output folder (default: out/<run.name>)");
  c_run->add_option("--parameters", run.parameters,
                    "a parameter file (scenarios/parameters/*.toml) replacing the scenario's [material], [contact], "
                    "[bond] and [tissue], as `validate --parameters` does; --set applies after it");
  c_run->add_option("--set", run.set, "override a scenario key: key=value (TOML value; repeatable), e.g. "
                                      "--set 'coupling.bullet_step=\"0.05 ms\"'");
  c_run->add_flag("--rate-check", run.rate_check,
                  "run twice, at the scenario's speed and at half of it, and check the peak moves by < 2 %");
  c_run->add_option("--threads", run.threads, "threads (default: the scenario's, else all cores)");
  studies::ValidateArgs val;
  auto* c_val = cli.add_subcommand("validate", "run bending, compression, tension and shear with one parameter set; "
                                                "table and plots against the physical specimens");
  c_val->add_option("--parameters", val.parameters, "TOML file whose [material], [contact], [bond] replace the scenarios'");
  c_val->add_flag("--per-specimen", val.per_specimen, "also run every physical specimen of table7 with its own diameter");
  c_val->add_option("--out", val.out, "output folder (default: out/validate)");
  c_val->add_option("--scenarios", val.scenarios, "folder with bending/compression/tension/shear.toml (default: scenarios)");
  c_val->add_option("--reference", val.reference, "physical specimens (default: <scenarios>/reference/table7_physical_tests.csv)");
  c_val->add_option("--threads", val.threads, "threads per run (default: the scenario's, else all cores)");
  c_val->add_flag("!--no-plots", val.plots, "skip the PNG plots (python3-matplotlib)");
  c_val->add_option("--only", val.only, "run only these tests: bending, compression, tension, shear (default: all)");
  // calibrate, joint and sweep share their options (studies::BatchArgs)
  auto batch = [&cli](const char* name, const char* help, studies::BatchArgs& args, const char* example,
                      const char* runs) {
    auto* c = cli.add_subcommand(name, help);
    c->add_option("file", args.file, std::string("the command's file (TOML), e.g. ") + example)->required();
    c->add_option("--out", args.out, std::string("output folder (default: out/") + name + "); rerunning resumes");
    c->add_option("--jobs", args.jobs, std::string(runs) + " at a time (default: the file's " + name + ".jobs)")
        ->check(CLI::PositiveNumber);
    c->add_option("--job-list", args.job_list,
                  std::string("write the next stage's ") + runs +
                      " to this file (one command per line, for GNU parallel or a Slurm array) instead of running them");
    return c;
  };
  studies::BatchArgs cal, joint, sweep, compare;
  auto* c_cal = batch("calibrate", "the study's calibration sequence (screening, Box-Behnken, central composite, "
                                   "optimum, validation) on our bending test", cal, "scenarios/calibrate.toml", "runs");
  auto* c_joint = batch("joint", "joint calibration on all four lab tests (surrogates + NLopt), with leave-one-test-out "
                                 "checks and the bending-only route beside it", joint, "scenarios/joint.toml", "validations");
  auto* c_sweep = batch("sweep", "preliminary single-factor sweep of a test, to choose calibration ranges", sweep,
                        "scenarios/sweep.toml", "runs");
  auto* c_cmp = batch("compare", "cutting runs side by side: flat versus bevel face to the stubble, sweeps of the radial "
                                 "and bevel angles; table, plots, and the study's findings tested", compare,
                      "scenarios/compare_edges.toml", "cutting runs");
  studies::GapArgs gap;
  auto* c_gap = batch("gap", "the sim-to-real gap diagnosis: where the base model's curves depart from measured ones "
                             "(gap_map.csv, .md, .png)", gap.batch, "scenarios/gap.toml", "simulations");
  c_gap->add_option("--measured", gap.measured, "measured data: DIR/specimens.csv and optional DIR/curves/<test>/<specimen>.csv "
                                                "(docs/gap.md)");
  c_gap->add_option("--cache", gap.cache, "simulations cached by what they simulate (default: out/gap_cache)");
  c_gap->get_option("file")->required(false);  // not with `gap selftest`: checked in studies::gap_diagnosis
  studies::GapSelftestArgs selftest;
  auto* c_self = c_gap->add_subcommand("selftest", "the diagnosis checked blind: measured sets made by the simulator, "
                                                   "each with one effect of the library (or none) switched on and hidden");
  c_self->add_option("file", selftest.batch.file, "the gap file (TOML), e.g. scenarios/gap.toml")->required();
  c_self->add_option("--cases", selftest.cases, "number of measured sets (default 10)")->check(CLI::PositiveNumber);
  c_self->add_option("--seed", selftest.seed, "seed of the cases (effect, magnitude, specimens; default 1)");
  c_self->add_option("--out", selftest.batch.out, "output folder (default out/gap_selftest)");
  c_self->add_option("--cache", selftest.cache, "simulations cached by what they simulate (default: out/gap_cache)");
  c_self->add_option("--jobs", selftest.batch.jobs, "simulations at a time (default 1)")->check(CLI::PositiveNumber);
  c_self->add_option("--job-list", selftest.batch.job_list, "write the simulations to this file instead of running them");
  app::DoeFitArgs dfit;
  app::DoeDesignArgs ddes;
  auto* c_doe = cli.add_subcommand("doe", "design-of-experiments statistics (Design-Expert's part of the work)");
  c_doe->require_subcommand(1);
  auto* c_fit = c_doe->add_subcommand("fit", "least-squares response surface of a CSV table, with ANOVA");
  c_fit->add_option("table", dfit.table, "CSV: coded factor columns, the response column (a 'run' column is ignored)")->required();
  c_fit->add_option("--response", dfit.response, "the response column")->required();
  c_fit->add_option("--model", dfit.model, "linear (main effects) or quadratic (default)");
  c_fit->add_option("--out", dfit.out, "write coefficients.csv, anova.csv, statistics.csv here");
  auto* o_target = c_fit->add_option("--target", dfit.target, "also find the coded settings that give this response");
  c_fit->add_option("--box", dfit.box, "half width of the coded search box for --target (default 1)");
  auto* c_des = c_doe->add_subcommand("design", "a design table to run: pb, bbd, ccd or ff");
  c_des->add_option("kind", ddes.kind, "pb (Plackett-Burman, 12 runs), bbd (Box-Behnken, 3 factors), ccd (central "
                                       "composite), ff (two-level factorial)")->required();
  c_des->add_option("--fraction", ddes.fraction, "ff: p of the 2^(k-p) fraction (default 0, the full factorial)")
      ->check(CLI::Range(0, 3));
  c_des->add_option("--factors", ddes.factors, "factor table CSV: symbol,name,low,medium,high[,scale]")->required();
  c_des->add_option("--only", ddes.only, "use only these factor symbols (default: all)");
  c_des->add_option("--centre-points", ddes.centre_points, "centre runs (default 3)")->check(CLI::Range(0, 100));
  c_des->add_option("--alpha", ddes.alpha, "ccd axial distance: rotatable (default) or face");
  c_des->add_option("--out", ddes.out, "output CSV (default: standard output)");
  app::BenchArgs bench;
  auto* c_bench = cli.add_subcommand("bench", "fixed bonded bending workload; prints ns per particle-step");
  c_bench->add_option("--steps", bench.steps, "timed steps per configuration")->check(CLI::PositiveNumber);
  c_bench->add_option("--warmup", bench.warmup, "untimed steps first")->check(CLI::NonNegativeNumber);
  c_bench->add_option("--threads", bench.threads, "thread counts to run (default: 1 and all cores)");
  c_bench->add_option("--bond-prefetch", bench.bond_prefetch,
                      "bonds ahead the bond kernel prefetches, one configuration each: 0 = none (the default), or a multiple of 8 "
                      "up to 4096; --scale interleaves them within its rounds");
  c_bench->add_option("--bond-stores", bench.bond_stores,
                      "how the bond kernel writes its outputs, one configuration each (with every --bond-prefetch): automatic "
                      "(the default: streamed from 131072 bonds on), cached, streamed (non-temporal stores)")
      ->check(CLI::IsMember({"automatic", "cached", "streamed"}));
  c_bench->add_option("--large-pages", bench.large_pages,
                      "with --scale: on, off: each stem built with its arrays of 2 MiB or more on large pages (the default: "
                      "on) or not, both stepped in the same rounds")
      ->check(CLI::IsMember({"on", "off"}));
  c_bench->add_option("--bond-lanes", bench.bond_lanes, "bond kernel builds to run: 1 (scalar), 4 (AVX2), 8 (AVX-512) (default: the widest this CPU has)");
  c_bench->add_option("--scenario", bench.scenario, "the stem and rig to step (default: scenarios/bending.toml, from the repository root)");
  c_bench->add_flag("--scale", bench.scale, "stems of about 1.7e3, 1.3e4, 1e5 and 1e6 spheres: ns per particle-step, memory per sphere, rebuild cost");
  c_bench->add_option("--out", bench.out, "with --scale: write the table as CSV to this file");
  app::MeshArgs mesh;
  auto* c_mesh = cli.add_subcommand("mesh", "generate a fixture or tool mesh (OBJ)");
  auto* c_cyl = c_mesh->add_subcommand("cylinder", "a closed rod about the y axis, centred at the origin");
  c_mesh->require_subcommand(1);
  c_cyl->add_option("--diameter", mesh.diameter, "e.g. \"10 mm\"")->required();
  c_cyl->add_option("--length", mesh.length, "e.g. \"12 mm\"")->required();
  c_cyl->add_option("--segments", mesh.segments, "facets round the circumference")->check(CLI::Range(3, 100000));
  c_cyl->add_option("--unit", mesh.unit, "length unit of the file's coordinates (m, cm, mm)");
  c_cyl->add_option("--out", mesh.out, "output .obj file")->required();
  app::CutterMeshArgs cut;
  auto* c_cut = c_mesh->add_subcommand("cutter", "the circular cutter: a disc about z, flat face at -z, bevelled edge, "
                                                 "optional teeth");
  c_cut->add_option("--diameter", cut.diameter, "outer diameter (default \"400 mm\")");
  c_cut->add_option("--thickness", cut.thickness, "body thickness (default \"3 mm\")");
  c_cut->add_option("--bore", cut.bore, "arbor hole diameter (default \"30 mm\")");
  c_cut->add_option("--bevel-angle", cut.bevel_angle, "degrees between bevel and flat face (default 25)");
  c_cut->add_flag("--double-bevel", cut.double_bevel, "grind both faces (tip at mid-thickness)");
  c_cut->add_option("--edge-land", cut.edge_land, "thickness of the tip (default \"0.05 mm\")");
  c_cut->add_option("--teeth", cut.teeth, "number of teeth (default 0: a plain edge)")->check(CLI::NonNegativeNumber);
  c_cut->add_option("--tooth-depth", cut.tooth_depth, "radial depth of each tooth's gullet");
  c_cut->add_option("--max-edge", cut.max_edge, "longest rim segment (default \"0.5 mm\": the particle radius)");
  c_cut->add_option("--unit", cut.unit, "length unit of the file's coordinates (m, cm, mm)");
  c_cut->add_option("--out", cut.out, "output .obj file")->required();
  app::BreakmapArgs bmap;
  auto* c_bmap = cli.add_subcommand("breakmap", "PNG maps of a cutting run's broken bonds (per face, on the cut plane, "
                                                "and along the stem) and of its faces' height");
  c_bmap->add_option("file", bmap.file, "the run's run.h5")->required();
  c_bmap->add_option("--out", bmap.out, "folder for the PNGs (default: the file's)");
  app::BenchMeshArgs bmesh;
  auto* c_bmesh = c_mesh->add_subcommand("bench", "the bench's parts (frame, rails, carriage, clamp, pulleys, belt), one OBJ "
                                                  "each, in the bench frame of the default cutting placement");
  c_bmesh->add_option("--unit", bmesh.unit, "length unit of the files' coordinates (m, cm, mm)");
  c_bmesh->add_option("--out", bmesh.out_dir, "output folder")->required();
  studies::WoodArgs wood;
  auto* c_wood = cli.add_subcommand("wood", "derive the stem-as-wood bond set (along and across the grain) from the lab "
                                            "values on the stem packing; print it, optionally write a parameter file");
  c_wood->add_option("--stiffness-ratio", wood.stiffness_ratio, "E_T / E_L to meet (default 0.1)")
      ->check(CLI::Range(1e-3, 0.999));
  c_wood->add_option("--exponent", wood.exponent, "Hankinson's n for every property (default 2)")->check(CLI::Range(0.1, 10.0));
  c_wood->add_option("--out", wood.out, "write the set as a parameter file (for validate --parameters)");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return cli.exit(e);  // --help: printed, exit 0
    // a bad command line is bad input like any other: one "stemcut: error:" line and exit 2
    // (CLI11's own codes, 105 for a value outside its set and so on, said nothing more)
    std::fprintf(stderr, "stemcut: error: %s\nRun with --help for more information.\n", e.what());
    return 2;
  }
  try {
    if (*c_run) return studies::run_scenario(run);
    if (*c_wood) return studies::derive_wood(wood);
    if (*c_joint) return studies::joint_calibration(joint);
    if (*c_self) return studies::gap_selftest(selftest);
    if (*c_gap) return studies::gap_diagnosis(gap);
    if (*c_sweep) return studies::sweep(sweep);
    if (*c_cmp) return studies::compare(compare);
    if (*c_val) return studies::validate(val);
    if (*c_cal) return studies::calibrate(cal);
    if (*c_fit) { dfit.target_set = o_target->count() > 0; return app::cmd_doe_fit(dfit); }
    if (*c_des) return app::cmd_doe_design(ddes);
    if (*c_bench) {
      // --scale sets its own step counts (some 2e7 particle-steps per size): say so, not ignore them
      if (bench.scale && (c_bench->count("--steps") > 0 || c_bench->count("--warmup") > 0))
        throw sim::UserError("bench --scale: --steps and --warmup do not apply (each size runs about 2e7 particle-steps)");
      if (!bench.scale && !bench.out.empty()) throw sim::UserError("bench --out: only with --scale");
      if (!bench.scale && !bench.large_pages.empty()) throw sim::UserError("bench --large-pages: only with --scale");
      for (long d : bench.bond_prefetch) sim::check_bond_prefetch(d);  // each value checked before any run
      for (const std::string& m : bench.bond_stores) sim::parse_bond_output_stores(m);
      return bench.scale ? app::cmd_bench_scale(bench) : app::cmd_bench(bench);
    }
    if (*c_cyl) return app::cmd_mesh_cylinder(mesh);
    if (*c_cut) return app::cmd_mesh_cutter(cut);
    if (*c_bmesh) return app::cmd_mesh_bench(bmesh);
    if (*c_bmap) return app::cmd_breakmap(bmap);
  } catch (const sim::UserError& e) {
    std::fprintf(stderr, "stemcut: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stemcut: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
