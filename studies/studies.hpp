#pragma once
// The studies the command line runs, one function each, with their options: `stemcut run`,
// `validate`, `calibrate`, `joint`, `sweep`, `compare`, `wood`, `gap` and `gap selftest`.
// app/main.cpp parses the arguments into these structs and calls one function; each returns
// the process's exit status and throws sim::UserError for bad input.
#include <string>
#include <vector>

namespace studies {

// stemcut run FILE: one scenario (studies/lab_run.cpp).
struct RunArgs {
  std::string file, out;
  std::string parameters;        // a parameter file replacing [material], [contact], [bond], [tissue] (as validate's)
  std::vector<std::string> set;  // key=value overrides
  bool rate_check = false;
  int threads = 0;
};
int run_scenario(const RunArgs& a);

// stemcut validate: the four lab tests against the physical ones (studies/validate.cpp).
struct ValidateArgs {
  std::string parameters;            // a parameter file replacing [material], [contact], [bond]
  std::string scenarios = "scenarios";  // folder of the four lab-test scenarios
  std::string reference;             // table7 CSV; default <scenarios>/reference/table7_physical_tests.csv
  std::string out = "out/validate";
  bool per_specimen = false;
  bool plots = true;
  int threads = 0;
  std::vector<std::string> only;     // test labels to run (default: all; stem/lab_registry.cpp)
};
int validate(const ValidateArgs& a);

// The batch studies (calibrate, joint, sweep, compare): a file of runs, an output folder that a
// rerun resumes, runs at a time, or a job list to write instead of running.
struct BatchArgs {
  std::string file, out, job_list;
  int jobs = 0;
};
int calibrate(const BatchArgs& a);          // studies/calibrate.cpp
int joint_calibration(const BatchArgs& a);  // studies/joint.cpp
int sweep(const BatchArgs& a);              // studies/sweep.cpp
int compare(const BatchArgs& a);            // studies/compare.cpp

// stemcut wood: the stem-as-wood parameter set derived on virtual tests (studies/wood.cpp).
struct WoodArgs {
  double stiffness_ratio = 0.1;  // E_T / E_L
  double exponent = 2;           // Hankinson's n
  std::string out;               // parameter file to write ("" = print only)
};
int derive_wood(const WoodArgs& a);

// stemcut gap FILE --measured DIR: where the base model's curves depart from measured ones
// (docs/gap.md). The base model's simulations are cached by what they simulate (studies/gap.cpp).
struct GapArgs {
  BatchArgs batch;       // FILE, --out (default out/gap), --jobs, --job-list
  std::string measured;  // DIR with specimens.csv and optional curves/
  std::string cache;     // default out/gap_cache
};
int gap_diagnosis(const GapArgs& a);
// stemcut gap selftest FILE --cases N --seed S: the diagnosis on measured sets made by the
// simulator itself, each with one effect (or none) switched on and hidden (studies/gap_selftest.cpp).
struct GapSelftestArgs {
  BatchArgs batch;  // FILE, --out (default out/gap_selftest), --jobs, --job-list
  std::string cache;
  int cases = 10;
  unsigned seed = 1;
};
int gap_selftest(const GapSelftestArgs& a);

}  // namespace studies
