#pragma once
// What stemcut calibrate and stemcut joint share: the factors a calibration can set and the
// scenario keys they set, parameter files made from a base file, and `stemcut validate` as a
// child run whose result counts only for the parameter set it validated.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "sim/format.hpp"  // fmt, pct: the reports' number formats
#include "studies/result_files.hpp"  // read_summary_csv, ValidationRow
#include "scenario/reader.hpp"
#include "calibration/job_queue.hpp"
#include "studies/run_stamp.hpp"

namespace studies {

// The factors a calibration can vary (the study's table1, the bond values, the across-grain ratios),
// by symbol, and the scenario key each one sets (for a tied factor, its primary key).
const std::map<std::string, std::string>& factor_keys();
// Throws a UserError naming `table` when a symbol is not one of them.
void check_factor_symbol(const std::string& table, const std::string& symbol);

// Sets a factor's key to v, and a tied factor's follower: k_L sets bond.normal_stiffness and
// bond.shear_stiffness = k_L / (2 (1 + nu)); k_T sets both across-grain stiffness ratios.
void set_factor(toml::table& t, const std::string& symbol, double v);

// t[a][b][c] = v for dotted = "a.b.c", creating the tables on the way.
void set_path(toml::table& t, const std::string& dotted, double v);
void set_path(toml::table& t, const std::string& dotted, std::int64_t v);

// The [material], [contact] and [bond] tables of a scenario or parameter file, with the
// factors' values set; written to `path` under a comment header.
void write_parameter_file(const std::string& path, const std::string& base_file, const std::map<std::string, double>& values,
                          const std::string& header);

// The physical bending targets of a calibration file's [target] table: the peak force and
// the linear-phase slope 48 E J / S^3 (J = pi D^4 / 64) from the elastic modulus.
struct BendingTarget {
  double peak = 0, slope = 0, modulus = 0;  // N, N/m, Pa
};
BendingTarget read_bending_target(scenario::ScenarioReader& r);

// This program's own path, for the child runs (survives a rebuild during a calibration).
std::string self_exe();

// Runs the jobs not yet done, `parallel` at a time, printing one line per finished job; or,
// with a job list, writes those not done to it (one shell command per line) and returns
// nullopt, saying how to go on (`command`: the stemcut subcommand to rerun). `what`: "runs".
std::optional<std::vector<calibration::JobOutcome>> execute_jobs(const std::vector<calibration::Job>& jobs,
                                                                 const std::function<bool(const calibration::Job&)>& done,
                                                                 int parallel, const std::string& job_list,
                                                                 const std::string& stage, const std::string& what,
                                                                 const std::string& command);

// A scenario run of a calibration: `base` (a parsed scenario) with the factors' values and
// run.name set, written to dir/scenario.toml, and its `stemcut run` child.
calibration::Job scenario_job(const std::string& id, const std::string& dir, const toml::table& base,
                              const std::map<std::string, double>& values, const std::string& run_name,
                              const std::string& header, int threads);
toml::table parse_scenario(const std::string& path);

// summary.csv of a finished `stemcut run` (status complete), else nullopt.
struct RunSummary {
  double peak = 0, slope = 0;  // N, N/m
  bool fractured = false;
};
std::optional<RunSummary> read_run_summary(const std::string& dir);
// Whether a scenario_job's run in its folder is current: finished, by this simulator, of the
// scenario.toml written there now (studies/run_stamp.hpp: resume_run); a stale one is said and
// its summary removed.
bool scenario_run_done(const calibration::Job& j);

// A `stemcut validate` child run of one parameter file into `dir`, and whether its result is
// there for exactly that parameter file (dir/validated_parameters.toml; call stamp_validation
// after a successful run) and for the lab scenarios, meshes and reference table and the
// simulator of `expected` (expected_validation_stamp: dir/validated_stamp.txt, which the
// validation writes). A stale one is said on stdout, with why, and its validation.csv removed.
calibration::Job validation_job(const std::string& id, const std::string& dir, const std::string& params,
                                const std::string& scenarios, const std::string& reference, int threads, bool plots);
bool validation_done(const std::string& dir, const std::string& params, const RunStamp& expected);
void stamp_validation(const std::string& dir, const std::string& params);

// One test's row of a validation.csv.
using ValidatedTest = ValidationRow;  // studies/result_files.hpp
// validation.csv of a finished validation, by test name (three_point_bending, ...).
std::map<std::string, ValidatedTest> read_validation(const std::string& dir);

}  // namespace studies
