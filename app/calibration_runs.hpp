#pragma once
// What stemcut calibrate and stemcut joint share: the factors a calibration can set and the
// scenario keys they set, parameter files made from a base file, and `stemcut validate` as a
// child run whose result counts only for the parameter set it validated.
#include <map>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "calibration/job_queue.hpp"

namespace app {

// The factors of the study's table1, by symbol, and the scenario key each one sets.
const std::map<std::string, std::string>& factor_keys();
// Throws a UserError naming `table` when a symbol is not one of them.
void check_factor_symbol(const std::string& table, const std::string& symbol);

// t[a][b][c] = v for dotted = "a.b.c", creating the tables on the way.
void set_path(toml::table& t, const std::string& dotted, double v);

// The [material], [contact] and [bond] tables of a scenario or parameter file, with the
// factors' values set; written to `path` under a comment header.
void write_parameter_file(const std::string& path, const std::string& base_file, const std::map<std::string, double>& values,
                          const std::string& header);

// This program's own path, for the child runs (survives a rebuild during a calibration).
std::string self_exe();

// A `stemcut validate` child run of one parameter file into `dir`, and whether its result is
// there for exactly that parameter file (dir/validated_parameters.toml is the stamp; call
// stamp_validation after a successful run).
calibration::Job validation_job(const std::string& id, const std::string& dir, const std::string& params,
                                const std::string& scenarios, const std::string& reference, int threads, bool plots);
bool validation_done(const std::string& dir, const std::string& params);
void stamp_validation(const std::string& dir, const std::string& params);

// One test's row of a validation.csv.
struct ValidatedTest {
  double physical = 0, simulated = 0, error_pct = 0;  // N, N, %
  double slope = 0, physical_slope = 0;              // N/mm (physical 0 = not published)
  bool fractured = false;
};
// validation.csv of a finished validation, by test name (three_point_bending, ...).
std::map<std::string, ValidatedTest> read_validation(const std::string& dir);

}  // namespace app
