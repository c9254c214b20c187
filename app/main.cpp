// stemcut: the command-line program. Subcommands in the spirit of git:
//   stemcut run FILE [--out DIR] [--rate-check]   run a scenario (a lab test)
//   stemcut bench [--steps N]                       engine speed, ns per particle-step
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "sim/types.hpp"

int main(int argc, char** argv) {
  CLI::App cli{"stemcut: a DEM simulator of stem-cutting machines (bonded-particle stem, virtual lab tests)"};
  cli.require_subcommand(1);
  app::RunArgs run;
  auto* c_run = cli.add_subcommand("run", "run a scenario file (TOML) and report its results");
  c_run->add_option("file", run.file, "scenario file")->required();
  c_run->add_option("--out", run.out, "output folder (default: out/<run.name>)");
  c_run->add_flag("--rate-check", run.rate_check,
                  "run twice, at the scenario's speed and at half of it, and check the peak moves by < 2 %");
  c_run->add_option("--threads", run.threads, "threads (default: the scenario's, else all cores)");
  app::BenchArgs bench;
  auto* c_bench = cli.add_subcommand("bench", "fixed bonded bending workload; prints ns per particle-step");
  c_bench->add_option("--steps", bench.steps, "timed steps per configuration")->check(CLI::PositiveNumber);
  c_bench->add_option("--warmup", bench.warmup, "untimed steps first")->check(CLI::NonNegativeNumber);
  c_bench->add_option("--threads", bench.threads, "thread counts to run (default: 1 and all cores)");
  CLI11_PARSE(cli, argc, argv);
  try {
    if (*c_run) return app::cmd_run(run);
    if (*c_bench) return app::cmd_bench(bench);
  } catch (const sim::UserError& e) {
    std::fprintf(stderr, "stemcut: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stemcut: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
