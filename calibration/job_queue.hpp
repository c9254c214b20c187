#pragma once
// Independent runs as child processes: at most N at a time, each with its own folder and log.
// A run whose result is already there is not redone (resume after an interruption); a run that
// fails is reported, never kept. The same runs can be written as a job list, one shell command
// per line, for GNU parallel or a Slurm array; their results are then collected the same way.
#include <functional>
#include <string>
#include <vector>

namespace calibration {

struct Job {
  std::string id;                 // e.g. "screening/007"
  std::string dir;                // its folder (log: dir/job.log)
  std::vector<std::string> argv;  // program and arguments
};

struct JobOutcome {
  std::string id;
  bool resumed = false;  // its result was already there
  int exit_code = 0;     // of the child (-1: could not start, 128 + n: killed by signal n)
};

// `done(job)`: true when the job's result is complete (then it is not run again).
std::vector<JobOutcome> run_jobs(const std::vector<Job>& jobs, int parallel, const std::function<bool(const Job&)>& done,
                                 const std::function<void(const JobOutcome&, int finished, int total)>& on_finish);

// One line per job: cd-free, quoted, stdout and stderr to the job's log.
void write_job_list(const std::string& path, const std::vector<Job>& jobs);

}  // namespace calibration
