#pragma once
// Running a lab test from the command line: progress, log file, results printed and written
// (shared by `stemcut run` and `stemcut validate`).
#include <string>

#include "stem/lab_test.hpp"
#include "studies/run_stamp.hpp"

namespace studies {

// Ctrl-C / SIGTERM stop a run at the next step; its files are then marked "interrupted".
void install_signal_handlers();
// One run with a progress line and out_dir/run.log.
stem::LabResult run_lab_once(const stem::LabSetup& setup, const std::string& out_dir, const std::string& label,
                             const std::string& scenario_text);
// The physical linear-phase slope (N/m) where one is known (bending: from E), else 0.
double reference_slope(const stem::LabSetup& s);
std::string describe_rig(const stem::LabSetup& s);
// Prints the result block and writes out_dir/summary.csv (with the run's stamp, where given:
// `stemcut run`'s, which the studies that resume runs compare).
void print_lab(const stem::LabSetup& s, const stem::LabResult& r, const std::string& dir,
               const RunStamp* stamp = nullptr);

}  // namespace studies
