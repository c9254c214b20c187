#pragma once
// What a run ran, so that a study resuming a folder of runs (calibrate, sweep, compare) does
// again those whose simulator or inputs changed since, instead of taking their results for
// today's. The run writes its stamp into its own summary.csv (so runs from a job list, under GNU
// parallel or Slurm, carry it too); the study computes the stamp its run would have now from the
// same inputs, without running anything, and compares.
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/reader.hpp"

namespace studies {

// FNV-1a, 64 bits: a hash for cache keys and stamps (not a cryptographic one).
std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 1469598103934665603ull);
std::string hex16(std::uint64_t h);
// The contents of a file (empty when it cannot be read).
std::string file_text(const std::string& path);

struct RunStamp {
  std::string simulator;  // the physics fingerprint (cmake/fingerprint.cmake), its first 16 hex digits
  std::string inputs;     // 16 hex digits: the resolved scenario document and every file it read
};
// This build's simulator.
std::string simulator_stamp();
// A run's stamp from its reader, once the setup is read (so that its meshes are noted).
RunStamp stamp_of(const scenario::ScenarioReader& r);
// The stamp `stemcut run SCENARIO [--parameters P] [--set KEY=VALUE]...` would write, without
// running it: the scenario is read as the run reads it (a bad one is its UserError now).
RunStamp expected_run_stamp(const std::string& scenario, const std::string& parameters,
                            const std::vector<std::string>& sets);
// Whether DIR holds a finished run ("status" complete) with this stamp; if not, *why says why
// ("not finished", "the simulator changed since its run", "its inputs changed since its run").
bool run_is_current(const std::string& dir, const RunStamp& expected, std::string* why);
// A study's `done` for the run JOB_ID in DIR: whether it is current. A finished run that is not
// is said on stdout (with why) and its files moved into DIR/superseded_<its simulator>_<its
// inputs>/, so that neither this study nor a redo that fails takes the old results for the new
// run's, and the old run is not lost. `inputs`: the files of DIR that the study wrote for the new
// run (compare's case.txt, a calibration's scenario.toml), left in place.
bool resume_run(const std::string& job_id, const std::string& dir, const RunStamp& expected,
                const std::vector<std::string>& inputs);

// `stemcut validate`'s stamp (DIR/validated_stamp.txt, written by the validation itself): the
// simulator, and the reference table it takes specimens from and every lab scenario it runs as
// resolved with the parameters, with their meshes.
// The lab scenarios it runs: every lab test's, or those of --only, in the registry's order.
std::vector<std::string> validation_scenario_files(const std::string& scenarios, const std::vector<std::string>& only);
// The reference table it reads (--reference, or the one in the scenarios' folder).
std::string validation_reference(const std::string& scenarios, const std::string& reference);
// The stamp from the tests' run stamps, in order.
RunStamp validation_stamp(const std::string& reference, const std::vector<RunStamp>& tests);
// The stamp such a validation would write, without running it (a bad scenario: its UserError).
RunStamp expected_validation_stamp(const std::string& parameters, const std::string& scenarios,
                                   const std::string& reference, const std::vector<std::string>& only);
void write_validation_stamp(const std::string& dir, const RunStamp& stamp);
// Whether DIR's validated_stamp.txt is this one; if not, *why says why.
bool validation_stamp_current(const std::string& dir, const RunStamp& expected, std::string* why);

}  // namespace studies
